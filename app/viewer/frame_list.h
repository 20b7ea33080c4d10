// Which frames the viewer steps through: the NOCS-layout frames of one folder, and the one shown.
// The user opens a frame prefix (DIR/0003), a folder of frames (DIR), or a data set root (DIR with
// scenes/<split>/); the bundled demo is found with the shipped assets.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace dtf::viewer {

struct FrameList {
  std::vector<std::string> prefixes;  // "DIR/NNNN", in frame order
  int index = 0;                      // the one shown
  const std::string& current() const { return prefixes.at(index); }
};

// Throws InputError naming `input` when it is neither an existing frame prefix (PREFIX_color.png
// exists) nor a folder holding frames (directly or in scenes/<split>/, "test" first).
FrameList resolveFrameInput(const std::string& input);

// The bundled demo's frames: the demo/ folder of the shipped assets (core/common/shipped_assets.h),
// empty when there is none.
std::filesystem::path findDemoFolder();

}  // namespace dtf::viewer

// Which frames the viewer steps through: the NOCS-layout frames of one folder, and the one shown.
// The user opens a frame prefix (DIR/0003), a folder of frames (DIR), or a data set root (DIR with
// scenes/<split>/); the bundled demo is found with the shipped assets.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/capture_files.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::viewer {

struct FrameList {
  std::vector<std::string> prefixes;  // "DIR/NNNN", in frame order
  int index = 0;                      // the one shown
  // How each frame is read: annotations when there (FrameAnnotations::Auto), the camera and depth
  // units of --intrinsics and --depth-scale, the explicit files of --color and --depth.
  FrameReadOptions read;
  const std::string& current() const { return prefixes.at(index); }
};

// Throws InputError naming `input` when it is neither an existing frame prefix (PREFIX_color.png
// or .jpg exists; one of the frame's files is taken for its prefix) nor a folder holding frames
// (directly or in scenes/<split>/, "test" first). Frames with or without annotations count. The
// list reads its frames with `read` (its explicit files, if any, left out).
FrameList resolveFrameInput(const std::string& input, const FrameReadOptions& read);
FrameList resolveFrameInput(const std::string& input);  // with viewerReadOptions()

// The one frame of --color FILE --depth FILE (with --intrinsics, --depth-scale). Throws
// InputError naming the flag when they are incomplete or wrong (core/io/capture_files.h).
FrameList captureFrameList(const CaptureSpec& spec);

// The bundled demo's frames: the demo/ folder of the shipped assets (core/common/shipped_assets.h),
// empty when there is none.
std::filesystem::path findDemoFolder();

}  // namespace dtf::viewer

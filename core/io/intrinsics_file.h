// intrinsics.json: {"fx":, "fy":, "cx":, "cy":, "width":, "height":} (pixels), the camera of
// every frame in its folder and the folders below. Without one, the NOCS presets apply.
#pragma once
#include <filesystem>
#include <string>

#include "core/geometry/camera_intrinsics.h"

namespace dtf {

// Where a frame's intrinsics came from, so that tools can say it (a wrong camera is a silent error).
struct IntrinsicsSource {
  enum class Kind { File, Camera25Default, Real275Default, CommandLine };
  Kind kind = Kind::File;
  std::filesystem::path file;  // the intrinsics.json used, when kind == File

  std::string describe() const;  // "file /x/intrinsics.json", "CAMERA25 default", ...
};

// Throws InputError naming the file (and field) for bad JSON, a missing or non-numeric field,
// fx or fy <= 0 or not finite, width or height not a positive integer, or a principal point
// outside [0, width] x [0, height].
CameraIntrinsics readIntrinsicsFile(const std::filesystem::path& file);

// The same checks on an in-memory value; `where` names it in errors.
void validateIntrinsics(const CameraIntrinsics& k, const std::string& where);

// The nearest intrinsics.json in `folder` or one of its parents; empty path when there is none.
// Whatever has that name counts, readable or not (a folder, a broken link): only a truly absent
// file lets the NOCS presets apply.
std::filesystem::path findIntrinsicsFile(const std::filesystem::path& folder);

// Atomic write of the six fields (validated first).
void writeIntrinsicsFile(const std::filesystem::path& file, const CameraIntrinsics& k);

}  // namespace dtf

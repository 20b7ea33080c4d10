// Reading RGB-D frames in the NOCS layout (docs/PROTOCOL.md section 1, docs/ARCHITECTURE.md):
// DIR/NNNN_color.png, _depth.png (either depth encoding, detected from the image), _mask.png,
// _coord.png (optional), _meta.txt, _gt.json (optional), with the camera from the nearest
// intrinsics.json in DIR or above, else the CAMERA25 preset for 3-channel depth and the REAL275
// preset for 16-bit depth.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"

namespace dtf {

struct FrameReadOptions {
  // false: read only colour, depth and intrinsics (a user's own capture with no annotations).
  bool annotations = true;
};

// Reads the frame with the given prefix ("DIR/0001"). Throws InputError naming the file for: a
// missing colour/depth/mask/meta file; an empty, truncated or non-image file; colour that is not
// 8-bit, depth that is 8-bit single channel (or any other type); a mask that is not 8-bit;
// images of different sizes; a mask id absent from meta.txt; malformed meta.txt (with the line);
// gt.json objects whose instance_id is not in meta.txt; bad intrinsics or intrinsics whose
// width/height differ from the images. Meta ids absent from the mask are allowed and listed in
// RgbdFrame::instancesWithoutPixels.
// Masks with 3 or 4 channels use channel 2 (OpenCV BGR order: red), as the NOCS loader does.
RgbdFrame readNocsFrame(const std::string& prefix, const FrameReadOptions& options = {});

// The prefixes ("DIR/NNNN") of every NNNN_color.png in `dir`, sorted by name (NNNN is zero-padded
// in the NOCS layout, so this is frame order). Throws InputError when `dir` is not a folder.
std::vector<std::string> listNocsFrames(const std::filesystem::path& dir);

}  // namespace dtf

// Reading RGB-D frames in the NOCS layout (docs/PROTOCOL.md section 1, docs/ARCHITECTURE.md):
// DIR/NNNN_color.png, _depth.png (either depth encoding, detected from the image), _mask.png,
// _coord.png (optional), _meta.txt, _gt.json (optional), with the camera from the nearest
// intrinsics.json in DIR or above, else the CAMERA25 preset for 3-channel depth and the REAL275
// preset for 16-bit depth.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"

namespace dtf {

// Which annotations (mask, meta, coord, gt) readNocsFrame reads.
enum class FrameAnnotations {
  // What trainers and scoring evaluations need: mask and meta must be there (today's NOCS layout).
  Required,
  // Tools on any frame (detect, viewer, bench): mask and meta when the mask or the meta file is
  // there (one without the other is an InputError naming the missing file), nothing otherwise: a
  // bare capture of colour + depth + camera. coord and gt are read only with mask and meta.
  Auto,
  // Colour, depth and camera only, whatever else lies beside them.
  None,
};

struct FrameReadOptions {
  FrameAnnotations annotations = FrameAnnotations::Required;
  // Explicit image files instead of PREFIX_color.{png,jpg} and PREFIX_depth.png (both or
  // neither; core/io/capture_files.h makes them from the command line). The annotations, when
  // read, are still PREFIX_mask.png etc.
  std::string colorFile, depthFile;
  // fx, fy, cx, cy (pixels) instead of intrinsics.json and the presets; width and height are the
  // colour image's.
  std::optional<std::array<double, 4>> pinhole;
  // Depth image units per metre: 1000 for millimetres (the NOCS data, RealSense), 5000 for TUM.
  // Other values are converted to millimetres with rounding; readings beyond 65.534 m become 0.
  double depthUnitsPerMetre = 1000;
};

// The colour file of a prefix: PREFIX_color.png, else PREFIX_color.jpg or .jpeg when one of them
// exists (PREFIX_color.png when none does, for the "file not found").
std::string colorFileOf(const std::string& prefix);

// Reads the frame with the given prefix ("DIR/0001"). Throws InputError naming the file for: a
// missing colour/depth file, or mask/meta file where options.annotations asks for them; an empty,
// truncated or non-image file; colour that is not 8-bit, depth that is 8-bit single channel (or
// any other type) or JPEG; a mask that is not 8-bit; images of different sizes; a mask id absent
// from meta.txt; malformed meta.txt (with the line); gt.json objects whose instance_id is not in
// meta.txt; bad intrinsics or intrinsics whose width/height differ from the images. Meta ids
// absent from the mask are allowed and listed in RgbdFrame::instancesWithoutPixels.
// Masks with 3 or 4 channels use channel 2 (OpenCV BGR order: red), as the NOCS loader does.
RgbdFrame readNocsFrame(const std::string& prefix, const FrameReadOptions& options = {});

// The prefixes ("DIR/NNNN") of every NNNN_color.png (or .jpg, .jpeg) in `dir`, sorted by name (NNNN is zero-padded
// in the NOCS layout, so this is frame order). Throws InputError when `dir` is not a folder.
std::vector<std::string> listNocsFrames(const std::filesystem::path& dir);

}  // namespace dtf

// A frame as a user names it on a command line (app/options/capture_flags.h registers the flags
// for `dtf detect`, `dtf bench` and dtf-viewer): its prefix DIR/NNNN (or one of its files), or
// two explicit files --color FILE --depth FILE; the camera from intrinsics.json (or the NOCS
// presets) unless --intrinsics fx,fy,cx,cy gives it; the depth image's units by --depth-scale.
#pragma once
#include <array>
#include <string>

#include "core/io/nocs_frame_reader.h"
#include "core/io/rgbd_frame.h"

namespace dtf {

struct CaptureSpec {
  std::string frame;          // a prefix or one of its files; empty when colour and depth are named
  std::string color, depth;   // explicit colour (PNG or JPEG) and depth (PNG) files
  std::string intrinsics;     // "fx,fy,cx,cy" as given; empty: intrinsics.json or the presets
  double depthScale = 1000;   // depth image units per metre (1000: millimetres; 5000: TUM)
};

// "fx,fy,cx,cy" (pixels, commas, spaces allowed around them) -> the four values. Throws
// InputError("--intrinsics", ...) saying what is wrong: not four numbers, a focal length that is
// not positive, a value that is not finite.
std::array<double, 4> parseIntrinsicsFlag(const std::string& text);

// The prefix of the frame: the argument's (framePrefixOf), or, for explicit files, the colour
// file's (framePrefixOf; a name without _color is taken without its extension), so that its
// annotations, if any, are found beside it as PREFIX_mask.png etc. Throws InputError naming the
// flags when neither or both ways are given, or only one of --color and --depth.
std::string capturePrefix(const CaptureSpec& spec);

// How readNocsFrame reads it. Throws InputError naming the flag for a bad --intrinsics or a
// --depth-scale that is not a positive number.
FrameReadOptions captureReadOptions(const CaptureSpec& spec, FrameAnnotations annotations = FrameAnnotations::Auto);

// readNocsFrame(capturePrefix(spec), captureReadOptions(spec, annotations)).
RgbdFrame readCapture(const CaptureSpec& spec, FrameAnnotations annotations = FrameAnnotations::Auto);

}  // namespace dtf

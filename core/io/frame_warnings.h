// What is legal in a NOCS-layout frame but likely wrong or worth saying: the reader accepts it
// (NOCS data has fully occluded instances and holes in depth), the command line and the viewer
// print these lines so the user is not left with a silent empty result.
#pragma once
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"

namespace dtf {

// One line each, naming the frame: intrinsics taken from a preset (no intrinsics.json); a
// greyscale colour image; depth pixels at 65535 (read as holes); a depth image with no reading at all; a meta.txt instance with no mask pixel; an instance whose mask
// pixels all lack depth (no point to estimate its pose from). Empty when nothing is worth saying.
std::vector<std::string> frameWarnings(const RgbdFrame& frame);

// What no tool can work with: throws InputError naming the depth file when no pixel holds a
// reading (all 0, or all 65535 before the reader turned those into holes). Detection, evaluation
// and pose estimation call it; the viewer does not (it can still show such a frame).
void requireDepthReadings(const RgbdFrame& frame);

}  // namespace dtf

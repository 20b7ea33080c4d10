// The NOCS coordinate map (coord.png) encoding (docs/PROTOCOL.md section 1), shared by the data
// generator and the frame reader. Stored: 8-bit BGR; decoded: per pixel the point's NOCS
// coordinate in the canonical object frame, each component in [-0.5, 0.5]:
//   x = R / 255 - 0.5,   y = G / 255 - 0.5,   z = (1 - B / 255) - 0.5
// (the NOCS code reads BGR -> RGB, divides by 255, flips z := 1 - z, then subtracts 0.5).
#pragma once
#include <string>
#include <opencv2/core.hpp>

namespace dtf {

// CV_32FC3 (x, y, z) from the stored 8-bit 3- or 4-channel image. Pixels where `mask` (CV_8UC1,
// same size, may be empty) is 255 = background get NaN in all three components. Throws
// InputError(where, ...) for another bit depth or channel count, or a mask of another size.
cv::Mat decodeCoordMap(const cv::Mat& raw, const cv::Mat& mask, const std::string& where);

// The 8-bit BGR image to store for a CV_32FC3 NOCS map; NaN pixels (and components outside
// [-0.5, 0.5], clamped) are written as black, as in the NOCS data.
cv::Mat encodeCoordMap(const cv::Mat& coord);

}  // namespace dtf

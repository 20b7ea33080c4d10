// The two depth-image encodings of the NOCS data sets (REFERENCE.md section 3), in one place so
// that the data generator and the frame reader cannot disagree:
//   Uint16Mm      REAL275: one uint16 channel, millimetres, 0 = no reading.
//   ThreeChannel  CAMERA25: three 8-bit channels (OpenCV BGR order), depth = ch1 * 256 + ch2 mm,
//                 channel 0 unused (written as 0).
#pragma once
#include <string>
#include <opencv2/core.hpp>

namespace dtf {

enum class DepthEncoding { Uint16Mm, ThreeChannel };

// Which encoding a decoded depth image uses, from its channel count and bit depth. Throws
// InputError(where, ...) for anything else (8-bit single channel, 16-bit three channels, float).
DepthEncoding detectDepthEncoding(const cv::Mat& raw, const std::string& where);

// Millimetres as CV_16UC1 from an image in either encoding (a 4th, alpha channel is ignored).
cv::Mat decodeDepthMm(const cv::Mat& raw, const std::string& where);

// The image to store for CV_16UC1 millimetres `depthMm` in `encoding`.
cv::Mat encodeDepthMm(const cv::Mat& depthMm, DepthEncoding encoding);

}  // namespace dtf

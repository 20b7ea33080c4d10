// The two depth-image encodings of the NOCS data sets (docs/PROTOCOL.md section 1), in one place so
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
// A 3-channel image must look like the CAMERA encoding, since a colour photo has the same shape:
// its unused channel 0 must be zero everywhere, and most readings must lie within
// kMaxPlausibleDepthMm (65535 and CAMERA's 32001 background marker not counted). The marker
// decodes to 0 (no reading), as the NOCS data loader reads it. Throws InputError(where, ...)
// otherwise.
cv::Mat decodeDepthMm(const cv::Mat& raw, const std::string& where);

// Farther than any tabletop scene of the NOCS data sets; a colour photo decoded as CAMERA depth
// puts most pixels beyond it (any green value above 78).
constexpr int kMaxPlausibleDepthMm = 20000;

// The image to store for CV_16UC1 millimetres `depthMm` in `encoding`.
cv::Mat encodeDepthMm(const cv::Mat& depthMm, DepthEncoding encoding);

}  // namespace dtf

#include "core/io/depth_encoding.h"

#include "core/common/error.h"

namespace dtf {

namespace {
std::string describe(const cv::Mat& m) {
  const char* depth = m.depth() == CV_8U ? "8-bit" : m.depth() == CV_16U ? "16-bit" : m.depth() == CV_32F ? "float" : "other";
  return std::string(depth) + " " + std::to_string(m.channels()) + "-channel";
}
}  // namespace

DepthEncoding detectDepthEncoding(const cv::Mat& raw, const std::string& where) {
  if (raw.depth() == CV_16U && raw.channels() == 1) return DepthEncoding::Uint16Mm;
  if (raw.depth() == CV_8U && (raw.channels() == 3 || raw.channels() == 4)) return DepthEncoding::ThreeChannel;
  if (raw.depth() == CV_8U && raw.channels() == 1)
    throw InputError(where, "8-bit single-channel depth image: depth must be 16-bit millimetres (REAL) or "
                            "3-channel 8-bit with depth = G * 256 + R (CAMERA)");
  throw InputError(where, "unsupported depth image (" + describe(raw) +
                              "): expected 16-bit 1-channel millimetres or 8-bit 3-channel CAMERA encoding");
}

cv::Mat decodeDepthMm(const cv::Mat& raw, const std::string& where) {
  if (detectDepthEncoding(raw, where) == DepthEncoding::Uint16Mm) return raw.clone();
  cv::Mat depth(raw.rows, raw.cols, CV_16UC1);
  const int n = raw.channels();
  for (int v = 0; v < raw.rows; ++v) {
    const uint8_t* in = raw.ptr<uint8_t>(v);
    uint16_t* out = depth.ptr<uint16_t>(v);
    for (int u = 0; u < raw.cols; ++u) out[u] = static_cast<uint16_t>(in[n * u + 1] * 256 + in[n * u + 2]);
  }
  return depth;
}

cv::Mat encodeDepthMm(const cv::Mat& depthMm, DepthEncoding encoding) {
  CV_Assert(depthMm.type() == CV_16UC1);
  if (encoding == DepthEncoding::Uint16Mm) return depthMm.clone();
  cv::Mat raw(depthMm.rows, depthMm.cols, CV_8UC3);
  for (int v = 0; v < depthMm.rows; ++v) {
    const uint16_t* in = depthMm.ptr<uint16_t>(v);
    uint8_t* out = raw.ptr<uint8_t>(v);
    for (int u = 0; u < depthMm.cols; ++u) {
      out[3 * u + 0] = 0;
      out[3 * u + 1] = static_cast<uint8_t>(in[u] >> 8);
      out[3 * u + 2] = static_cast<uint8_t>(in[u] & 0xff);
    }
  }
  return raw;
}

}  // namespace dtf

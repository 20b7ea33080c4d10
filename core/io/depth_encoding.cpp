#include "core/io/depth_encoding.h"

#include <algorithm>

#include "core/common/error.h"

namespace dtf {

namespace {
constexpr uint16_t kCameraBackgroundMm = 32001;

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
  size_t unusedSet = 0, readings = 0, far = 0;
  int unusedMax = 0;
  for (int v = 0; v < raw.rows; ++v) {
    const uint8_t* in = raw.ptr<uint8_t>(v);
    uint16_t* out = depth.ptr<uint16_t>(v);
    for (int u = 0; u < raw.cols; ++u) {
      const uint8_t* p = in + n * u;
      if (p[0] != 0) {
        ++unusedSet;
        unusedMax = std::max<int>(unusedMax, p[0]);
      }
      out[u] = static_cast<uint16_t>(p[1] * 256 + p[2]);
      // 32001 is what CAMERA25 stores where nothing was rendered: no reading, as the NOCS
      // loader reads it. 65535 is the saturation value (a hole too, later in the reader).
      if (out[u] == kCameraBackgroundMm) out[u] = 0;
      if (out[u] != 0 && out[u] != 65535) {
        ++readings;
        if (out[u] > kMaxPlausibleDepthMm) ++far;
      }
    }
  }
  const std::string layout = "CAMERA-encoded depth has depth = G * 256 + R millimetres and B = 0";
  if (unusedSet > 0)
    throw InputError(where, "3-channel 8-bit image whose first (B) channel is not zero at " + std::to_string(unusedSet) +
                                " of " + std::to_string(raw.total()) + " pixels (up to " + std::to_string(unusedMax) +
                                "): a colour picture, not depth (" + layout + "; REAL depth is 16-bit 1-channel)");
  if (2 * far > readings)
    throw InputError(where, "3-channel 8-bit image that decodes to depths beyond " +
                                std::to_string(kMaxPlausibleDepthMm / 1000) + " m at " + std::to_string(far) + " of " +
                                std::to_string(readings) + " readings: not plausible depth (" + layout + ")");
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

#include "core/io/coord_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.h"

namespace dtf {

cv::Mat decodeCoordMap(const cv::Mat& raw, const cv::Mat& mask, const std::string& where) {
  if (raw.depth() != CV_8U || (raw.channels() != 3 && raw.channels() != 4))
    throw InputError(where, "coordinate map must be an 8-bit 3-channel image, got " + std::to_string(raw.channels()) +
                                " channel(s) of " + (raw.depth() == CV_16U ? "16" : "non-8") + "-bit");
  if (!mask.empty() && mask.size() != raw.size())
    throw InputError(where, "coordinate map is " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) +
                                " but the mask is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const int n = raw.channels();
  cv::Mat coord(raw.rows, raw.cols, CV_32FC3);
  for (int v = 0; v < raw.rows; ++v) {
    const uint8_t* in = raw.ptr<uint8_t>(v);
    cv::Vec3f* out = coord.ptr<cv::Vec3f>(v);
    for (int u = 0; u < raw.cols; ++u) {
      if (!mask.empty() && mask.at<uint8_t>(v, u) == 255) {
        out[u] = cv::Vec3f(nan, nan, nan);
        continue;
      }
      const uint8_t* p = in + n * u;  // B, G, R
      out[u] = cv::Vec3f(p[2] / 255.0f - 0.5f, p[1] / 255.0f - 0.5f, (1.0f - p[0] / 255.0f) - 0.5f);
    }
  }
  return coord;
}

cv::Mat encodeCoordMap(const cv::Mat& coord) {
  CV_Assert(coord.type() == CV_32FC3);
  auto quantise = [](float x) { return static_cast<uint8_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  cv::Mat raw(coord.rows, coord.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < coord.rows; ++v) {
    const cv::Vec3f* in = coord.ptr<cv::Vec3f>(v);
    uint8_t* out = raw.ptr<uint8_t>(v);
    for (int u = 0; u < coord.cols; ++u) {
      const cv::Vec3f& c = in[u];
      if (std::isnan(c[0]) || std::isnan(c[1]) || std::isnan(c[2])) continue;
      out[3 * u + 0] = quantise(0.5f - c[2]);  // B holds 1 - (z + 0.5)
      out[3 * u + 1] = quantise(c[1] + 0.5f);
      out[3 * u + 2] = quantise(c[0] + 0.5f);
    }
  }
  return raw;
}

}  // namespace dtf

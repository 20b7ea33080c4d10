#include "core/io/frame_warnings.h"

#include <array>
#include <cstdio>
#include <opencv2/core.hpp>

#include "core/common/error.h"

namespace dtf {

std::vector<std::string> frameWarnings(const RgbdFrame& frame) {
  std::vector<std::string> out;
  const std::string at = frame.prefix + ": ";
  if (frame.intrinsicsSource.kind == IntrinsicsSource::Kind::Camera25Default ||
      frame.intrinsicsSource.kind == IntrinsicsSource::Kind::Real275Default)
    out.push_back(at + "intrinsics are the " + frame.intrinsicsSource.describe());
  if (frame.colorFileChannels == 1)
    out.push_back(at + "colour image is greyscale (1 channel); the detector was trained on colour and may miss objects");
  if (frame.saturatedDepthPixels > 0 && !frame.depthMm.empty()) {
    char share[32];
    std::snprintf(share, sizeof share, "%.1f%%", 100.0 * frame.saturatedDepthPixels / frame.depthMm.total());
    out.push_back(at + std::to_string(frame.saturatedDepthPixels) + " depth pixel(s) (" + share +
                  ") hold 65535, the 16-bit maximum: treated as no reading");
  }
  if (!frame.depthMm.empty() && cv::countNonZero(frame.depthMm) == 0) out.push_back(at + "depth image has no valid reading (all zero)");
  for (int id : frame.instancesWithoutPixels)
    out.push_back(at + "instance " + std::to_string(id) + " in meta.txt has no pixel in the mask (fully occluded?)");
  if (frame.mask.empty() || frame.depthMm.size() != frame.mask.size()) return out;
  std::array<int, 256> pixels{}, withDepth{};
  for (int v = 0; v < frame.mask.rows; ++v) {
    const uint8_t* m = frame.mask.ptr<uint8_t>(v);
    const uint16_t* d = frame.depthMm.ptr<uint16_t>(v);
    for (int u = 0; u < frame.mask.cols; ++u) {
      ++pixels[m[u]];
      if (d[u] > 0) ++withDepth[m[u]];
    }
  }
  for (const MetaEntry& e : frame.meta)
    if (pixels[e.instanceId] > 0 && withDepth[e.instanceId] == 0)
      out.push_back(at + "instance " + std::to_string(e.instanceId) + " (" + categoryName(e.category) + ") has " +
                    std::to_string(pixels[e.instanceId]) + " mask pixels but no valid depth in them");
  return out;
}

void requireDepthReadings(const RgbdFrame& frame) {
  if (frame.depthMm.empty() || cv::countNonZero(frame.depthMm) > 0) return;
  const std::string depthFile = frame.depthFile.empty() ? frame.prefix + "_depth.png" : frame.depthFile;
  throw InputError(depthFile, frame.saturatedDepthPixels > 0
                                                    ? "every pixel holds 65535 (the 16-bit maximum, no reading): no object can be located"
                                                    : "depth is 0 (no reading) at every pixel: no object can be located");
}

}  // namespace dtf

#include "core/data/scene_contact_sheet.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/io/coord_map.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf {
namespace {

void label(cv::Mat& tile, const std::string& text) {
  cv::putText(tile, text, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(tile, text, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat colorizeDepthMm(const cv::Mat& depthMm, int minMm, int maxMm) {
  cv::Mat scaled;
  depthMm.convertTo(scaled, CV_8U, 255.0 / std::max(1, maxMm - minMm), -255.0 * minMm / std::max(1, maxMm - minMm));
  cv::Mat colored;
  cv::applyColorMap(scaled, colored, cv::COLORMAP_TURBO);
  colored.setTo(cv::Scalar::all(0), depthMm == 0);
  return colored;
}

cv::Mat colorizeMask(const cv::Mat& mask) {
  cv::Mat out(mask.size(), CV_8UC3, cv::Scalar::all(0));
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      const int id = mask.at<std::uint8_t>(v, u);
      if (id == 255) continue;
      // Golden-angle hues: neighbouring ids get far-apart colours.
      cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((id * 47) % 180, 200, 255)), bgr;
      cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
      out.at<cv::Vec3b>(v, u) = bgr.at<cv::Vec3b>(0, 0);
    }
  return out;
}

cv::Mat frameContactSheet(const std::vector<ContactSheetRow>& rows, int tileWidth) {
  std::vector<cv::Mat> lines;
  for (const auto& row : rows) {
    // A real capture has colour and depth only: its mask and coord tiles stay black, labelled so.
    FrameReadOptions read;
    read.annotations = FrameAnnotations::Auto;
    const RgbdFrame f = readNocsFrame(row.prefix, read);
    const bool annotated = !f.mask.empty();
    const cv::Size tile(tileWidth, tileWidth * f.colorBgr.rows / f.colorBgr.cols);
    std::vector<cv::Mat> tiles;
    const cv::Mat black(f.colorBgr.size(), CV_8UC3, cv::Scalar::all(0));
    const cv::Mat coord = f.coord.empty() ? black : encodeCoordMap(f.coord);
    const char* names[4] = {"colour", "depth", annotated ? "mask" : "no mask", annotated ? "coord" : "no coord"};
    const cv::Mat images[4] = {f.colorBgr, colorizeDepthMm(f.depthMm, 300, 1800), annotated ? colorizeMask(f.mask) : black,
                               coord};
    for (int k = 0; k < 4; ++k) {
      cv::Mat t;
      cv::resize(images[k], t, tile, 0, 0, k == 2 ? cv::INTER_NEAREST : cv::INTER_AREA);
      label(t, k == 0 ? row.label + " " + names[k] : std::string(names[k]));
      tiles.push_back(t);
    }
    cv::Mat line;
    cv::hconcat(tiles, line);
    lines.push_back(line);
  }
  cv::Mat sheet;
  if (!lines.empty()) cv::vconcat(lines, sheet);
  return sheet;
}

}  // namespace dtf

#include "core/training/loss_plot.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/io/image_file.h"

namespace dtf {

void writeLossCurvePng(const std::filesystem::path& file, const std::vector<LossSeries>& series,
                       const std::string& title, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 80, right = 20, bottom = 50;
  // The legend sits in rows between the title and the plot, outside the plotted area, so that it
  // covers no line whatever the curves do (inside the plot's top right corner it hid the start of
  // curves that begin high and stay flat).
  const int swatch = 30, swatchGap = 8, entryGap = 24, rowHeight = 20;
  std::vector<cv::Point> legendAt;  // of each entry's swatch, the row's baseline
  {
    int x = left, row = 0;
    for (const auto& s : series) {
      const int w = swatch + swatchGap + cv::getTextSize(s.name, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, nullptr).width;
      if (x > left && x + w > width - right) x = left, ++row;
      legendAt.emplace_back(x, 48 + rowHeight * row);
      x += w + entryGap;
    }
  }
  const int legendRows = legendAt.empty() ? 0 : (legendAt.back().y - 48) / rowHeight + 1;
  const int top = 40 + rowHeight * legendRows;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& s : series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (s.y[i] <= 0) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, std::log10(s.y[i]));
      ymax = std::max(ymax, std::log10(s.y[i]));
    }
  if (xmin > xmax) xmin = 0, xmax = 1, ymin = -3, ymax = 0;
  if (xmax - xmin < 1e-9) xmax = xmin + 1;
  ymin = std::floor(ymin), ymax = std::ceil(ymax);
  if (ymax - ymin < 1) ymax = ymin + 1;
  auto px = [&](double x) { return left + static_cast<int>((x - xmin) / (xmax - xmin) * (width - left - right)); };
  auto py = [&](double ly) { return top + static_cast<int>((ymax - ly) / (ymax - ymin) * (height - top - bottom)); };
  const cv::Scalar axis(0, 0, 0), grid(220, 220, 220);
  for (double e = ymin; e <= ymax + 1e-9; e += 1) {
    cv::line(img, {left, py(e)}, {width - right, py(e)}, grid);
    cv::putText(img, "1e" + std::to_string(static_cast<int>(e)), {8, py(e) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis);
  }
  cv::rectangle(img, {left, top}, {width - right, height - bottom}, axis);
  cv::putText(img, title, {left, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, axis);
  cv::putText(img, "step " + std::to_string(static_cast<long>(xmin)), {left, height - 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis);
  std::string xm = std::to_string(static_cast<long>(xmax));
  cv::putText(img, xm, {width - right - 10 * static_cast<int>(xm.size()), height - 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis);
  const cv::Scalar colors[] = {{200, 80, 20}, {30, 30, 200}, {40, 160, 40}, {150, 40, 150}};
  for (size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    cv::Scalar c = colors[k % 4];
    std::vector<cv::Point> pts;
    for (size_t i = 0; i < s.x.size(); ++i)
      if (s.y[i] > 0) pts.emplace_back(px(s.x[i]), py(std::log10(s.y[i])));
    if (pts.size() > 1) cv::polylines(img, pts, false, c, 2, cv::LINE_AA);
    const cv::Point at = legendAt[k];
    cv::line(img, {at.x, at.y - 4}, {at.x + swatch, at.y - 4}, c, 2);
    cv::putText(img, s.name, {at.x + swatch + swatchGap, at.y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, axis);
  }
  writePngAtomically(file, img);
}

}  // namespace dtf

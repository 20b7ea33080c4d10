// The loss curve's legend stays outside the plotted area, so it hides no part of any curve.
#include "core/training/loss_plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace dtf::nets {
namespace {

// The plot frame: the black rectangle's rows and columns (the first and last rows, then columns,
// where most pixels are black).
cv::Rect plotFrame(const cv::Mat& img) {
  auto black = [&](int y, int x) { return img.at<cv::Vec3b>(y, x) == cv::Vec3b(0, 0, 0); };
  int top = -1, bottom = -1;
  for (int y = 0; y < img.rows; ++y) {
    int n = 0;
    for (int x = 0; x < img.cols; ++x) n += black(y, x);
    if (n > img.cols / 2) (top < 0 ? top : bottom) = y;
  }
  int left = -1, right = -1;
  for (int x = 0; x < img.cols; ++x) {
    int n = 0;
    for (int y = top; y <= bottom; ++y) n += black(y, x);
    if (n > (bottom - top) / 2) (left < 0 ? left : right) = x;
  }
  return cv::Rect(left, top, right - left + 1, bottom - top + 1);
}

// Inside the frame of a plot whose series have no points to draw there is nothing but white
// and the light grid: a legend drawn over the plotted area would show as dark text and swatches.
TEST(TrainingLossPlot, TheLegendCoversNoPartOfThePlottedArea) {
  std::vector<LossSeries> series(4);
  const char* names[] = {"total", "heatmap (focal)", "code (L2)", "segmentation (BCE)"};
  for (int k = 0; k < 4; ++k) {
    series[k].name = names[k];
    series[k].x = {1, 2};
    series[k].y = {0, 0};  // skipped on the log scale
  }
  const auto file = std::filesystem::temp_directory_path() / ("dtf_loss_plot_test_" + std::to_string(::getpid()) + ".png");
  writeLossCurvePng(file, series, "detector training loss");
  const cv::Mat img = cv::imread(file.string(), cv::IMREAD_COLOR);
  std::filesystem::remove(file);
  ASSERT_FALSE(img.empty());
  const cv::Rect frame = plotFrame(img);
  ASSERT_GT(frame.width, img.cols / 2);
  ASSERT_GT(frame.height, img.rows / 2);
  int marked = 0;
  for (int y = frame.y + 1; y < frame.y + frame.height - 1; ++y)
    for (int x = frame.x + 1; x < frame.x + frame.width - 1; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      const bool whiteOrGrid = p == cv::Vec3b(255, 255, 255) || p == cv::Vec3b(220, 220, 220);
      marked += !whiteOrGrid;
    }
  EXPECT_EQ(marked, 0) << "pixels of the legend inside the plot frame " << frame;
  // And the legend is drawn: its coloured swatches lie above the frame.
  int coloured = 0;
  for (int y = 0; y < frame.y; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      coloured += p[0] != p[1] || p[1] != p[2];
    }
  EXPECT_GT(coloured, 4 * 30);
}

}  // namespace
}  // namespace dtf::nets

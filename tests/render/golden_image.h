// f3d-style image tests: compare a rendered picture with a committed baseline PNG under
// tests/render/golden/. A missing baseline is written (to the build folder and to the golden
// path) and the test FAILS, so adding a test is: run it, look at the picture, commit it.
// DTF_UPDATE_GOLDEN=1 rewrites baselines that differ (still failing, so nobody updates by accident).
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "core/io/image_file.h"

namespace dtf::render::test {

// Tolerance, per image. The default: llvmpipe renders byte-identical pictures run to run on one
// Mesa, but another Mesa (or a GPU driver) may round shading differently everywhere (small mean
// difference) and move silhouette and glyph edges by a pixel (few, large differences).
struct GoldenTolerance {
  double meanAbsDifference = 1.0;      // mean over pixels and channels, 0..255
  double largeDifferenceFraction = 0.01;  // share of pixels with some channel off by > 16
};

inline void expectMatchesGolden(const cv::Mat& image, const std::string& name, GoldenTolerance tolerance = {}) {
  namespace fs = std::filesystem;
  const fs::path golden = fs::path(DTF_SOURCE_DIR) / "tests/render/golden" / (name + ".png");
  const fs::path outputDir = fs::path(DTF_BINARY_DIR) / "golden-output";
  fs::create_directories(outputDir);
  writePngAtomically(outputDir / (name + ".png"), image);
  const bool update = std::getenv("DTF_UPDATE_GOLDEN") != nullptr;

  cv::Mat baseline = cv::imread(golden.string(), cv::IMREAD_COLOR);
  if (baseline.empty()) {
    writePngAtomically(golden, image);
    ADD_FAILURE() << "no baseline " << golden << ": wrote the current picture there; look at it and commit it";
    return;
  }
  ASSERT_EQ(baseline.size(), image.size()) << golden;
  cv::Mat diff;
  cv::absdiff(baseline, image, diff);
  cv::Mat perPixel;
  cv::reduce(diff.reshape(1, diff.total()), perPixel, 1, cv::REDUCE_MAX);
  const double mean = cv::mean(diff.reshape(1))[0];
  const double largeFraction = cv::countNonZero(perPixel > 16) / static_cast<double>(diff.total());
  const bool ok = mean <= tolerance.meanAbsDifference && largeFraction <= tolerance.largeDifferenceFraction;
  if (!ok) {
    writePngAtomically(outputDir / (name + ".diff.png"), diff * 4);
    if (update) writePngAtomically(golden, image);
  }
  EXPECT_TRUE(ok) << name << ": mean |difference| " << mean << " (at most " << tolerance.meanAbsDifference
                  << "), pixels off by > 16: " << 100 * largeFraction << "% (at most "
                  << 100 * tolerance.largeDifferenceFraction << "%); picture in " << outputDir
                  << (update ? "; baseline updated" : "");
}

}  // namespace dtf::render::test

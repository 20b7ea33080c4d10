// Small synthetic detector frames for the tests: a grey noisy background at 1.2 m and boxes of a
// category-specific colour at 0.6 m, with their keypoints on the output grid and field codes.
#pragma once
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "nets/detector/config.h"
#include "nets/detector/dataset.h"

namespace dtf::nets::toy {

inline DetectorConfig tinyDetectorConfig() {
  DetectorConfig c;
  c.inputWidth = 64;
  c.inputHeight = 48;
  c.baseWidth = 4;
  c.codeSize = 8;
  c.batchSize = 2;
  c.steps = 30;
  c.learningRate = 1e-2;
  c.learningRateFinalFactor = 1.0;
  c.colorJitter = 0;
  c.logEvery = 1;
  c.checkpointEvery = 1000;
  return c;
}

struct ToyBox {
  int categoryIndex;
  cv::Rect rect;  // input pixels
};

inline DetectorFrame toyFrame(const DetectorConfig& c, const std::vector<ToyBox>& boxes, unsigned seed) {
  DetectorFrame f;
  f.prefix = "toy";
  f.fullSize = cv::Size(c.inputWidth, c.inputHeight);
  f.colorBgr = cv::Mat(f.fullSize, CV_8UC3);
  cv::randu(f.colorBgr, 90, 130);
  f.depthMm = cv::Mat(f.fullSize, CV_16UC1, cv::Scalar(1200));
  f.foreground = cv::Mat(f.fullSize, CV_8UC1, cv::Scalar(0));
  std::mt19937 rng(seed);
  const double s = 1.0 / c.outputStride();
  for (const ToyBox& b : boxes) {
    const cv::Scalar color(40 * b.categoryIndex, 255 - 40 * b.categoryIndex, 128);
    f.colorBgr(b.rect).setTo(color);
    f.depthMm(b.rect).setTo(600);
    f.foreground(b.rect).setTo(1);
    DetectorInstance inst;
    inst.categoryIndex = b.categoryIndex;
    inst.center = cv::Point2f(static_cast<float>((b.rect.x + b.rect.width / 2.0) * s - 0.5),
                              static_cast<float>((b.rect.y + b.rect.height / 2.0) * s - 0.5));
    inst.boxWidth = static_cast<float>(b.rect.width * s);
    inst.boxHeight = static_cast<float>(b.rect.height * s);
    std::normal_distribution<float> n(0, 0.5f);
    for (int i = 0; i < c.codeSize; ++i) inst.code.push_back(n(rng));
    f.instances.push_back(inst);
  }
  return f;
}

}  // namespace dtf::nets::toy

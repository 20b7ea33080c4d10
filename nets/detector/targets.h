// Training targets of the detector on its output grid (stride 4 of the network input):
// CenterNet-style Gaussian keypoints per category, the field's deformation code of each object
// splatted with the same Gaussian, and the foreground mask at the input size.
#pragma once
#include <torch/torch.h>

#include <opencv2/core.hpp>
#include <vector>

namespace dtf::nets {

// One annotated object, in output-grid coordinates.
struct DetectorInstance {
  int categoryIndex = 0;      // 0..5 (categoryIndex of core/common/category.h)
  cv::Point2f center;         // keypoint (a pixel of the object's mask), output-grid pixels
  float boxWidth = 1, boxHeight = 1;  // the mask's bounding box, output-grid pixels
  std::vector<float> code;    // the field's v for this instance; empty when unknown
};

// CenterNet's rule: the largest radius such that a box whose corners are off by it still overlaps
// the true box by minOverlap (the three-case formula of the CenterNet code). Never negative.
double gaussianRadius(double boxHeight, double boxWidth, double minOverlap);

struct DetectorTargets {
  torch::Tensor heatmap;     // [6, h, w], 1 at each object's keypoint, Gaussian around it
  torch::Tensor codes;       // [D, h, w], the code of the object whose Gaussian dominates the pixel
  torch::Tensor codeWeight;  // [1, h, w], that Gaussian's value (0 where no code is known)
};

// Objects whose keypoint falls off the grid are skipped.
DetectorTargets makeDetectorTargets(const std::vector<DetectorInstance>& instances, int width, int height,
                                    int codeSize, double minOverlap);

}  // namespace dtf::nets

// Statistics of depth images that say how a sensor behaves, so that generated frames can be
// compared with real captures (`dtf depth-stats`):
//   - the fraction of pixels without depth;
//   - the hole fraction near depth steps: the pixels within 2 px of a step, where a step joins two
//     readings along a row or column more than 3 cm apart with at most 8 px of holes between them;
//   - the fraction of the holes that lie in small isolated blobs (8-connected, under 50 px);
//   - the flying-pixel fraction: readings more than 1 cm off both neighbours (left and right, or
//     up and down) that themselves differ by more than 3 cm, over all readings;
//   - the 5th, 50th and 95th percentile of the readings;
//   - the residual noise: over non-overlapping 7x7 patches of 49 readings whose median is 0.5-1.5 m
//     and whose span is under 3 cm, the RMS distance of the points to their least-squares plane;
//     the median over the patches.
// Frames are pooled by adding their counts (pixels, holes, the depth histogram, the patch residuals).
#pragma once
#include <array>
#include <cstdint>
#include <vector>
#include <opencv2/core.hpp>

#include "core/geometry/camera_intrinsics.h"

namespace dtf {

struct DepthCounts {
  std::uint64_t pixels = 0, holes = 0, nearStep = 0, nearStepHoles = 0, holesInSmallBlobs = 0, readings = 0,
                flying = 0;
  std::vector<std::uint64_t> histogramMm = std::vector<std::uint64_t>(65536, 0);
  std::vector<float> planeResidualsMm;  // one per usable patch

  void add(const DepthCounts& other);
};

struct DepthStatistics {
  std::uint64_t pixels = 0;
  double holeFraction = 0, nearStepHoleFraction = 0, smallBlobHoleFraction = 0, flyingFraction = 0;
  double p5M = 0, p50M = 0, p95M = 0;  // 0 when there is no reading
  double planeNoiseMm = 0;             // 0 when no patch qualified
  std::size_t planePatches = 0;
};

// depthMm: CV_16UC1 millimetres, 0 = no reading. Throws std::invalid_argument for another type.
DepthCounts countDepth(const cv::Mat& depthMm, const CameraIntrinsics& camera);
DepthStatistics summarizeDepth(const DepthCounts& counts);

}  // namespace dtf

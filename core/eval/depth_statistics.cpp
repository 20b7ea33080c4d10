#include "core/eval/depth_statistics.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <opencv2/imgproc.hpp>

namespace dtf {
namespace {

constexpr int kStepMm = 30;           // a depth step
constexpr int kMaxStepGapPx = 8;      // holes allowed between the two sides of a step
constexpr int kNearStepPx = 2;        // "near" a step
constexpr int kSmallBlobPx = 50;      // a small isolated hole blob has fewer pixels
constexpr int kFlyingMm = 10;         // a flying pixel is this far off both neighbours
constexpr int kPatch = 7;
constexpr int kPatchMinMm = 500, kPatchMaxMm = 1500, kPatchSpanMm = 30;

// Marks the pixels from one reading to the next along a line (row or column) where they form a step.
template <typename At, typename Mark>
void markSteps(int length, At at, Mark mark) {
  int last = -1;
  for (int i = 0; i < length; ++i) {
    const int z = at(i);
    if (z == 0) continue;
    if (last >= 0 && i - last - 1 <= kMaxStepGapPx && std::abs(z - at(last)) > kStepMm)
      for (int j = last; j <= i; ++j) mark(j);
    last = i;
  }
}

}  // namespace

void DepthCounts::add(const DepthCounts& o) {
  pixels += o.pixels;
  holes += o.holes;
  nearStep += o.nearStep;
  nearStepHoles += o.nearStepHoles;
  holesInSmallBlobs += o.holesInSmallBlobs;
  readings += o.readings;
  flying += o.flying;
  for (std::size_t i = 0; i < histogramMm.size(); ++i) histogramMm[i] += o.histogramMm[i];
  planeResidualsMm.insert(planeResidualsMm.end(), o.planeResidualsMm.begin(), o.planeResidualsMm.end());
}

DepthCounts countDepth(const cv::Mat& d, const CameraIntrinsics& k) {
  if (d.type() != CV_16UC1) throw std::invalid_argument("countDepth: the depth image is not CV_16UC1");
  DepthCounts c;
  const int h = d.rows, w = d.cols;
  auto z = [&](int u, int v) -> int { return d.at<std::uint16_t>(v, u); };
  c.pixels = static_cast<std::uint64_t>(h) * w;
  const cv::Mat holes = d == 0;
  c.holes = static_cast<std::uint64_t>(cv::countNonZero(holes));
  c.readings = c.pixels - c.holes;

  cv::Mat step(d.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < h; ++v)
    markSteps(w, [&](int u) { return z(u, v); }, [&](int u) { step.at<std::uint8_t>(v, u) = 255; });
  for (int u = 0; u < w; ++u)
    markSteps(h, [&](int v) { return z(u, v); }, [&](int v) { step.at<std::uint8_t>(v, u) = 255; });
  cv::dilate(step, step, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * kNearStepPx + 1, 2 * kNearStepPx + 1)));
  c.nearStep = static_cast<std::uint64_t>(cv::countNonZero(step));
  c.nearStepHoles = static_cast<std::uint64_t>(cv::countNonZero(step & holes));

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(holes, labels, stats, centroids, 8, CV_32S);
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < kSmallBlobPx) c.holesInSmallBlobs += static_cast<std::uint64_t>(area);
  }

  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int zc = z(u, v);
      if (zc == 0) continue;
      ++c.histogramMm[zc];
      auto flyingBetween = [&](int za, int zb) {
        return za > 0 && zb > 0 && std::abs(za - zb) > kStepMm && std::abs(zc - za) > kFlyingMm && std::abs(zc - zb) > kFlyingMm;
      };
      if ((u > 0 && u + 1 < w && flyingBetween(z(u - 1, v), z(u + 1, v))) ||
          (v > 0 && v + 1 < h && flyingBetween(z(u, v - 1), z(u, v + 1))))
        ++c.flying;
    }

  for (int v0 = 0; v0 + kPatch <= h; v0 += kPatch)
    for (int u0 = 0; u0 + kPatch <= w; u0 += kPatch) {
      int values[kPatch * kPatch], count = 0;
      for (int v = v0; v < v0 + kPatch; ++v)
        for (int u = u0; u < u0 + kPatch; ++u) values[count++] = z(u, v);
      const auto [lo, hi] = std::minmax_element(values, values + count);
      if (*lo == 0 || *hi - *lo >= kPatchSpanMm) continue;
      std::nth_element(values, values + count / 2, values + count);
      if (values[count / 2] < kPatchMinMm || values[count / 2] > kPatchMaxMm) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
      for (int v = v0; v < v0 + kPatch; ++v)
        for (int u = u0; u < u0 + kPatch; ++u) {
          const Eigen::Vector3d p = k.backProject(u, v, z(u, v));  // millimetres
          mean += p;
          second += p * p.transpose();
        }
      mean /= count;
      const Eigen::Matrix3d covariance = second / count - mean * mean.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance, Eigen::EigenvaluesOnly);
      c.planeResidualsMm.push_back(static_cast<float>(std::sqrt(std::max(0.0, solver.eigenvalues()(0)))));
    }
  return c;
}

DepthStatistics summarizeDepth(const DepthCounts& c) {
  DepthStatistics s;
  s.pixels = c.pixels;
  auto ratio = [](std::uint64_t a, std::uint64_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); };
  s.holeFraction = ratio(c.holes, c.pixels);
  s.nearStepHoleFraction = ratio(c.nearStepHoles, c.nearStep);
  s.smallBlobHoleFraction = ratio(c.holesInSmallBlobs, c.holes);
  s.flyingFraction = ratio(c.flying, c.readings);
  if (c.readings > 0) {
    const double qs[3] = {0.05, 0.5, 0.95};
    double* out[3] = {&s.p5M, &s.p50M, &s.p95M};
    for (int q = 0; q < 3; ++q) {
      const double target = qs[q] * static_cast<double>(c.readings);
      std::uint64_t cumulative = 0;
      for (std::size_t mm = 1; mm < c.histogramMm.size(); ++mm) {
        cumulative += c.histogramMm[mm];
        if (static_cast<double>(cumulative) >= target) {
          *out[q] = mm / 1000.0;
          break;
        }
      }
    }
  }
  s.planePatches = c.planeResidualsMm.size();
  if (!c.planeResidualsMm.empty()) {
    std::vector<float> r = c.planeResidualsMm;
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    s.planeNoiseMm = r[r.size() / 2];
  }
  return s;
}

}  // namespace dtf

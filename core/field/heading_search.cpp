#include "core/field/heading_search.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/field/sdf_fit_residual.h"

namespace dtf::field {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Forward-difference step of the SDF gradient, and the largest move of one Gauss-Newton step
// (canonical units: a tenth of a step would be noise, a larger move jumps to another surface).
constexpr float kGradientStep = 0.01f, kMaxMove = 0.05f;

struct HeadingFit {
  double heading = 0;                            // radians about the pose's own y axis
  Eigen::Vector3f shift = Eigen::Vector3f::Zero();  // canonical move of the points
  float residual = 0;
};

// Scores headings of one shape against one set of points. The points are canonicalised once
// under the input pose; turning the pose by theta about its y axis turns them by -theta.
class HeadingScorer {
 public:
  HeadingScorer(const FieldEvaluator& shape, std::vector<Eigen::Vector3f> canonical, const HeadingSearchOptions& o)
      : shape_(shape), canonical_(std::move(canonical)), o_(o) {}

  HeadingFit fit(double heading, Eigen::Vector3f shift) {
    const Eigen::Matrix3f turnBack = rotationAboutY(-heading).cast<float>();
    std::vector<Eigen::Vector3f> turned(canonical_.size());
    for (size_t i = 0; i < canonical_.size(); ++i) turned[i] = turnBack * canonical_[i];
    for (int step = 0; step < o_.translationSteps; ++step) shift += gaussNewtonMove(turned, shift);
    return {heading, shift, residual(turned, shift)};
  }

  size_t evaluations() const { return evaluations_; }

 private:
  // One Gauss-Newton step on sum sdf(p + shift)^2 over the points within the clamp (the others
  // are not on this shape's surface anywhere near, and would only pull it off).
  Eigen::Vector3f gaussNewtonMove(const std::vector<Eigen::Vector3f>& turned, const Eigen::Vector3f& shift) {
    const size_t n = turned.size();
    std::vector<Eigen::Vector3f> probe;
    probe.reserve(4 * n);
    for (const auto& p : turned) probe.push_back(p + shift);
    for (int axis = 0; axis < 3; ++axis)
      for (size_t i = 0; i < n; ++i) probe.push_back(probe[i] + kGradientStep * Eigen::Vector3f::Unit(axis));
    shape_.sdf(probe, sdf_);
    evaluations_ += probe.size();
    Eigen::Matrix3f jtj = Eigen::Matrix3f::Zero();
    Eigen::Vector3f jtr = Eigen::Vector3f::Zero();
    for (size_t i = 0; i < n; ++i) {
      if (std::abs(sdf_[i]) >= o_.clamp) continue;
      const Eigen::Vector3f g((sdf_[n + i] - sdf_[i]) / kGradientStep, (sdf_[2 * n + i] - sdf_[i]) / kGradientStep,
                              (sdf_[3 * n + i] - sdf_[i]) / kGradientStep);
      jtj += g * g.transpose();
      jtr += g * sdf_[i];
    }
    // Damped: a direction no inlier constrains (points on one flat face) does not move.
    jtj += (1e-3f * std::max(jtj.trace(), 1e-6f)) * Eigen::Matrix3f::Identity();
    Eigen::Vector3f move = -jtj.ldlt().solve(jtr);
    const float length = move.norm();
    if (!std::isfinite(length)) return Eigen::Vector3f::Zero();
    return length > kMaxMove ? Eigen::Vector3f(move * (kMaxMove / length)) : move;
  }

  float residual(const std::vector<Eigen::Vector3f>& turned, const Eigen::Vector3f& shift) {
    std::vector<Eigen::Vector3f> moved(turned.size());
    for (size_t i = 0; i < turned.size(); ++i) moved[i] = turned[i] + shift;
    shape_.sdf(moved, sdf_);
    evaluations_ += moved.size();
    return clampedMeanAbs(sdf_, o_.clamp);
  }

  const FieldEvaluator& shape_;
  std::vector<Eigen::Vector3f> canonical_;
  const HeadingSearchOptions& o_;
  std::vector<float> sdf_;
  size_t evaluations_ = 0;
};

// The pose turned by the fit's heading about its own y axis, and moved so that the canonical
// points land where the fit shifted them: p_canonical + shift = R'^T (x - t') / s.
ObjectPose applyFit(const ObjectPose& pose, const HeadingFit& fit) {
  ObjectPose out = pose;
  out.R = pose.R * rotationAboutY(fit.heading);
  out.t = pose.t - pose.scale() * out.R * fit.shift.cast<double>();
  return out;
}

}  // namespace

HeadingSearchResult searchHeading(const FieldEvaluator& shape, const std::vector<Eigen::Vector3f>& points,
                                  const ObjectPose& pose, const HeadingSearchOptions& o) {
  HeadingSearchResult result;
  result.pose = pose;
  if (points.size() < 8 || o.coarseHeadings < 1) return result;
  const Eigen::Matrix3d Rt = pose.R.transpose();
  const double s = std::max(pose.scale(), 1e-9);
  const size_t stride = std::max<size_t>(1, (points.size() + o.points - 1) / std::max<size_t>(1, o.points));
  std::vector<Eigen::Vector3f> canonical;
  for (size_t i = 0; i < points.size(); i += stride)
    canonical.push_back((Rt * (points[i].cast<double>() - pose.t) / s).cast<float>());
  HeadingScorer scorer(shape, std::move(canonical), o);

  // Coarse headings all round, or over the span around the pose stage's heading (0, +step,
  // -step, +2 step, ...); the first is the pose stage's own.
  const bool local = o.coarseSpanDeg < 360;
  const double coarseStep = (local ? o.coarseSpanDeg * kPi / 180 : 2 * kPi) / o.coarseHeadings;
  std::vector<HeadingFit> fits;
  for (int k = 0; k < o.coarseHeadings; ++k) {
    const double heading = local ? coarseStep * ((k + 1) / 2) * (k % 2 ? 1 : -1) : 2 * kPi * k / o.coarseHeadings;
    fits.push_back(scorer.fit(heading, Eigen::Vector3f::Zero()));
  }
  const float startResidual = fits[0].residual;
  std::sort(fits.begin(), fits.end(), [](const HeadingFit& a, const HeadingFit& b) { return a.residual < b.residual; });
  // Finer turns around the best two (two, because the coarse step can straddle the true heading
  // and leave its neighbour second).
  fits.resize(std::min<size_t>(2, fits.size()));
  double step = coarseStep;
  for (int round = 0; round < o.fineRounds; ++round) {
    step /= 2;
    for (HeadingFit& best : fits)
      for (double turn : {-step, step}) {
        HeadingFit candidate = scorer.fit(best.heading + turn, best.shift);
        if (candidate.residual < best.residual) best = candidate;
      }
  }
  const HeadingFit& best = fits[0].residual <= fits.back().residual ? fits[0] : fits.back();
  result.startResidual = startResidual;
  result.evaluations = scorer.evaluations();
  if (best.residual < o.switchRatio * startResidual) {
    result.pose = applyFit(pose, best);
    result.residual = best.residual;
    result.changed = true;
  } else {
    result.residual = startResidual;
  }
  return result;
}

}  // namespace dtf::field

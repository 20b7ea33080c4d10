#include "nets/pipeline/refine_iterative.h"

#include <algorithm>

namespace dtf::nets {
namespace {
std::vector<Eigen::Vector3f> everyKth(const std::vector<Eigen::Vector3f>& points, int most) {
  const size_t n = static_cast<size_t>(std::max(1, most));
  if (points.size() <= n) return points;
  const size_t k = (points.size() + n - 1) / n;
  std::vector<Eigen::Vector3f> out;
  for (size_t i = 0; i < points.size(); i += k) out.push_back(points[i]);
  return out;
}
}  // namespace

RefineResult refinePose(PoseNetwork& net, FieldModel& field, const PoseQuery& fullQuery, const ObjectPose& initial,
                        int iterations, int poseSubsets, const RefineOptions& o) {
  PoseQuery query = fullQuery;
  query.points = everyKth(fullQuery.points, o.maxPoints);
  const double clamp = o.alignment.residualClamp;
  RefineResult res;
  res.pose = initial;
  res.deformCode = query.deformCode;
  res.initialLoss = fieldFitLoss(field, query.category, res.deformCode, query.points, initial, clamp);
  res.finalLoss = res.initialLoss;
  res.inliers = static_cast<int>(query.points.size());
  PoseQuery current = query;
  for (int it = 0; it < iterations; ++it) {
    if (it > 0) {
      // Re-run the regression on the updated points and code; keep it only if the field fits better.
      current.deformCode = res.deformCode;
      ObjectPose again = estimatePoses(net, {current}, 1 + it, poseSubsets)[0];
      if (fieldFitLoss(field, query.category, res.deformCode, current.points, again, clamp) <
          fieldFitLoss(field, query.category, res.deformCode, current.points, res.pose, clamp))
        res.pose = again;
    }
    SdfAlignmentResult a = alignToField(field, query.category, res.deformCode, current.points, res.pose, o.alignment);
    if (a.finalLoss < a.initialLoss) {
      res.pose = a.pose;
      res.deformCode = a.deformCode;
    }
    std::vector<float> residual;
    res.finalLoss = fieldFitLoss(field, query.category, res.deformCode, query.points, res.pose, clamp, &residual);
    std::vector<Eigen::Vector3f> inliers;
    for (size_t i = 0; i < query.points.size(); ++i)
      if (residual[i] < o.inlierThreshold) inliers.push_back(query.points[i]);
    current.points = static_cast<int>(inliers.size()) >= o.minInliers ? inliers : query.points;
    res.inliers = static_cast<int>(current.points.size());
  }
  return res;
}

}  // namespace dtf::nets

#include "nets/pipeline/category_check.h"

#include <ATen/Parallel.h>

#include <algorithm>

#include "core/common/error.h"
#include "nets/field/weights_export.h"

namespace dtf::nets {
namespace {
// The visible part of an object spans at least a fifth of its box diagonal and at most the
// diagonal (plus noise and mask bleed), in the canonical frame of a plausible pose.
constexpr float kMinCanonicalExtent = 0.2f, kMaxCanonicalExtent = 1.6f;
// 128 and 256 points gave the same validation table; 64 lost an object.
constexpr size_t kResidualPoints = 128;
}  // namespace

std::shared_ptr<const field::CategoryShapeSet> categoryShapeSet(FieldModel& field) {
  return std::make_shared<const field::CategoryShapeSet>(plainFieldWeights(field));
}

float shapeFitResidual(const field::CategoryShapeSet& shapes, Category category, const std::vector<Eigen::Vector3f>& points,
                       const ObjectPose& pose, float clamp) {
  if (points.empty()) return clamp;
  const Eigen::Matrix3d Rt = pose.R.transpose();
  const double s = std::max(pose.scale(), 1e-6);
  // Every k-th point, at most kResidualPoints: a mask holds thousands.
  const size_t stride = (points.size() + kResidualPoints - 1) / kResidualPoints;
  std::vector<Eigen::Vector3f> canonical;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (size_t i = 0; i < points.size(); i += stride) {
    canonical.push_back((Rt * (points[i].cast<double>() - pose.t) / s).cast<float>());
    lo = lo.cwiseMin(canonical.back());
    hi = hi.cwiseMax(canonical.back());
  }
  // A pose whose box dwarfs the points (or is dwarfed by them) squeezes them into a speck that
  // some surface passes through: such a hypothesis is not a fit, whatever its SDF says.
  const float extent = (hi - lo).maxCoeff();
  if (extent < kMinCanonicalExtent || extent > kMaxCanonicalExtent) return clamp;
  return shapes.bestFitResidual(category, canonical, clamp);
}

std::vector<Category> categoriesToTry(Category detected, const std::vector<float>& categoryScores,
                                      const CategoryCheckOptions& options) {
  std::vector<Category> out{detected};
  if (!options.enabled) return out;
  for (size_t k = 0; k < categoryScores.size() && k < kCategories.size(); ++k)
    if (kCategories[k] != detected && categoryScores[k] >= options.minHeatmapScore) out.push_back(kCategories[k]);
  return out;
}

std::vector<std::vector<CategoryCandidate>> fitCategoryCandidates(PoseNetwork& pose, FieldModel& field,
                                                                  const std::vector<PoseQuery>& queries,
                                                                  const std::vector<ObjectPose>& detectedPoses,
                                                                  const std::vector<std::vector<Category>>& tries,
                                                                  const CategoryCheckOptions& options) {
  std::vector<PoseQuery> hypotheses;
  const long vDim = field.net->deformCodes.size(1);
  for (size_t i = 0; i < queries.size(); ++i)
    for (size_t k = 1; k < tries[i].size(); ++k) {
      PoseQuery q;
      q.category = tries[i][k];
      q.points = queries[i].points;
      torch::Tensor g = field.net->categoryCodes.index({categoryIndex(q.category)}).detach().cpu().contiguous();
      q.templateCode.assign(g.data_ptr<float>(), g.data_ptr<float>() + g.numel());
      q.deformCode.assign(static_cast<size_t>(vDim), 0.0f);
      hypotheses.push_back(std::move(q));
    }
  std::vector<std::vector<CategoryCandidate>> out(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i].push_back(CategoryCandidate{tries[i].at(0), detectedPoses.at(i), 0.0f});
  if (hypotheses.empty()) return out;
  const std::shared_ptr<const field::CategoryShapeSet> shapes = options.shapes ? options.shapes : categoryShapeSet(field);
  const std::vector<ObjectPose> poses = estimatePoses(pose, hypotheses);
  size_t h = 0;
  std::vector<std::pair<size_t, size_t>> scored;  // (object, candidate)
  for (size_t i = 0; i < queries.size(); ++i) {
    if (tries[i].size() < 2) continue;
    scored.emplace_back(i, 0);
    for (size_t k = 1; k < tries[i].size(); ++k) {
      out[i].push_back({tries[i][k], poses[h++], 0.0f});
      scored.emplace_back(i, k);
    }
  }
  // The residuals are independent and run on the plain evaluator: spread them over torch's
  // intra-op threads (as many as the pipeline was given; one thread runs them in turn).
  at::parallel_for(0, static_cast<int64_t>(scored.size()), 1, [&](int64_t begin, int64_t end) {
    for (int64_t j = begin; j < end; ++j) {
      const auto [i, k] = scored[static_cast<size_t>(j)];
      CategoryCandidate& c = out[i][k];
      c.residual = shapeFitResidual(*shapes, c.category, queries[i].points, c.pose, options.residualClamp);
    }
  });
  return out;
}

size_t chooseCategory(const std::vector<CategoryCandidate>& candidates, const CategoryCheckOptions& options) {
  if (candidates.size() < 2) return 0;
  size_t best = 1;
  for (size_t k = 2; k < candidates.size(); ++k)
    if (candidates[k].residual < candidates[best].residual) best = k;
  return candidates[best].residual < options.switchRatio * candidates[0].residual ? best : 0;
}

}  // namespace dtf::nets

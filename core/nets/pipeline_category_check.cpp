#include "core/nets/pipeline_category_check.h"

#include <algorithm>

#include "core/common/error.h"

namespace dtf::nets {
namespace {
// The visible part of an object spans at least a fifth of its box diagonal and at most the
// diagonal (plus noise and mask bleed), in the canonical frame of a plausible pose.
constexpr float kMinCanonicalExtent = 0.2f, kMaxCanonicalExtent = 1.6f;
constexpr size_t kResidualPoints = 256;
}  // namespace

float shapeFitResidual(FieldModel& field, Category category, const std::vector<Eigen::Vector3f>& points,
                          const ObjectPose& pose, float clamp) {
  if (points.empty()) return clamp;
  torch::NoGradGuard noGrad;
  const Eigen::Matrix3d Rt = pose.R.transpose();
  const double s = std::max(pose.scale(), 1e-6);
  // Every k-th point, at most kResidualPoints: a mask holds thousands, and each one goes through
  // the field once per shape tried.
  const size_t stride = (points.size() + kResidualPoints - 1) / kResidualPoints;
  const long count = static_cast<long>((points.size() + stride - 1) / stride);
  torch::Tensor canonical = torch::empty({count, 3});
  auto a = canonical.accessor<float, 2>();
  for (long i = 0; i < count; ++i) {
    const Eigen::Vector3d q = Rt * (points[static_cast<size_t>(i) * stride].cast<double>() - pose.t) / s;
    for (int k = 0; k < 3; ++k) a[i][k] = static_cast<float>(q[k]);
  }
  // A pose whose box dwarfs the points (or is dwarfed by them) squeezes them into a speck that
  // some surface passes through: such a hypothesis is not a fit, whatever its SDF says.
  const float extent = (std::get<0>(canonical.max(0)) - std::get<0>(canonical.min(0))).max().item<float>();
  if (extent < kMinCanonicalExtent || extent > kMaxCanonicalExtent) return clamp;
  const torch::Device device = field.net->categoryCodes.device();
  torch::Tensor g = field.net->categoryCodes.index({categoryIndex(category)}).unsqueeze(0);
  // The category's template and each of its training shapes: the best of them, because a
  // category's mean shape can be far from every real one (the can's template is not a can).
  std::vector<long> rows;
  for (size_t i = 0; i < field.categories.size(); ++i)
    if (field.categories[i] == category) rows.push_back(static_cast<long>(i));
  const long n = canonical.size(0), k = static_cast<long>(rows.size()) + 1;
  torch::Tensor v = torch::zeros({k, field.net->deformCodes.size(1)}, g.options());
  if (!rows.empty()) v.slice(0, 1) = field.net->deformCodes.index_select(0, torch::tensor(rows, torch::kLong).to(device));
  torch::Tensor p = canonical.to(device).repeat({k, 1});
  torch::Tensor codes = v.repeat_interleave(n, 0);
  torch::Tensor sdf = field.net->deformedSdf(p, codes, g).sdf.reshape({k, n});
  torch::Tensor perShape = sdf.abs().clamp_max(clamp).mean(1);
  return perShape.min().item<float>();
}

bool categoryCheckEnabled(const std::string& mode, int refineIterations, const std::string& option) {
  if (mode == "auto") return refineIterations > 0;
  if (mode == "on" || mode == "off") return mode == "on";
  throw InputError(option, "must be auto, on or off, got '" + mode + "'");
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
                                                                  const std::vector<std::vector<Category>>& tries,
                                                                  const CategoryCheckOptions& options) {
  std::vector<PoseQuery> hypotheses;
  const long vDim = field.net->deformCodes.size(1);
  for (size_t i = 0; i < queries.size(); ++i)
    for (Category c : tries[i]) {
      PoseQuery q;
      q.category = c;
      q.points = queries[i].points;
      torch::Tensor g = field.net->categoryCodes.index({categoryIndex(c)}).detach().cpu().contiguous();
      q.templateCode.assign(g.data_ptr<float>(), g.data_ptr<float>() + g.numel());
      q.deformCode.assign(static_cast<size_t>(vDim), 0.0f);
      hypotheses.push_back(std::move(q));
    }
  std::vector<ObjectPose> poses = hypotheses.empty() ? std::vector<ObjectPose>() : estimatePoses(pose, hypotheses);
  std::vector<std::vector<CategoryCandidate>> out(queries.size());
  size_t h = 0;
  for (size_t i = 0; i < queries.size(); ++i)
    for (Category c : tries[i]) {
      CategoryCandidate cand{c, poses[h++], 0.0f};
      cand.residual = shapeFitResidual(field, c, queries[i].points, cand.pose, options.residualClamp);
      out[i].push_back(cand);
    }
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

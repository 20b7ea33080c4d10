// Codes for shapes the field never saw, by back-propagation through the frozen networks
// (auto-decoding, DeepSDF-style): a fixed number of Adam steps on the code alone, from
//   (a) SDF samples of the full shape, or
//   (b) a partial, noisy point cloud in the canonical frame (what the pose step hands over):
//       its points are surface targets (SDF 0), and, when the viewing direction is known, points
//       a little in front of them along the ray must be outside (hinge on SDF >= 0).
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/data/sdf_samples.h"
#include "nets/field/query.h"

namespace dtf::nets {

struct CodeFitData {
  std::vector<Eigen::Vector3f> points;  // with target SDF values
  std::vector<float> sdf;
  std::vector<Eigen::Vector3f> outsidePoints;  // known free space
};

// Volume samples with their SDF plus surface points with 0 (surfaceFraction of the whole).
CodeFitData fitDataFromSdfSamples(const SdfSamples& samples, float surfaceFraction = 0.2f);
// Observed surface points; viewDirection (unit, from the camera towards the object, canonical
// frame) adds free-space points 0.005..0.05 in front of each observed point.
CodeFitData fitDataFromObservedPoints(const std::vector<Eigen::Vector3f>& points,
                                      const std::optional<Eigen::Vector3f>& viewDirection, uint32_t seed = 1);

struct CodeFitResult {
  FieldCode code;
  double finalLoss = 0;   // data term of the last step
  double milliseconds = 0;
  int steps = 0;
};

// What to fit: the deformation code v under g_category (the field), or a DeepSDF-style template
// code z without deformation (the paper's Table 3 case 2). Starts from v = 0 / z = g_category.
enum class FitTarget { DeformationCode, TemplateCode };

// Called after each optimisation step with the steps done and the steps in all (for progress).
using CodeFitProgress = std::function<void(int done, int total)>;

// Steps, points per step, learning rate and code regulariser from the model's config.
CodeFitResult fitCode(FieldModel& model, Category category, FitTarget target, const CodeFitData& data,
                      torch::Device device = torch::kCPU, uint32_t seed = 1, const CodeFitProgress& progress = {});

// Tries every category and keeps the lowest final loss (6x the cost); for `dtf field fit`
// without --category. progress counts the steps of all six fits.
CodeFitResult fitCodeAnyCategory(FieldModel& model, FitTarget target, const CodeFitData& data,
                                 torch::Device device = torch::kCPU, uint32_t seed = 1,
                                 const CodeFitProgress& progress = {});

}  // namespace dtf::nets

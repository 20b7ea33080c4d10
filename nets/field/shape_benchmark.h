// The shape benchmark (`dtf field eval`): on unseen test instances, the Chamfer
// distance (x 1e3, docs/PROTOCOL.md section 6) between the truth and
//   template_only  the category template g_i, no deformation,
//   deepsdf        a DeepSDF-style code z fitted through T alone (the paper's Table 3 case 2),
//   field          a deformation code v fitted through the full field,
//   floor          the truth against an independent sampling of itself (what 1024 points allow),
// with 1024 points a side (uniform random area-weighted sampling, sampleSurfaceUniform) and densely
// with 30,000 a side. Codes are fitted from full SDF samples or from a single-view partial cloud.
#pragma once
#include <torch/torch.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/samples/field_shapes.h"
#include "nets/field/model.h"

namespace dtf::nets {

struct ShapeBenchmarkOptions {
  std::string from = "sdf";  // "sdf" or "partial"
  int resolution = 64;       // marching cubes of the reconstructions
  int points = 1024;
  int densePoints = 30000;
  int partialPoints = 1024;
  float partialNoise = 0.005f;  // diagonal-1 units
  uint32_t seed = 7;
  torch::Device device = torch::kCPU;
  std::function<void(int done, int total)> progress;
};

struct BenchmarkInstance {
  FieldShape shape;
  TriangleMesh truth;  // canonical mesh
};

// Returns {"chamfer_x1e3": {...}, "dense_chamfer_x1e3": {...}, "protocol": {...}, "per_instance": [...],
// "timing_ms": {...}}; each method's STATS = {"mean", "std", "per_category"}: per_category is the mean
// over that category's instances, mean and std are over the categories (as the paper reports).
nlohmann::json runShapeBenchmark(FieldModel& model, const std::vector<BenchmarkInstance>& instances,
                                 const ShapeBenchmarkOptions& options);

// The table `dtf field eval` prints.
std::string shapeBenchmarkTable(const nlohmann::json& result);

}  // namespace dtf::nets

// The thin-structure benchmark (`dtf field thin-parts`): do the field's reconstructions keep the
// thin parts of their truth - mug walls and handles, laptop lids, bowl walls? For each instance
// of a data set's split (one data set per seed), a deformation code is fitted from its SDF
// samples (as `dtf field pictures` does), meshed by each extraction asked for, and measured
// against the truth with core/geometry/thin_structure_coverage.h: connected pieces of the
// reconstruction against the truth's, and the fraction of the truth's thin surface (local
// thickness under a few mm at the instance's metric size) within 1 mm of the reconstruction.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/data/sdf_samples.h"
#include "core/data/shape_params.h"
#include "core/field/field_mesh.h"
#include "core/geometry/thin_structure_coverage.h"
#include "nets/field/model.h"

namespace dtf::nets {

// One way of meshing a code: core/field's extraction, optionally reading T from the template
// grid (the viewer's latent editor).
struct ThinPartsExtraction {
  std::string name;  // e.g. "sparse-128"
  field::ShapeMeshOptions mesh;
  bool templateGrid = false;
};

// "sparse", "dense", "walk" (one walked level) or "walk+grid" at a resolution; throws
// std::invalid_argument for another mode.
ThinPartsExtraction thinPartsExtraction(const std::string& mode, int resolution);

struct ThinPartsInstance {
  std::string name, data;  // instance name and the data set folder it came from
  Category category = Category::Distractor;
  TriangleMesh truth;      // the data set's canonical mesh
  SdfSamples samples;
  ShapeParams params;      // for the exact SDF and parts (core/data/metric_shape.h)
  double metricScale = 1;
};

// The procedural instances of `split` in data/instances/index.json (mesh instances, which have no
// analytic truth, are skipped), at most maxPerCategory per category (0: all). Throws InputError
// naming the file when the index or an instance file is bad, or when the split has none.
std::vector<ThinPartsInstance> loadThinPartsInstances(const std::filesystem::path& data, const std::string& split,
                                                      int maxPerCategory = 0);

struct ThinPartsOptions {
  std::vector<ThinPartsExtraction> extractions;
  ThinStructureOptions measure;
  // "fit": a code fitted to the SDF samples; "trained": the instance's code learnt in training
  // (training instances only).
  std::string codes = "fit";
  int fitSteps = 0;  // 0: the model's inference steps
  torch::Device device = torch::kCPU;
  std::function<void(int done, int total)> progress;
};

// {"protocol": {...}, "per_instance": [...], "summary": {extraction: {category: {...}}}}.
nlohmann::json runThinPartsBenchmark(FieldModel& model, const std::vector<ThinPartsInstance>& instances,
                                     const ThinPartsOptions& options);

// The per-category table `dtf field thin-parts` prints, one block per extraction.
std::string thinPartsTable(const nlohmann::json& result);

}  // namespace dtf::nets

// Asking a trained field about points: which code to use (a category template g_i, an instance's
// deformation code v, a plain DeepSDF-style code z, or a blend of two), batched SDF evaluation
// without autograd, dense correspondence to the template, and mesh extraction with the sparse
// marching cubes of core/geometry.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <vector>

#include "core/field/shape_code.h"
#include "core/geometry/marching_cubes_grid.h"
#include "core/geometry/triangle_mesh.h"
#include "nets/field/model.h"

namespace dtf::nets {

// The shape a field evaluation describes (core/field/shape_code.h). deformed: SDF(p) =
// T(p + o(p, v), templateCode) + ds; otherwise SDF(p) = T(p, templateCode).
using FieldCode = field::ShapeCode;

FieldCode categoryTemplateCode(FieldModel& model, Category category);  // g_i, no deformation
FieldCode instanceFieldCode(FieldModel& model, int instance);          // g of its category + its v
FieldCode instanceTemplateCode(FieldModel& model, int instance);       // its stage-1 z
// (1 - t) a + t b, code by code; deformed when either is (a missing v counts as zero).
FieldCode interpolateCodes(const FieldCode& a, const FieldCode& b, float t);

// SDF at every point, batches of at most batchSize points.
std::vector<float> evaluateField(FieldModel& model, const FieldCode& code, const std::vector<Eigen::Vector3f>& points,
                                 torch::Device device = torch::kCPU, int batchSize = 1 << 16);
// The same as a callback for marching cubes.
BatchedField batchedField(FieldModel& model, const FieldCode& code, torch::Device device = torch::kCPU);

// Dense correspondence: the template coordinate p + o(p, v) of each point (p itself when the
// code is not deformed). The viewer colours instance surfaces by it.
std::vector<Eigen::Vector3f> templateCoordinates(FieldModel& model, const FieldCode& code,
                                                 const std::vector<Eigen::Vector3f>& points,
                                                 torch::Device device = torch::kCPU);

struct FieldMeshOptions {
  int resolution = 64;    // cells per axis over [-0.55, 0.55]^3
  bool sparse = true;     // sparse (coarse-to-fine) or dense marching cubes
  float lipschitzBound = 2.0f;  // a learned SDF is only roughly a distance: refine generously
  // On the CPU the mesh is extracted with core/field's evaluator (same triangles, several times
  // faster); true keeps libtorch's (benchmarks and the tests that compare the two).
  bool libtorchEvaluator = false;
};
TriangleMesh extractFieldMesh(FieldModel& model, const FieldCode& code, const FieldMeshOptions& options = {},
                              torch::Device device = torch::kCPU, MarchingCubesStats* stats = nullptr);

// Codes as JSON ({"category", "deformed", "template_code", "deform_code"}) for `dtf field fit`
// and `dtf field mesh --code`. fieldCodeFromJson throws InputError naming `where` on bad content
// or on code lengths that do not match the model.
nlohmann::json fieldCodeToJson(const FieldCode& code);
FieldCode fieldCodeFromJson(const nlohmann::json& j, const FieldModel& model, const std::string& where);

}  // namespace dtf::nets

// One procedural object instance in the canonical NOCS frame: y up, centred at the centre of its
// tight bounding box, scaled so that the box diagonal is 1 (the per-category orientation, e.g. the
// mug handle towards +x, is in docs/SHAPES.md). Its signed distance is the analytic one of the
// metric shape under the same similarity, sdf(p) = sdfMetric(p * L + c) / L, so it is a true
// distance (Lipschitz 1, exact near the surface); the mesh is its zero level set from marching
// cubes. Generation is deterministic: the same category and seed (or parameters) give the same
// bytes.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/shape_params.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct ShapeInstance {
  Category category = Category::Bottle;
  std::string name;             // e.g. "mug_0007" (empty when generated from bare parameters)
  ShapeParams params;           // the values that define the shape (shapeParamRanges order)
  Eigen::Vector3d metricSize;   // tight box extents along x, y, z in metres
  double metricScale = 1;       // L: metres per canonical unit (the metric box diagonal)
  TriangleMesh mesh;            // canonical, watertight, counter-clockwise from outside, with normals
  std::vector<uint8_t> vertexParts;     // per mesh vertex: index into partNames
  std::vector<std::string> partNames;   // e.g. {"body", "handle"}
  std::function<float(const Eigen::Vector3f&)> sdf;  // canonical signed distance, negative inside
  std::function<int(const Eigen::Vector3f&)> part;   // nearest part of a canonical point
};

struct ShapeMeshOptions {
  int resolution = 128;  // marching-cubes cells across [-0.55, 0.55] (must be 8 * 2^k for sparsity)
};

// Draws the parameters from `seed` and builds the instance.
ShapeInstance generateShape(Category category, uint64_t seed, const ShapeMeshOptions& options = {});
// Builds the instance with the given parameters (every name of shapeParamRanges(category) must be
// present; throws InputError otherwise). Values outside the ranges are used as given, with no
// guarantee that the shape stays valid.
ShapeInstance generateShape(Category category, const ShapeParams& params, const ShapeMeshOptions& options = {});

// The canonical signed distance at many points (what the sampler and the tests use).
std::vector<float> evaluateSdf(const ShapeInstance& shape, const std::vector<Eigen::Vector3f>& points);

}  // namespace dtf

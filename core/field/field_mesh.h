// Mesh extraction from one shape code of the libtorch-free evaluator: the sparse (or dense)
// marching cubes of core/geometry over [-0.55, 0.55]^3, in the canonical frame (diagonal 1).
#pragma once
#include "core/field/field_evaluator.h"
#include "core/geometry/marching_cubes_grid.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf::field {

struct ShapeMeshOptions {
  int resolution = 64;          // cells per axis
  bool sparse = true;
  float lipschitzBound = 1.5f;  // see SparseMarchingCubesOptions; the learned SDF is steeper than 1 in places
  int threads = 1;              // field evaluation split over this many threads
  bool normals = true;          // per-vertex normals for lit drawing
  int walkLevels = 0;           // sparse only: SparseMarchingCubesOptions::walkLevels
};

TriangleMesh extractShapeMesh(const FieldEvaluator& field, const ShapeMeshOptions& options = {},
                              MarchingCubesStats* stats = nullptr);

}  // namespace dtf::field

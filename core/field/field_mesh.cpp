#include "core/field/field_mesh.h"

#include <algorithm>

#include "core/geometry/marching_cubes_dense.h"
#include "core/geometry/marching_cubes_sparse.h"
#include "core/geometry/vertex_normals.h"

namespace dtf::field {

TriangleMesh extractShapeMesh(const FieldEvaluator& field, const ShapeMeshOptions& options, MarchingCubesStats* stats) {
  MarchingCubesGrid grid;
  grid.resolution = options.resolution;
  const BatchedField f = threadedField(field, options.threads);
  TriangleMesh mesh;
  if (options.sparse) {
    SparseMarchingCubesOptions sparse;
    sparse.lipschitzBound = options.lipschitzBound;
    sparse.walkLevels = options.walkLevels;
    mesh = marchingCubesSparse(f, grid, sparse, stats);
  } else {
    mesh = marchingCubesDense(f, grid, 0.f, stats);
  }
  if (options.normals) mesh.normals = computeVertexNormals(mesh);
  return mesh;
}

}  // namespace dtf::field

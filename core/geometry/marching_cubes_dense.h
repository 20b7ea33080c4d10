// Marching cubes over every cell of a dense grid: (N + 1)^3 field evaluations. The reference the
// sparse variant is tested against, and the right choice when the field is cheap.
#pragma once
#include "core/geometry/marching_cubes_grid.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// The isoLevel surface of `field` on `grid`, triangles counter-clockwise seen from the positive
// side (outward for an SDF negative inside), vertices welded, per-vertex normals from the
// triangles. The field is called once per z-slab of grid points, in batches of at most
// maxBatch points (>= (N+1)^2 is one slab per call). stats: optional counts.
TriangleMesh marchingCubesDense(const BatchedField& field, const MarchingCubesGrid& grid, float isoLevel = 0,
                                MarchingCubesStats* stats = nullptr, size_t maxBatch = 1 << 16);

}  // namespace dtf

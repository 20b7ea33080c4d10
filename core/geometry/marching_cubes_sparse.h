// Marching cubes that evaluates the field only near its surface: start on a coarse grid, and
// split into 8 only the cells the surface may cross, down to the full resolution. For a field
// with |gradient| <= L (an exact SDF has L = 1) the surface can cross a cell only if every corner
// has |sdf| <= L * (cell diagonal), so skipping the other cells loses nothing: the result is the
// dense variant's mesh, triangle for triangle, at a fraction of the evaluations (what counts when
// each one is a neural-network query). Optionally the finest level follows the surface instead
// (walkLevels below): fewer evaluations still, no longer a guarantee.
#pragma once
#include "core/geometry/marching_cubes_grid.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct SparseMarchingCubesOptions {
  float isoLevel = 0;
  // L above. A learned field is only roughly a distance: a larger bound refines more cells and
  // is safer; 1 is exact for true distance fields.
  float lipschitzBound = 1.0f;
  // The coarsest level has at least this many cells per axis; the grid resolution must be
  // coarseResolution * 2^levels for the hierarchy to have levels (otherwise it halves while it
  // can, and with an odd resolution it evaluates every point, like the dense variant).
  int minCoarseResolution = 8;
  size_t maxBatch = 1 << 16;  // most points per field call
  // The finest walkLevels levels by walking the surface (walkSurface in the .cpp) instead of
  // splitting every cell the bound keeps: on the learned fields 40% (one level) to 55% (two)
  // fewer evaluations, but no longer exact: a piece of surface that is not connected, at that
  // level's resolution, to a cell whose parent's corners change sign is missed. 0: exact.
  int walkLevels = 0;
};

// Same output conventions as marchingCubesDense (and the same mesh for the same field).
TriangleMesh marchingCubesSparse(const BatchedField& field, const MarchingCubesGrid& grid,
                                 const SparseMarchingCubesOptions& options = {}, MarchingCubesStats* stats = nullptr);

}  // namespace dtf

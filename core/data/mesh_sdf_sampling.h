// SDF training samples of a mesh that has no analytic SDF and need not be watertight (NOCS
// obj_models, scans), in the same scheme as core/data/sdf_sampling.h (docs/PROTOCOL.md section 7):
// near-surface points at the coarse and fine scales, points uniform in the cube, each with its
// signed distance, and points on the surface with outward unit normals.
//
// Distance: the exact unsigned distance to the nearest triangle (TriangleBvh). Sign: the
// generalised winding number, inside when w >= 0.5 (core/geometry/winding_number.h says why not
// ray parity or visibility). Both on a copy of the mesh whose facets were first turned outward
// (core/geometry/mesh_orientation.h: a badly oriented model's reversed facets would otherwise
// invert the winding number next to them). Surface normals: the outward facet's.
#pragma once
#include <cstdint>

#include "core/data/sdf_sampling.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// `mesh` in the canonical frame (diagonal 1). Deterministic for a given mesh and seed, whatever
// `threads` (the points are drawn on one thread; only the distance and winding-number evaluations
// are split). Throws std::invalid_argument when the mesh has no area.
SdfSamples sampleMeshSdf(const TriangleMesh& mesh, const SdfSampleOptions& options, uint64_t seed, int threads = 1);

}  // namespace dtf

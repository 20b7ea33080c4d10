// Making a mesh's facets face outward when the file's do not (ShapeNet models mix orientations):
// facets joined by a manifold edge (exactly two facets) are made consistent with each other by a
// walk over each connected piece, then each piece is turned as a whole so that its facets point
// towards the lower generalised winding number (core/geometry/winding_number.h), by an area-
// weighted vote of probes in front of and behind its facets (|w|: a piece inside out has w = -1
// inside).
//
// Why the walk first: a single reversed facet inverts the winding number right at itself (the
// mesh is the closed one minus twice that facet), so a probe there cannot tell; its neighbours,
// through their shared edges, can.
#pragma once
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Reverses the facets (swaps two corners) that face inward; returns how many it reversed. Only
// the triangles change. Pieces with no area are left as they are.
int orientFacetsOutward(TriangleMesh& mesh);

}  // namespace dtf

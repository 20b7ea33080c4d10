// Splits a mesh's long edges until none is longer than maxEdge, without T-junctions (an edge is
// split for every triangle that shares it, so no cracks appear in the rendered depth). Scene
// objects get their colour pattern and lighting per vertex, which needs vertices a few
// millimetres apart, whatever tessellation the shape generator chose.
#pragma once
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Returns the refined mesh: positions, normals (interpolated and renormalised; computed first,
// area-weighted (computeVertexNormals), when the input has none) and colours (interpolated, when present). New vertices
// lie on the original triangles, so the surface is unchanged.
TriangleMesh refineMeshEdges(const TriangleMesh& mesh, float maxEdge);

}  // namespace dtf

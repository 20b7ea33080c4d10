// The marching-cubes case table: for each of the 256 inside/outside patterns of a cube's corners,
// the triangles, as triples of cube edges. Built at start-up from a rule instead of copied:
// on each cube face the sign changes are joined by segments (on a face with two diagonal inside
// corners, each inside corner is cut off on its own), the segments chain into closed loops and
// each loop is cut into triangles (ear clipping, never along a cube face). The face rule depends
// only on the face's own corners, so two cubes sharing a face cut it the same way and the surface
// is watertight; segment directions are chosen so that every triangle is counter-clockwise seen
// from outside (positive side).
//
// Corner c sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1). Edge e = 4 * axis + m joins corner
// marchingCubesEdgeCorner(e) to that corner + the unit step along axis.
#pragma once
#include <array>
#include <vector>

namespace dtf {

// Triangles (edge ids 0..11) for the pattern whose bit c is set when corner c is inside (< iso).
const std::vector<std::array<int, 3>>& marchingCubesCase(int pattern);

// The lower corner (0..7) of edge e, and the edge's axis 0..2 (x, y, z).
int marchingCubesEdgeCorner(int edge);
inline int marchingCubesEdgeAxis(int edge) { return edge / 4; }

}  // namespace dtf

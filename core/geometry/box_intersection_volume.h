// The exact volume shared by two oriented boxes. Their intersection is a convex polytope bounded
// by (some of) the 12 face planes; its vertices are the feasible intersections of plane triples,
// and its volume is sum over faces of area * (distance from an interior point) / 3.
#pragma once
#include "core/geometry/object_pose.h"

namespace dtf {

// Volume in cubic metres of the intersection of the boxes of a and b (0 when disjoint or only
// touching). Robust to coincident faces (identical boxes give their own volume).
double boxIntersectionVolume(const ObjectPose& a, const ObjectPose& b);

}  // namespace dtf

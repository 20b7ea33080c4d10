// The local thickness of a solid given by a signed distance function: from a surface point, the
// distance along the inward normal to where the ray leaves the solid again (the opposite inner
// surface of a wall, a lid or a handle). Inside, |sdf| is the distance to the nearest surface, so
// stepping by it never jumps over the exit (sphere tracing).
#pragma once
#include <Eigen/Core>
#include <functional>

namespace dtf {

using PointSdf = std::function<float(const Eigen::Vector3f&)>;

struct SdfThicknessOptions {
  float maxThickness = 1.0f;  // give up (and return +infinity) beyond this
  float minStep = 1e-4f;      // smallest step, so the trace ends near the exit where sdf -> 0
  float entryReach = 0.01f;   // a start point outside by up to this is stepped in first
};

// p: a point on (or within entryReach of) the surface, outwardNormal: unit. +infinity when the
// ray does not enter the solid within entryReach or does not leave it within maxThickness.
float thicknessAlongInwardNormal(const PointSdf& sdf, const Eigen::Vector3f& p, const Eigen::Vector3f& outwardNormal,
                                 const SdfThicknessOptions& options = {});

}  // namespace dtf

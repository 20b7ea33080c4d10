// A single-view partial, noisy point cloud of a shape in its canonical frame, as the pose step
// would hand it to the field: the surface points a camera looking along `viewDirection` sees
// (visibility by an orthographic z-buffer on a fine grid), with Gaussian noise, subsampled.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct PartialView {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector3f viewDirection;  // unit, from the camera towards the object
};

// A random direction from the upper hemisphere (the camera above the table, looking down at
// 10..80 degrees of elevation), seeded.
Eigen::Vector3f randomViewDirection(uint32_t seed);

// count visible points with N(0, noiseStd^2) noise per coordinate (diagonal-1 units).
PartialView partialView(const TriangleMesh& mesh, const Eigen::Vector3f& viewDirection, int count, float noiseStd,
                        uint32_t seed);

}  // namespace dtf

// Uniform random points on a triangle mesh's surface (probability proportional to area), the
// sampler of the Chamfer protocol (1024 points per shape).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// count points, seeded (same mesh + seed -> same points). normals: optional output, the unit
// normal of the triangle each point lies on (orientation as the triangle's winding). Throws
// std::invalid_argument when the mesh has no area.
std::vector<Eigen::Vector3f> sampleSurfaceUniform(const TriangleMesh& mesh, int count, uint32_t seed,
                                                  std::vector<Eigen::Vector3f>* normals = nullptr);

}  // namespace dtf

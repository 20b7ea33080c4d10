// Area-weighted random points on a triangle mesh, drawn through core/data/random.h's conversions
// (the geometry library's sampler uses std::uniform_real_distribution, whose draws differ across
// standard libraries, and SDF sample files must be the same bytes everywhere).
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/data/random.h"
#include "core/data/sdf_sampling.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

class MeshAreaSampler {
 public:
  // Keeps a reference to `mesh`. Throws std::invalid_argument when the mesh has no area.
  explicit MeshAreaSampler(const TriangleMesh& mesh);
  // A point and (optionally) the index of its triangle: two draws for the triangle's barycentric
  // coordinates after one for the triangle.
  Eigen::Vector3f sample(Rng& rng, size_t* triangle = nullptr) const;
  // The unit normal of a triangle (its winding's side).
  Eigen::Vector3f triangleNormal(size_t triangle) const;

 private:
  const TriangleMesh& mesh_;
  std::vector<double> cumulative_;
};

// The volume points of the sample scheme of sdf_sampling.h, drawn from `rng` in its stream
// order: the near-surface points (coarse scale, then fine), then the uniform ones in the cube.
// Procedural shapes and meshes share it, so their sample files follow one layout.
std::vector<Eigen::Vector3f> sdfVolumePoints(const MeshAreaSampler& surface, Rng& rng, const SdfSampleOptions& options);

}  // namespace dtf

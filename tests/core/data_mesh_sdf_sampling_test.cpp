// SDF samples of a mesh without an analytic SDF: on a closed procedural instance they agree with
// the analytic SDF (sign and distance), they do not depend on the thread count, and the surface
// normals point out even where the model's facets point in.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "core/data/mesh_sdf_sampling.h"
#include "core/data/shape_instance.h"
#include "core/geometry/triangle_bvh.h"

namespace dtf {
namespace {

SdfSampleOptions smallOptions() {
  SdfSampleOptions o;
  o.volumeSamples = 6000;
  o.surfaceSamples = 1500;
  return o;
}

TEST(DataMeshSdfSampling, AgreesWithTheAnalyticSdfOfAClosedInstance) {
  // 128 cells (the generator's default): the thin walls of bowls and laptop lids are resolved.
  ShapeMeshOptions mesh;
  for (Category c : {Category::Mug, Category::Bowl, Category::Laptop}) {
    SCOPED_TRACE(categoryName(c));
    const ShapeInstance shape = generateShape(c, 7, mesh);
    const SdfSamples s = sampleMeshSdf(shape.mesh, smallOptions(), 3, 2);
    ASSERT_EQ(s.points.size(), 6000u);
    ASSERT_EQ(s.sdf.size(), 6000u);
    ASSERT_EQ(s.surfacePoints.size(), 1500u);
    const std::vector<float> truth = evaluateSdf(shape, s.points);
    int agree = 0;
    std::vector<float> error;
    for (size_t i = 0; i < s.points.size(); ++i) {
      agree += (s.sdf[i] < 0) == (truth[i] < 0);
      error.push_back(std::abs(s.sdf[i] - truth[i]));
    }
    EXPECT_GT(agree, 0.99 * s.points.size()) << agree << " of " << s.points.size();
    std::nth_element(error.begin(), error.begin() + error.size() / 2, error.end());
    // The mesh lies within a fraction of a marching-cubes cell (1.1 / 128 = 0.0086) of the surface.
    EXPECT_LT(error[error.size() / 2], 0.002f);
    int outward = 0;
    for (size_t i = 0; i < s.surfacePoints.size(); ++i) {
      Eigen::Vector3f g;
      for (int a = 0; a < 3; ++a) {
        Eigen::Vector3f d = Eigen::Vector3f::Zero();
        d[a] = 1e-3f;
        g[a] = shape.sdf(s.surfacePoints[i] + d) - shape.sdf(s.surfacePoints[i] - d);
      }
      outward += g.dot(s.surfaceNormals[i]) > 0;
    }
    EXPECT_GT(outward, 0.99 * s.surfacePoints.size());
  }
}

TEST(DataMeshSdfSampling, IsDeterministicWhateverTheThreadCount) {
  ShapeMeshOptions mesh;
  mesh.resolution = 32;
  const ShapeInstance shape = generateShape(Category::Camera, 1, mesh);
  const SdfSamples a = sampleMeshSdf(shape.mesh, smallOptions(), 9, 1), b = sampleMeshSdf(shape.mesh, smallOptions(), 9, 2);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.sdf, b.sdf);
  EXPECT_EQ(a.surfacePoints, b.surfacePoints);
  EXPECT_EQ(a.surfaceNormals, b.surfaceNormals);
  const SdfSamples c = sampleMeshSdf(shape.mesh, smallOptions(), 10, 1);
  EXPECT_NE(a.points, c.points);
}

TEST(DataMeshSdfSampling, TurnsInwardFacingFacetsNormalsOut) {
  ShapeMeshOptions mesh;
  mesh.resolution = 64;
  const ShapeInstance shape = generateShape(Category::Can, 2, mesh);
  TriangleMesh scrambled = shape.mesh;
  // Every 50th facet reversed, as in a badly oriented model.
  for (size_t t = 0; t < scrambled.triangles.size(); t += 50) std::swap(scrambled.triangles[t][1], scrambled.triangles[t][2]);
  const SdfSamples s = sampleMeshSdf(scrambled, smallOptions(), 4, 2);
  // Each normal against the consistently oriented facet it lies on.
  const TriangleBvh tree(shape.mesh);
  int outward = 0, onReversed = 0;
  for (size_t i = 0; i < s.surfacePoints.size(); ++i) {
    int tri = -1;
    tree.distance(s.surfacePoints[i], nullptr, &tri);
    const auto& t = shape.mesh.triangles[tri];
    const Eigen::Vector3f n = (shape.mesh.vertices[t[1]] - shape.mesh.vertices[t[0]])
                                  .cross(shape.mesh.vertices[t[2]] - shape.mesh.vertices[t[0]]);
    outward += n.dot(s.surfaceNormals[i]) > 0;
    onReversed += tri % 50 == 0;
  }
  EXPECT_GT(onReversed, 10);
  EXPECT_GT(outward, 0.995 * s.surfacePoints.size()) << outward << " of " << s.surfacePoints.size();
}

TEST(DataMeshSdfSampling, RefusesAMeshWithNoArea) {
  TriangleMesh flat;
  flat.vertices = {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  flat.triangles = {Eigen::Vector3i(0, 1, 2)};
  EXPECT_THROW(sampleMeshSdf(flat, smallOptions(), 1), std::invalid_argument);
}

}  // namespace
}  // namespace dtf

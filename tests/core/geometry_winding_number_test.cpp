// Generalised winding numbers: exact values on closed meshes, the far-field tree against the exact
// sum, and the inside test on meshes that are not watertight (a box with a face removed, an open
// cup, inner and duplicated faces), where a ray-parity test is wrong along whole rays.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/data/mesh_sdf_sampling.h"
#include "core/data/random.h"
#include "core/data/sdf_sampling.h"
#include "core/data/shape_instance.h"
#include "core/geometry/mesh_orientation.h"
#include "core/geometry/triangle_bvh.h"
#include "core/geometry/winding_number.h"
#include "data_shapes_test_util.h"

namespace dtf {
namespace {

// An axis-aligned cube of half extent h, each face an n x n grid of quads (two triangles each),
// counter-clockwise from outside. faceOf[t] = the face of triangle t: 0..5 = -x, +x, -y, +y, -z, +z.
TriangleMesh cubeMesh(float h, int n, std::vector<int>* faceOf = nullptr) {
  TriangleMesh m;
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const float sign = face % 2 ? 1.0f : -1.0f;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int base = static_cast<int>(m.vertices.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Eigen::Vector3f p;
        p[axis] = sign * h;
        p[u] = -h + 2 * h * i / n;
        p[v] = -h + 2 * h * j / n;
        m.vertices.push_back(p);
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = base + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
        // (u, v, axis) is right-handed, so u x v = +axis: counter-clockwise in (u, v) faces +axis.
        if (sign > 0) {
          m.triangles.emplace_back(a, b, c);
          m.triangles.emplace_back(a, c, d);
        } else {
          m.triangles.emplace_back(a, c, b);
          m.triangles.emplace_back(a, d, c);
        }
        if (faceOf) faceOf->insert(faceOf->end(), {face, face});
      }
  }
  return m;
}

TriangleMesh withoutFace(const TriangleMesh& m, const std::vector<int>& faceOf, int face) {
  TriangleMesh out = m;
  out.triangles.clear();
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (faceOf[t] != face) out.triangles.push_back(m.triangles[t]);
  return out;
}

// An open cup: the side of a cylinder (radius r, y in [-h, h]) and its bottom disc, no lid.
TriangleMesh openCup(float r, float h, int segments, int rings) {
  TriangleMesh m;
  for (int k = 0; k <= rings; ++k)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.vertices.emplace_back(r * std::cos(a), -h + 2 * h * k / rings, r * std::sin(a));
    }
  for (int k = 0; k < rings; ++k)
    for (int s = 0; s < segments; ++s) {
      const int a = k * segments + s, b = k * segments + (s + 1) % segments;
      const int c = b + segments, d = a + segments;
      // Outward normal: seen from outside (+radial), going round with increasing angle is clockwise
      // when y is up, so the order is a, d, c.
      m.triangles.emplace_back(a, d, c);
      m.triangles.emplace_back(a, c, b);
    }
  const int centre = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, -h, 0);
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(centre, s, (s + 1) % segments);  // facing -y
  return m;
}

Eigen::Vector3f randomPoint(Rng& rng, float b) {
  return Eigen::Vector3f(rng.uniform(-b, b), rng.uniform(-b, b), rng.uniform(-b, b));
}

TEST(GeometryWindingNumber, IsOneInsideAndZeroOutsideAClosedMesh) {
  const TriangleMesh cube = cubeMesh(0.25f, 3);
  const WindingNumberIndex index(cube);
  for (const Eigen::Vector3f q : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.2f, -0.1f, 0.24f)}) {
    EXPECT_NEAR(exactWindingNumber(cube, q), 1.0, 1e-9);
    EXPECT_NEAR(index.windingNumber(q), 1.0, 1e-9);  // near: every node opened
  }
  for (const Eigen::Vector3f q : {Eigen::Vector3f(0.3f, 0, 0), Eigen::Vector3f(2, 3, -1)}) {
    EXPECT_NEAR(exactWindingNumber(cube, q), 0.0, 1e-9);
    EXPECT_NEAR(index.windingNumber(q), 0.0, 1e-3);
  }
  // One triangle seen from its back, straight below its centroid and very close: almost half a sphere.
  const double w = triangleWindingNumber(Eigen::Vector3d(0.25, 0.25, -1e-6), Eigen::Vector3d(0, 0, 0),
                                         Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0));
  EXPECT_NEAR(w, 0.5, 1e-4);
}

TEST(GeometryWindingNumber, TreeAgreesWithTheExactSumOnAProceduralMug) {
  ShapeMeshOptions mesh;
  mesh.resolution = 64;
  const ShapeInstance mug = generateShape(Category::Mug, 3, mesh);
  const WindingNumberIndex index(mug.mesh);
  Rng rng(11);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3f q = randomPoint(rng, 0.55f);
    const double exact = exactWindingNumber(mug.mesh, q), tree = index.windingNumber(q);
    worst = std::max(worst, std::abs(exact - tree));
    // Within a fraction of a cell (1.1 / 64) of the surface the mesh and the analytic SDF may differ.
    if (std::abs(mug.sdf(q)) > 0.005f)
      EXPECT_EQ(exact >= 0.5, mug.sdf(q) < 0) << "exact winding number " << exact << " sdf " << mug.sdf(q);
  }
  EXPECT_LT(worst, 0.02);
  // Split over threads: the same numbers.
  std::vector<Eigen::Vector3f> queries;
  for (int i = 0; i < 300; ++i) queries.push_back(randomPoint(rng, 0.55f));
  EXPECT_EQ(index.windingNumbers(queries, 1), index.windingNumbers(queries, 2));
}

TEST(GeometryWindingNumber, ABoxWithAFaceRemovedKeepsItsSignsAwayFromTheHole) {
  std::vector<int> faceOf;
  const TriangleMesh closed = cubeMesh(0.25f, 4, &faceOf);
  const TriangleMesh open = withoutFace(closed, faceOf, 3);  // no lid (+y)
  const WindingNumberIndex index(open);
  EXPECT_NEAR(index.windingNumber(Eigen::Vector3f::Zero()), 5.0 / 6.0, 1e-6);  // five of six faces
  Rng rng(5);
  int insideChecked = 0, outsideChecked = 0, rayWrong = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f q = randomPoint(rng, 0.6f);
    const bool inBox = (q.array().abs() < 0.25f).all();
    // Away from the hole: 0.1 below the missing lid inside, or outside at more than 0.15 from the
    // box and not above the opening.
    const float outside = (q.array().abs() - 0.25f).cwiseMax(0).matrix().norm();
    if (inBox && q.y() < 0.15f) {
      EXPECT_TRUE(index.inside(q)) << q.transpose() << " w " << index.windingNumber(q);
      ++insideChecked;
      // A vertical ray up leaves through the hole without crossing anything: parity says outside.
      if (!test::insideByRay(open, q.cast<double>(), Eigen::Vector3d(0.0013, 1, 0.0007))) ++rayWrong;
    } else if (!inBox && outside > 0.15f) {
      EXPECT_FALSE(index.inside(q)) << q.transpose() << " w " << index.windingNumber(q);
      ++outsideChecked;
    }
  }
  EXPECT_GT(insideChecked, 100);
  EXPECT_GT(outsideChecked, 1000);
  EXPECT_EQ(rayWrong, insideChecked);  // why not ray parity
}

TEST(GeometryWindingNumber, AnOpenCupIsInsideInItsLowerPartAndOutsideAround) {
  const TriangleMesh cup = openCup(0.2f, 0.2f, 48, 8);
  const WindingNumberIndex index(cup);
  Rng rng(9);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f q = randomPoint(rng, 0.5f);
    const float radial = std::hypot(q.x(), q.z());
    if (radial < 0.18f && q.y() > -0.18f && q.y() < 0.05f) {
      EXPECT_TRUE(index.inside(q)) << q.transpose() << " w " << index.windingNumber(q);
      ++checked;
    } else if (radial > 0.3f || q.y() < -0.3f) {
      EXPECT_FALSE(index.inside(q)) << q.transpose() << " w " << index.windingNumber(q);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1500);
}

TEST(GeometryWindingNumber, InnerAndDuplicatedFacesDoNotFlipTheSign) {
  std::vector<int> faceOf;
  TriangleMesh m = cubeMesh(0.25f, 4, &faceOf);
  const size_t original = m.triangles.size();
  // Every +x face triangle once more (a duplicated shell piece) ...
  for (size_t t = 0; t < original; ++t)
    if (faceOf[t] == 1) m.triangles.push_back(m.triangles[t]);
  // ... and an inner partition: a single-sided square across the middle at y = 0.
  const int base = static_cast<int>(m.vertices.size());
  for (const auto& p : {Eigen::Vector3f(-0.2f, 0, -0.2f), Eigen::Vector3f(0.2f, 0, -0.2f), Eigen::Vector3f(0.2f, 0, 0.2f),
                        Eigen::Vector3f(-0.2f, 0, 0.2f)})
    m.vertices.push_back(p);
  m.triangles.emplace_back(base, base + 2, base + 1);
  m.triangles.emplace_back(base, base + 3, base + 2);
  const WindingNumberIndex index(m);
  Rng rng(21);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f q = randomPoint(rng, 0.6f);
    const bool inBox = (q.array().abs() < 0.25f).all();
    const float outside = (q.array().abs() - 0.25f).cwiseMax(0).matrix().norm();
    if (inBox && std::abs(q.y()) > 0.03f && (q.array().abs() < 0.23f).all()) {
      EXPECT_TRUE(index.inside(q)) << q.transpose() << " w " << index.windingNumber(q);
      ++checked;
    } else if (!inBox && outside > 0.02f) {
      EXPECT_FALSE(index.inside(q)) << q.transpose() << " w " << index.windingNumber(q);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1500);
}

TEST(GeometryTriangleBvh, DistanceMatchesBruteForce) {
  ShapeMeshOptions mesh;
  mesh.resolution = 32;
  const ShapeInstance bottle = generateShape(Category::Bottle, 4, mesh);
  const TriangleBvh bvh(bottle.mesh);
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3f q = randomPoint(rng, 0.8f);
    EXPECT_NEAR(bvh.distance(q), test::distanceToMesh(bottle.mesh, q), 2e-6);
  }
  const TriangleMesh empty;
  EXPECT_TRUE(std::isinf(TriangleBvh(empty).distance(Eigen::Vector3f::Zero())));
}

TEST(GeometryMeshOrientation, TurnsReversedFacetsAndInsideOutPiecesOutward) {
  ShapeMeshOptions mesh;
  mesh.resolution = 32;
  const ShapeInstance mug = generateShape(Category::Mug, 5, mesh);
  TriangleMesh m = mug.mesh;
  EXPECT_EQ(orientFacetsOutward(m), 0);
  EXPECT_EQ(m.triangles, mug.mesh.triangles);
  int scrambled = 0;
  for (size_t t = 0; t < m.triangles.size(); t += 7, ++scrambled) std::swap(m.triangles[t][1], m.triangles[t][2]);
  EXPECT_EQ(orientFacetsOutward(m), scrambled);
  EXPECT_EQ(m.triangles, mug.mesh.triangles);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // inside out
  EXPECT_EQ(orientFacetsOutward(m), static_cast<int>(m.triangles.size()));
  EXPECT_EQ(m.triangles, mug.mesh.triangles);
  // An open cup inside out, plus a closed box inside out beside it: two pieces, both turned.
  TriangleMesh cup = openCup(0.2f, 0.2f, 24, 4), both = cup;
  const TriangleMesh box = cubeMesh(0.1f, 2);
  for (const auto& v : box.vertices) both.vertices.push_back(v + Eigen::Vector3f(0.6f, 0, 0));
  for (const auto& t : box.triangles)
    both.triangles.push_back(t + Eigen::Vector3i::Constant(static_cast<int>(cup.vertices.size())));
  const TriangleMesh expected = both;
  for (auto& t : both.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(orientFacetsOutward(both), static_cast<int>(both.triangles.size()));
  EXPECT_EQ(both.triangles, expected.triangles);
}

// Timing (printed, "Long": not in the default run): 35,000 queries (the default SDF sample
// scheme's points, near the surface) on a mesh of about 20,000 triangles, the tree at beta 2 and 3
// on 1 and 2 threads, against the exact sum on a subset.
TEST(LongGeometryWindingNumber, TimingOnA20kTriangleMesh) {
  ShapeInstance shape;
  for (Category c : kCategories) {
    shape = generateShape(c, 2);  // 128 cells
    if (shape.mesh.triangles.size() >= 15000 && shape.mesh.triangles.size() <= 30000) break;
  }
  SdfSampleOptions scheme;  // 25,000 volume + 10,000 surface points
  const SdfSamples samples = sampleSdf(shape, scheme, 1);
  std::vector<Eigen::Vector3f> queries = samples.points;
  queries.insert(queries.end(), samples.surfacePoints.begin(), samples.surfacePoints.end());
  using Clock = std::chrono::steady_clock;
  const int exactCount = 300;
  std::vector<double> exact;
  auto t0 = Clock::now();
  for (int i = 0; i < exactCount; ++i) exact.push_back(exactWindingNumber(shape.mesh, queries[i * 97]));
  const double exactPerQuery = std::chrono::duration<double>(Clock::now() - t0).count() / exactCount;
  for (double beta : {2.0, 3.0}) {
    const WindingNumberIndex index(shape.mesh, beta);
    auto t1 = Clock::now();
    const auto one = index.windingNumbers(queries, 1);
    auto t2 = Clock::now();
    const auto two = index.windingNumbers(queries, 2);
    auto t3 = Clock::now();
    EXPECT_EQ(one, two);
    double worst = 0;
    for (int i = 0; i < exactCount; ++i) {
      worst = std::max(worst, std::abs(exact[i] - one[i * 97]));
      if (std::abs(exact[i] - 0.5) > 0.1) EXPECT_EQ(exact[i] >= 0.5, one[i * 97] >= 0.5);
    }
    EXPECT_LT(worst, 0.05);
    std::printf("winding numbers, %s (%zu triangles), %zu queries: beta %.0f: %.3f s on 1 thread, %.3f s on 2, "
                "largest error %.4f on %d checked\n",
                categoryName(shape.category).c_str(), shape.mesh.triangles.size(), queries.size(), beta,
                std::chrono::duration<double>(t2 - t1).count(), std::chrono::duration<double>(t3 - t2).count(), worst,
                exactCount);
  }
  std::printf("exact sum: %.2f ms per query, %.1f s for the %zu on 1 thread\n", exactPerQuery * 1e3,
              exactPerQuery * queries.size(), queries.size());
  auto t4 = Clock::now();
  const SdfSamples mesh = sampleMeshSdf(shape.mesh, scheme, 1, 2);
  std::printf("sampleMeshSdf (orientation, distances, winding numbers; %zu + %zu samples): %.3f s on 2 threads\n",
              mesh.points.size(), mesh.surfacePoints.size(), std::chrono::duration<double>(Clock::now() - t4).count());
}

}  // namespace
}  // namespace dtf

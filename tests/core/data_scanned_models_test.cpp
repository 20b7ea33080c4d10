// Real scans as scene models: texture baking per vertex, decimation within a face budget with the
// colours kept, the canonical frame of a prepared scan, the scanned mug's handle, the scan index
// round trip, and the layout's choice of scans (their own stream; share 0 changes nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/data/random.h"
#include "core/data/scanned_models.h"
#include "core/data/scene_catalog.h"
#include "core/io/mesh_decimation.h"
#include "core/nocs/scan_preparation.h"
#include "core/io/mesh_file.h"
#include "io_test_util.h"

namespace dtf {
namespace {
namespace fs = std::filesystem;

// Two triangles over a unit square whose corners sit on the centres of a 2x2 texture's texels:
// (u, v) = (0.25, 0.75) is the top-left texel (row 0), v growing upwards.
void writeTexturedSquare(const fs::path& dir) {
  cv::Mat tex(2, 2, CV_8UC3);
  tex.at<cv::Vec3b>(0, 0) = {0, 0, 255};    // BGR: red, top left
  tex.at<cv::Vec3b>(0, 1) = {0, 255, 0};    // green, top right
  tex.at<cv::Vec3b>(1, 0) = {255, 0, 0};    // blue, bottom left
  tex.at<cv::Vec3b>(1, 1) = {255, 255, 255};  // white, bottom right
  cv::imwrite((dir / "tex.png").string(), tex);
  std::ofstream(dir / "sq.mtl") << "newmtl m\nKd 0.5 0.5 0.5\nmap_Kd tex.png\n";
  std::ofstream(dir / "sq.obj") << "mtllib sq.mtl\n"
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                   "vt 0.25 0.25\nvt 0.75 0.25\nvt 0.75 0.75\nvt 0.25 0.75\n"
                                   "usemtl m\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
}

void expectColor(const Eigen::Vector3f& c, float r, float g, float b, float tolerance = 1e-5f) {
  EXPECT_NEAR(c.x(), r, tolerance);
  EXPECT_NEAR(c.y(), g, tolerance);
  EXPECT_NEAR(c.z(), b, tolerance);
}

TEST(ScannedModels, BakingGivesEachVertexItsTexel) {
  const fs::path dir = test::freshTestDir();
  writeTexturedSquare(dir);
  const TexturedObj obj = readTexturedObj(dir / "sq.obj");
  ASSERT_TRUE(obj.hasTexture());
  const std::vector<Eigen::Vector3f> c = bakeVertexColors(obj);
  ASSERT_EQ(c.size(), 4u);
  expectColor(c[0], 0, 0, 1);  // (0.25, 0.25): bottom left, blue
  expectColor(c[1], 1, 1, 1);  // (0.75, 0.25): bottom right, white
  expectColor(c[2], 0, 1, 0);  // (0.75, 0.75): top right, green
  expectColor(c[3], 1, 0, 0);  // (0.25, 0.75): top left, red
}

TEST(ScannedModels, BakingFallsBackToKdWithoutATexture) {
  const fs::path dir = test::freshTestDir();
  std::ofstream(dir / "k.mtl") << "newmtl m\nKd 0.2 0.4 0.6\nmap_Kd missing.png\n";
  std::ofstream(dir / "k.obj") << "mtllib k.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
  const TexturedObj obj = readTexturedObj(dir / "k.obj");
  const std::vector<Eigen::Vector3f> c = bakeVertexColors(obj);
  ASSERT_EQ(c.size(), 3u);
  for (const auto& v : c) expectColor(v, 0.2f, 0.4f, 0.6f);
}

// A closed UV sphere of radius 1 coloured by height (red at the bottom, blue at the top).
TriangleMesh colouredSphere(int rings, int segments) {
  TriangleMesh m;
  m.vertices.push_back({0, -1, 0});
  for (int i = 1; i < rings; ++i) {
    const double t = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double p = 2 * M_PI * j / segments;
      m.vertices.push_back(Eigen::Vector3f(std::sin(t) * std::cos(p), -std::cos(t), std::sin(t) * std::sin(p)));
    }
  }
  m.vertices.push_back({0, 1, 0});
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) m.triangles.emplace_back(0, at(1, j + 1), at(1, j));
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  for (int j = 0; j < segments; ++j) m.triangles.emplace_back(top, at(rings - 1, j), at(rings - 1, j + 1));
  for (const auto& v : m.vertices) {
    const float h = 0.5f * (v.y() + 1);
    m.colors.push_back({0.9f * (1 - h) + 0.05f, 0.3f, 0.9f * h + 0.05f});
  }
  return m;
}

TEST(ScannedModels, DecimationKeepsTheBudgetTheShapeAndTheColours) {
  const TriangleMesh sphere = colouredSphere(40, 50);
  ASSERT_GT(sphere.triangles.size(), 3000u);
  const TriangleMesh d = decimateMesh(sphere, 400, "sphere");
  EXPECT_LE(d.triangles.size(), 400u);
  EXPECT_GT(d.triangles.size(), 300u);
  ASSERT_EQ(d.colors.size(), d.vertices.size());
  for (size_t i = 0; i < d.vertices.size(); ++i) {
    EXPECT_NEAR(d.vertices[i].norm(), 1.0f, 1e-4f);  // a collapse keeps the surviving vertex where it was
    // Each surviving vertex keeps its own colour (red falls as the height rises).
    const float h = 0.5f * (d.vertices[i].y() + 1);
    EXPECT_NEAR(d.colors[i].x(), 0.9f * (1 - h) + 0.05f, 2.5e-2f);  // 8-bit colours through OpenMesh
    EXPECT_NEAR(d.colors[i].z(), 0.9f * h + 0.05f, 2.5e-2f);
  }
  // Within the budget already: untouched.
  EXPECT_EQ(decimateMesh(sphere, 100000, "sphere").triangles.size(), sphere.triangles.size());
}

// A mug-like box scan, z up, handle along -x, in centimetres: body 8 (x) x 6 (y) x 10 (z) cm
// centred at (1, 2, 5), as an OBJ with Kd only.
TEST(ScannedModels, PreparedScanIsInTheCanonicalFrameInMetres) {
  const fs::path dir = test::freshTestDir();
  std::ofstream obj(dir / "box.obj");
  obj << "mtllib box.mtl\n";
  for (int k = 0; k < 8; ++k)
    obj << "v " << (k & 1 ? 5 : -3) << " " << (k & 2 ? 5 : -1) << " " << (k & 4 ? 10 : 0) << "\n";
  obj << "usemtl m\n";
  const int faces[12][3] = {{1, 3, 4}, {1, 4, 2}, {5, 6, 8}, {5, 8, 7}, {1, 2, 6}, {1, 6, 5},
                            {3, 7, 8}, {3, 8, 4}, {1, 5, 7}, {1, 7, 3}, {2, 4, 8}, {2, 8, 6}};
  for (const auto& f : faces) obj << "f " << f[0] << " " << f[1] << " " << f[2] << "\n";
  obj.close();
  std::ofstream(dir / "box.mtl") << "newmtl m\nKd 0.1 0.2 0.3\n";
  ScannedModelRef ref;
  ref.name = "mug_box";
  ref.category = Category::Mug;
  ref.objFile = dir / "box.obj";
  ref.up = MeshAxis::PlusZ;
  ref.front = MeshAxis::MinusX;
  ref.unitsPerMetre = 100;
  const PreparedScan p = prepareScan(ref, 4000);
  EXPECT_FALSE(p.textured);
  EXPECT_EQ(p.sourceFaces, 12);
  // File z (10 cm) -> y; file -x (handle) -> +x, so file x (8 cm) -> x and file y (6 cm) -> z.
  EXPECT_NEAR(p.extentsM.x(), 0.08, 1e-6);
  EXPECT_NEAR(p.extentsM.y(), 0.10, 1e-6);
  EXPECT_NEAR(p.extentsM.z(), 0.06, 1e-6);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& v : p.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_LT((lo + hi).norm(), 1e-6f);  // centred
  for (const auto& c : p.mesh.colors) expectColor(c, 0.1f, 0.2f, 0.3f, 0.5f / 255);  // 8 bits through OpenMesh
  // The file's -x end (x = -3 cm, 4 cm from the centre) is now at +x.
  const Eigen::Matrix3d R = scanRotation(ref);
  EXPECT_NEAR((R * Eigen::Vector3d(-1, 0, 0)).x(), 1.0, 1e-12);
  EXPECT_NEAR((R * Eigen::Vector3d(0, 0, 1)).y(), 1.0, 1e-12);
  // Distractors: only up counts.
  ref.category = Category::Distractor;
  ref.front.reset();
  const PreparedScan d = prepareScan(ref, 4000);
  EXPECT_NEAR(d.extentsM.y(), 0.10, 1e-6);
}

TEST(ScannedModels, MugHandleIsThePartBeyondTheBodyOnPlusX) {
  // Body: a cylinder of radius 0.3 about x = -0.1 (z in [-0.3, 0.3]); handle reaching x = 0.45.
  TriangleMesh m;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64;
    for (float y : {-0.4f, 0.4f}) m.vertices.push_back(Eigen::Vector3f(-0.1f + 0.3f * std::cos(a), y, 0.3f * std::sin(a)));
  }
  m.vertices.push_back({0.45f, 0.0f, 0.0f});
  for (int k = 0; k + 2 < static_cast<int>(m.vertices.size()); ++k) m.triangles.emplace_back(k, k + 1, k + 2);
  const auto part = scannedMugPart(m);
  EXPECT_EQ(part({0.4f, 0.0f, 0.0f}), 1);
  EXPECT_EQ(part({0.3f, 0.1f, 0.05f}), 1);
  EXPECT_EQ(part({0.19f, 0.0f, 0.0f}), 0);   // the body's wall on the handle side
  EXPECT_EQ(part({-0.4f, 0.0f, 0.0f}), 0);   // the far side
  EXPECT_EQ(part({-0.1f, 0.0f, 0.29f}), 0);
}

TEST(ScannedModels, IndexRoundTripAndLoadBySplit) {
  const fs::path dir = test::freshTestDir();
  TriangleMesh sphere = colouredSphere(8, 10);
  for (auto& v : sphere.vertices) v *= 0.05f;
  writeTriangleMesh(dir / "a.ply", sphere);
  std::vector<ScanIndexEntry> entries(3);
  const char* names[3] = {"mug_a", "bowl_b", "clutter_c"};
  const Category cats[3] = {Category::Mug, Category::Bowl, Category::Distractor};
  const char* splits[3] = {"train", "val", "train"};
  for (int i = 0; i < 3; ++i) {
    entries[i].name = names[i];
    entries[i].category = cats[i];
    entries[i].file = "a.ply";
    entries[i].split = splits[i];
    entries[i].diagonalM = 0.1;
    entries[i].extentsM = {0.1, 0.1, 0.1};
    entries[i].source = "x/textured.obj";
    entries[i].faces = 160;
    entries[i].textured = i == 0;
  }
  writeScanIndex(dir, entries);
  const auto back = readScanIndex(dir);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].name, "bowl_b");
  EXPECT_EQ(back[1].split, "val");
  EXPECT_EQ(back[2].category, Category::Distractor);

  EXPECT_EQ(scanSplitOf("train"), "train");
  EXPECT_EQ(scanSplitOf("val"), "train");  // val scenes are of the training instances
  EXPECT_EQ(scanSplitOf("test"), "val");
  const ScannedModels train = loadScannedModels(dir, "train"), test = loadScannedModels(dir, "test");
  ASSERT_EQ(train.instances.size(), 1u);
  EXPECT_EQ(train.instances[0].name, "mug_a");
  EXPECT_TRUE(train.instances[0].scanned);
  EXPECT_EQ(train.instances[0].handlePart, 1);
  EXPECT_EQ(train.instances[0].vertexAlbedo.size(), train.instances[0].mesh.vertices.size());
  EXPECT_NEAR(train.instances[0].scaleM, 0.1 * std::sqrt(3.0), 0.01);  // the sphere's own box, not the index's
  ASSERT_EQ(test.instances.size(), 1u);
  EXPECT_EQ(test.instances[0].name, "bowl_b");
  EXPECT_TRUE(test.instances[0].vertexAlbedo.empty());  // untextured: the procedural appearance
  ASSERT_EQ(train.distractors.size(), 1u);
  ASSERT_EQ(test.distractors.size(), 1u);
  EXPECT_FALSE(train.distractors[0].scanned);

  std::ofstream(dir / "index.json") << R"({"scans": [{"name": "x", "category": "teapot"}]})";
  try {
    readScanIndex(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("index.json scan 0"), std::string::npos) << e.what();
  }
}

TEST(ScannedModels, LayoutTakesScansFromTheirOwnStreamOnly) {
  std::vector<ShapeInstance> shapes;
  ShapeMeshOptions coarse;
  coarse.resolution = 24;
  for (Category c : {Category::Mug, Category::Bowl}) shapes.push_back(generateShape(c, 40 + categoryId(c), coarse));
  const SceneCatalog plain = makeSceneCatalog(shapes, 2, 3);
  SceneCatalog withScans = plain;
  ScannedModels scans;
  for (Category c : {Category::Mug, Category::Bowl}) {
    ScanIndexEntry e;
    e.name = categoryName(c) + "_scan";
    e.category = c;
    e.file = "x.ply";
    TriangleMesh sphere = colouredSphere(8, 10);
    for (auto& v : sphere.vertices) v *= 0.04f;
    scans.instances.push_back(sceneModelFromScan(e, sphere));
  }
  addScannedModels(withScans, scans);
  SceneLayoutOptions options;
  options.minObjects = options.maxObjects = 5;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    Rng a(seed), b(seed), scanRng(hashSeeds(seed, 9));
    const SceneLayout p = sampleSceneLayout(plain, options, a);
    // Share 0: the scans are there but never placed, and the layout is the plain one.
    const SceneLayout q = sampleSceneLayout(withScans, options, b, &scanRng);
    ASSERT_EQ(p.objects.size(), q.objects.size());
    for (size_t i = 0; i < p.objects.size(); ++i) {
      EXPECT_EQ(p.objects[i].modelIndex, q.objects[i].modelIndex);
      EXPECT_EQ(p.objects[i].positionM, q.objects[i].positionM);
    }
    // Share 1: every category slot is the scan of the category drawn for it.
    SceneLayoutOptions all = options;
    all.scanShare = 1;
    Rng c(seed), scanRng2(hashSeeds(seed, 9));
    const SceneLayout s = sampleSceneLayout(withScans, all, c, &scanRng2);
    int scanned = 0;
    for (const auto& o : s.objects)
      if (!o.distractor) {
        EXPECT_TRUE(withScans.instances[o.modelIndex].scanned);
        ++scanned;
      }
    EXPECT_GT(scanned, 0);
    // Deterministic per seed.
    Rng d(seed), scanRng3(hashSeeds(seed, 9));
    const SceneLayout s2 = sampleSceneLayout(withScans, all, d, &scanRng3);
    ASSERT_EQ(s.objects.size(), s2.objects.size());
    for (size_t i = 0; i < s.objects.size(); ++i) EXPECT_EQ(s.objects[i].modelIndex, s2.objects[i].modelIndex);
  }
}

}  // namespace
}  // namespace dtf

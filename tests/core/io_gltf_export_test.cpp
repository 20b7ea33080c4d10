#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>

#include <cstdlib>
#include <cstring>

#include "core/common/error.h"
#include "core/io/gltf_export.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;
using dtf::test::freshTestDir;

namespace {
TriangleMesh coloredTetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0.1f}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& v : m.vertices) m.normals.push_back((v - Eigen::Vector3f(0.025f, 0.025f, 0.025f)) * 3.0f);  // not unit
  m.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  return m;
}

// A mesh, a point cloud and a box in the camera frame, each node with a non-trivial transform.
GltfScene mixedScene() {
  GltfScene s;
  s.frame = GltfFrame::OpenCvCamera;
  GltfNode mesh{"mug_0007", Eigen::Matrix4d::Identity(), coloredTetrahedron()};
  mesh.transform.block<3, 1>(0, 3) = Eigen::Vector3d(0.1, -0.05, 0.8);
  PointCloud cloud;
  for (int i = 0; i < 50; ++i) {
    cloud.points.emplace_back(0.01f * i, 0.002f * i, 1.0f);
    cloud.colors.emplace_back(i / 50.0f, 0.5f, 1.0f - i / 50.0f);
  }
  GltfNode points{"observed points", Eigen::Matrix4d::Identity(), cloud};
  GltfNode box{"box", Eigen::Matrix4d::Identity(), boxEdgeLines({0.1, 0.2, 0.1}, {0, 1, 0})};
  box.transform.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  box.transform.block<3, 1>(0, 3) = Eigen::Vector3d(0.1, -0.05, 0.8);
  s.nodes = {mesh, points, box, GltfNode{"empty", Eigen::Matrix4d::Identity(), {}}};
  return s;
}

tinygltf::Model loadBack(const std::string& bytes, bool binary) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                 static_cast<unsigned>(bytes.size()))
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), "");
  EXPECT_TRUE(ok) << err;
  return model;
}

Eigen::Matrix4d nodeMatrix(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[4 * c + r];
  return m;
}

// The glTF-frame position of vertex `i` of the first primitive of node `node`.
Eigen::Vector3d worldVertex(const tinygltf::Model& model, int node, int i) {
  const tinygltf::Node& n = model.nodes.at(node);
  const tinygltf::Accessor& a = model.accessors.at(model.meshes.at(n.mesh).primitives.at(0).attributes.at("POSITION"));
  const tinygltf::BufferView& v = model.bufferViews.at(a.bufferView);
  float p[3];
  std::memcpy(p, model.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset + 12 * i, 12);
  return (nodeMatrix(n) * Eigen::Vector4d(p[0], p[1], p[2], 1)).head<3>();
}

// Runs the Khronos validator (tests/tools/validate_gltf.js); returns its exit code and report.
int validate(const fs::path& file, std::string& report) {
  const fs::path tools = fs::path(DTF_SOURCE_DIR) / "tests" / "tools";
  const fs::path out = file.string() + ".report.txt";
  std::string cmd = "node \"" + (tools / "validate_gltf.js").string() + "\" \"" + file.string() + "\" > \"" + out.string() + "\" 2>&1";
  int rc = std::system(cmd.c_str());
  report = dtf::test::readAllBytes(out);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

bool validatorAvailable(std::string& why) {
  if (std::system("node --version > /dev/null 2>&1") != 0) {
    why = "node is not installed";
    return false;
  }
  if (!fs::exists(fs::path(DTF_SOURCE_DIR) / "tests/tools/node_modules/gltf-validator")) {
    why = "tests/tools/node_modules/gltf-validator is missing (run: cd tests/tools && npm install)";
    return false;
  }
  return true;
}
}  // namespace

TEST(IoGltfExport, CameraPointOnOpticalAxisEndsOnGltfMinusZ) {
  GltfScene s;
  s.frame = GltfFrame::OpenCvCamera;
  PointCloud c;
  c.points = {{0, 0, 1}, {0.5f, 0.25f, 2}};  // on the optical axis; right and below it
  s.nodes.push_back({"p", Eigen::Matrix4d::Identity(), c});
  for (bool binary : {true, false}) {
    tinygltf::Model m = loadBack(gltfBytes(s, binary), binary);
    EXPECT_TRUE(worldVertex(m, 0, 0).isApprox(Eigen::Vector3d(0, 0, -1))) << worldVertex(m, 0, 0).transpose();
    EXPECT_TRUE(worldVertex(m, 0, 1).isApprox(Eigen::Vector3d(0.5, -0.25, -2))) << worldVertex(m, 0, 1).transpose();
  }
  s.frame = GltfFrame::ObjectCanonical;  // canonical frame: written as is
  tinygltf::Model m = loadBack(gltfBytes(s, true), true);
  EXPECT_TRUE(worldVertex(m, 0, 0).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(m.nodes[0].matrix.empty());
}

TEST(IoGltfExport, NodeTransformsComposeWithTheAxisChange) {
  tinygltf::Model m = loadBack(gltfBytes(mixedScene(), true), true);
  ASSERT_EQ(m.nodes.size(), 4u);
  ASSERT_EQ(m.scenes.at(0).nodes.size(), 4u);
  // Mesh vertex 1 (0.1, 0, 0) translated by (0.1, -0.05, 0.8) -> camera (0.2, -0.05, 0.8).
  EXPECT_TRUE(worldVertex(m, 0, 1).isApprox(Eigen::Vector3d(0.2, 0.05, -0.8), 1e-6)) << worldVertex(m, 0, 1).transpose();
  EXPECT_EQ(m.nodes[3].mesh, -1);  // empty node: no geometry
  EXPECT_EQ(m.meshes[0].primitives[0].mode, TINYGLTF_MODE_TRIANGLES);
  EXPECT_EQ(m.meshes[1].primitives[0].mode, TINYGLTF_MODE_POINTS);
  EXPECT_EQ(m.meshes[2].primitives[0].mode, TINYGLTF_MODE_LINE);
  EXPECT_EQ(m.accessors.at(m.meshes[2].primitives[0].indices).count, 24u);  // 12 box edges
  for (const char* attr : {"POSITION", "NORMAL", "COLOR_0"}) EXPECT_TRUE(m.meshes[0].primitives[0].attributes.count(attr)) << attr;
  const tinygltf::Accessor& pos = m.accessors.at(m.meshes[0].primitives[0].attributes.at("POSITION"));
  EXPECT_EQ(pos.minValues, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(pos.maxValues, (std::vector<double>{0.1f, 0.1f, 0.1f}));
}

TEST(IoGltfExport, BoxEdgesJoinCornersOneAxisApart) {
  GltfLines l = boxEdgeLines({2, 4, 6}, {1, 0, 0});
  ASSERT_EQ(l.points.size(), 8u);
  ASSERT_EQ(l.segments.size(), 12u);
  for (const auto& p : l.points) EXPECT_EQ(p.cwiseAbs(), Eigen::Vector3f(1, 2, 3));
  for (const auto& s : l.segments) {
    Eigen::Vector3f d = (l.points[s[0]] - l.points[s[1]]).cwiseAbs();
    EXPECT_EQ((d.array() > 0).count(), 1);  // parallel to one axis
  }
}

TEST(IoGltfExport, KhronosValidatorReportsNoErrors) {
  std::string why;
  if (!validatorAvailable(why)) GTEST_SKIP() << "glTF validator not available: " << why;
  fs::path d = freshTestDir();
  for (const char* name : {"scene.glb", "scene.gltf"}) {
    exportGltf(d / name, mixedScene());
    std::string report;
    int rc = validate(d / name, report);
    EXPECT_EQ(rc, 0) << name << ": " << report;
    EXPECT_NE(report.find("\"errors\":0"), std::string::npos) << report;
    EXPECT_NE(report.find("\"warnings\":0"), std::string::npos) << report;  // none today: keep it so
  }
  // The .gltf is self-contained: nothing but the two files and the reports was written.
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 4);
}

TEST(IoGltfExport, ValidatorCatchesABrokenFile) {
  // Guards the test above against a validator call that always succeeds.
  std::string why;
  if (!validatorAvailable(why)) GTEST_SKIP() << "glTF validator not available: " << why;
  fs::path d = freshTestDir();
  std::string bytes = gltfBytes(mixedScene(), false);
  size_t at = bytes.find("\"POSITION\"");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 10, "\"POSITIOM\"");
  dtf::test::writeAllBytes(d / "broken.gltf", bytes);
  std::string report;
  EXPECT_NE(validate(d / "broken.gltf", report), 0) << report;
}

TEST(IoGltfExport, BadScenesAndNamesAreRefused) {
  fs::path d = freshTestDir();
  EXPECT_INPUT_ERROR(exportGltf(d / "scene.obj", mixedScene()), "scene.obj", ".glb");
  GltfScene s = mixedScene();
  std::get<TriangleMesh>(s.nodes[0].geometry).triangles.push_back({0, 1, 7});
  EXPECT_INPUT_ERROR(exportGltf(d / "bad.glb", s), "bad.glb", "mug_0007", "index 7");
  s = mixedScene();
  std::get<PointCloud>(s.nodes[1].geometry).colors.pop_back();
  EXPECT_INPUT_ERROR(exportGltf(d / "bad.glb", s), "observed points", "49 colours");
  s = mixedScene();
  std::get<PointCloud>(s.nodes[1].geometry).points[3].x() = NAN;
  EXPECT_INPUT_ERROR(exportGltf(d / "bad.glb", s), "non-finite");
  EXPECT_FALSE(fs::exists(d / "bad.glb"));
}

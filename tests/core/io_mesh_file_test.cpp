#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/io/mesh_file.h"
#include "core/io/point_cloud_file.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;
using dtf::test::freshTestDir;

namespace {
// A closed tetrahedron with per-vertex normals and colours that are exact in 8 bits.
TriangleMesh tetrahedron(bool normals, bool colors) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  if (normals)
    for (const auto& v : m.vertices) m.normals.push_back((v - Eigen::Vector3f(0.25f, 0.25f, 0.25f)).normalized());
  if (colors) m.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {51 / 255.f, 102 / 255.f, 1}};
  return m;
}

void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b, float tol) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  ASSERT_EQ(a.colors.size(), b.colors.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) EXPECT_LT((a.vertices[i] - b.vertices[i]).norm(), tol) << i;
  for (size_t i = 0; i < a.normals.size(); ++i) EXPECT_LT((a.normals[i] - b.normals[i]).norm(), 1e-5f) << i;
  for (size_t i = 0; i < a.colors.size(); ++i) EXPECT_LT((a.colors[i] - b.colors[i]).norm(), 1e-6f) << i;
  for (size_t i = 0; i < a.triangles.size(); ++i) EXPECT_EQ(a.triangles[i], b.triangles[i]) << i;
}
}  // namespace

TEST(IoMeshFile, PlyRoundTripIsExact) {
  fs::path d = freshTestDir();
  for (bool normals : {false, true})
    for (bool colors : {false, true}) {
      TriangleMesh m = tetrahedron(normals, colors);
      m.vertices[1] = {0.1234567f, -3.3e-4f, 12345.678f};  // binary floats: bit-exact
      writeTriangleMesh(d / "t.ply", m);
      expectSameMesh(m, readTriangleMesh(d / "t.ply"), 0.0f + 1e-12f);
    }
}

TEST(IoMeshFile, PlyIsBinaryLittleEndianWithFloatXyzAndUcharRgb) {
  fs::path d = freshTestDir();
  writeTriangleMesh(d / "t.ply", tetrahedron(true, true));
  std::string bytes = dtf::test::readAllBytes(d / "t.ply");
  std::string header = bytes.substr(0, bytes.find("end_header"));
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos) << header;
  EXPECT_NE(header.find("property float x"), std::string::npos) << header;
  EXPECT_NE(header.find("property float nx"), std::string::npos) << header;
  EXPECT_NE(header.find("property uchar red"), std::string::npos) << header;
  EXPECT_NE(header.find("element face 4"), std::string::npos) << header;
}

TEST(IoMeshFile, ObjRoundTripWithinTextPrecision) {
  fs::path d = freshTestDir();
  for (bool normals : {false, true})
    for (bool colors : {false, true}) {
      TriangleMesh m = tetrahedron(normals, colors);
      m.vertices[1] = {0.1234567f, -3.3e-4f, 12.345678f};
      writeTriangleMesh(d / "t.obj", m);
      m.colors.clear();  // OBJ keeps no colours
      expectSameMesh(m, readTriangleMesh(d / "t.obj"), 1e-6f);
    }
}

TEST(IoMeshFile, ObjVertexColoursAreRead) {
  fs::path d = freshTestDir();
  dtf::test::writeAllBytes(d / "c.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
  TriangleMesh m = readTriangleMesh(d / "c.obj");
  ASSERT_EQ(m.colors.size(), 3u);
  EXPECT_LT((m.colors[1] - Eigen::Vector3f(0, 1, 0)).norm(), 1e-6f);
  EXPECT_EQ(m.triangles.at(0), Eigen::Vector3i(0, 1, 2));
}

TEST(IoMeshFile, NonManifoldTrianglesAreKeptByDuplicatingVertices) {
  fs::path d = freshTestDir();
  TriangleMesh m;
  // Three triangles sharing edge 0-1 (a "book"): OpenMesh cannot hold the third on that edge.
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  writeTriangleMesh(d / "book.ply", m);
  TriangleMesh r = readTriangleMesh(d / "book.ply");
  ASSERT_EQ(r.triangles.size(), 3u);
  EXPECT_EQ(r.vertices.size(), 8u);  // the third triangle got its own three vertices
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.vertices[r.triangles[2][k]], m.vertices[m.triangles[2][k]]);
}

TEST(IoMeshFile, PointCloudRoundTrip) {
  fs::path d = freshTestDir();
  PointCloud c;
  for (int i = 0; i < 100; ++i) {
    c.points.emplace_back(i * 0.01f, -i * 0.5f, 1.0f / (i + 1));
    c.colors.emplace_back((i % 256) / 255.f, 0.0f, 1.0f);
  }
  writePointCloudPly(d / "c.ply", c);
  PointCloud r = readPointCloudPly(d / "c.ply");
  ASSERT_EQ(r.points.size(), c.points.size());
  ASSERT_EQ(r.colors.size(), c.colors.size());
  for (size_t i = 0; i < c.points.size(); ++i) {
    EXPECT_EQ(r.points[i], c.points[i]);
    EXPECT_LT((r.colors[i] - c.colors[i]).norm(), 1e-6f);
  }
  c.colors.clear();
  writePointCloudPly(d / "plain.ply", c);
  EXPECT_TRUE(readPointCloudPly(d / "plain.ply").colors.empty());
}

TEST(IoMeshFile, ReadsAsciiPlyWithoutFaceElement) {
  fs::path d = freshTestDir();
  dtf::test::writeAllBytes(d / "a.ply",
                           "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                           "property float z\nend_header\n1 2 3\n4 5 6\n");
  PointCloud r = readPointCloudPly(d / "a.ply");
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.points[1], Eigen::Vector3f(4, 5, 6));
}

TEST(IoMeshFile, BadFilesAreRefusedWithTheFileNamed) {
  fs::path d = freshTestDir();
  writeTriangleMesh(d / "good.ply", tetrahedron(true, true));
  std::string good = dtf::test::readAllBytes(d / "good.ply");

  EXPECT_INPUT_ERROR(readTriangleMesh(d / "missing.ply"), "missing.ply", "not found");
  dtf::test::writeAllBytes(d / "empty.ply", "");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "empty.ply"), "empty.ply", "empty");
  dtf::test::writeAllBytes(d / "cut.ply", good.substr(0, good.size() - 7));
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "cut.ply"), "cut.ply", "truncated");
  dtf::test::writeAllBytes(d / "cuthead.ply", good.substr(0, 40));
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "cuthead.ply"), "cuthead.ply", "header");
  dtf::test::writeAllBytes(d / "text.ply", "hello, I am not a mesh\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "text.ply"), "text.ply", "not a PLY");
  dtf::test::writeAllBytes(d / "huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 99999999\n"
                                           "property float x\nend_header\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "huge.ply"), "huge.ply", "truncated");
  dtf::test::writeAllBytes(d / "asciicut.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                               "property float y\nproperty float z\nend_header\n1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "asciicut.ply"), "asciicut.ply", "truncated");
  dtf::test::writeAllBytes(d / "garbage.obj", "this is not\nan obj file\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "garbage.obj"), "garbage.obj", "no vertices");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "mesh.stl"), "mesh.stl", "unsupported");
  EXPECT_INPUT_ERROR(readPointCloudPly(d / "cloud.xyz"), "cloud.xyz", ".ply");
  // Not-a-number coordinates: OpenMesh would read ASCII "nan" as some finite value, silently.
  const std::string asciiHeader = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                  "property float z\nend_header\n";
  dtf::test::writeAllBytes(d / "nan.ply", asciiHeader + "0 0 0\n1 nan 0\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "nan.ply"), "nan.ply: data line 2", "'nan' is not a finite number");
  EXPECT_INPUT_ERROR(readPointCloudPly(d / "nan.ply"), "nan.ply: data line 2", "'nan' is not a finite number");
  dtf::test::writeAllBytes(d / "inf.ply", asciiHeader + "inf 0 0\n1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "inf.ply"), "inf.ply: data line 1", "'inf'");
  PointCloud withNan;
  withNan.points = {{0, 0, 0}, {1, std::nanf(""), 0}};
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n";
  binary.append(reinterpret_cast<const char*>(withNan.points[0].data()), 12);
  binary.append(reinterpret_cast<const char*>(withNan.points[1].data()), 12);
  dtf::test::writeAllBytes(d / "nanbin.ply", binary);
  EXPECT_INPUT_ERROR(readPointCloudPly(d / "nanbin.ply"), "nanbin.ply", "vertex 1 has a coordinate that is not a finite number");
}

TEST(IoMeshFile, InconsistentMeshesAreRefusedOnWrite) {
  fs::path d = freshTestDir();
  TriangleMesh m = tetrahedron(false, false);
  m.triangles.push_back({0, 1, 9});
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "bad.ply", m), "bad.ply", "index 9");
  m = tetrahedron(false, false);
  m.colors.resize(2);
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "bad.obj", m), "bad.obj", "2 colours");
  EXPECT_FALSE(fs::exists(d / "bad.ply"));
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "nofolder" / "x.ply", tetrahedron(false, false)), "x.ply");
}

TEST(IoMeshFile, HeaderThatHangsOpenMeshIsRefused) {
  // Found by the corrupt-input test: OpenMesh 9 loops forever on this header's "format ... e.0".
  const fs::path file = fs::path(DTF_TEST_DATA_DIR) / "data" / "io" / "openmesh_hang_bad_version.ply";
  EXPECT_INPUT_ERROR(readTriangleMesh(file), "openmesh_hang_bad_version.ply", "version 'e.0'");
  fs::path d = freshTestDir();
  dtf::test::writeAllBytes(d / "count.ply", "ply\nformat ascii 1.0\nelement vertex 4e7\nproperty float x\nend_header\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "count.ply"), "count.ply", "'4e7'");
}

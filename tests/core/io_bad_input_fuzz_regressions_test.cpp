// Inputs the libFuzzer targets (tests/fuzz) found crashing a reader, kept as unit tests so the fix
// stays: each must now be an InputError naming the file and line.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/io/mesh_file.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;

// fuzz_mesh_obj: a corner with a normal naming a vertex past the end made OpenMesh's OBJ reader
// write past its normal array (assertion in debug builds, heap overflow in release builds).
TEST(IoBadInputFuzzRegressions, ObjFaceWithNormalNamingAMissingVertex) {
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 4//1\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "a.obj"), (d / "a.obj").string() + ":5", "vertex 4", "3 vertices");
  // The fuzzer's own find: a vertex line cut to two numbers, so the quad's corner 4 names nothing.
  dtf::test::writeAllBytes(d / "b.obj", "# quad\nv 0 0 0\nv 1 0 0 1 0 0\nv 1 10 \nv 0 1 0\nvn 0 0 1\nvt 0 0\n"
                                        "f 1//1 2//1 3//1 4//1\nf 1/1 3/1 4/1\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "b.obj"), (d / "b.obj").string() + ":4", "three finite numbers x y z");
}

// fuzz_mesh_obj (UBSan): OpenMesh turns "v x y z r g b" colours into bytes with an unchecked
// float-to-uchar cast, undefined outside 0..1.
TEST(IoBadInputFuzzRegressions, ObjVertexColourOutsideZeroToOne) {
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "c.obj", "v 0 0 0 0.5 0.5 0.5\nv 1 0 0 -3 -2 -1\nv 0 1 0\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "c.obj"), "c.obj:2", "colour '-3'");
  dtf::test::writeAllBytes(d / "n.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "n.obj"), "n.obj:2", "finite");
  dtf::test::writeAllBytes(d / "ok.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
  EXPECT_EQ(readTriangleMesh(d / "ok.obj").colors.size(), 3u);
}

TEST(IoBadInputFuzzRegressions, ObjCornersThatNameNoVertex) {
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "zero.obj"), "zero.obj:4", "names no vertex");
  dtf::test::writeAllBytes(d / "back.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "back.obj"), "back.obj:4", "names no vertex");
  dtf::test::writeAllBytes(d / "word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "word.obj"), "word.obj:4", "vertex index");
  // Negative (relative) corners that do exist still read.
  dtf::test::writeAllBytes(d / "relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  EXPECT_EQ(readTriangleMesh(d / "relative.obj").triangles.size(), 1u);
}

// fuzz_mesh_obj (60 s run): a coordinate beyond float range ("0666...6", 120 digits)
// makes OpenMesh's `stream >> float` fail and drop that vertex line, so the quad's corner 4
// named a vertex it never made (assertion in the fuzz build, out-of-range write in Release).
// Normal and texture-coordinate indices are checked the same way.
TEST(IoBadInputFuzzRegressions, ObjNumbersBeyondFloatAndMissingNormals) {
  const fs::path d = dtf::test::freshTestDir();
  const std::string huge = "0" + std::string(120, '6');
  dtf::test::writeAllBytes(d / "huge.obj", "# quad\nv 0 0 0\nv 1 " + huge + " 0 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                                           "vt 0 0\nf 1//1 2//1 3//1 4//1\nf 1/1 3/1 4/1\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "huge.obj"), "huge.obj:3", "float range");
  dtf::test::writeAllBytes(d / "normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "normal.obj"), "normal.obj:5", "normal 2", "1 normals");
  dtf::test::writeAllBytes(d / "uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 1e99\nf 1/1 2/1 3/1\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "uv.obj"), "uv.obj:4", "1e99");
  dtf::test::writeAllBytes(d / "ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\n");
  EXPECT_EQ(readTriangleMesh(d / "ok.obj").triangles.size(), 1u);
}

// fuzz_mesh_obj (CI run of 9277d2a, UBSan): OpenMesh's own "vc r g b" colour line goes through the
// same unchecked byte cast as "v x y z r g b" ("vc 0 0444...4 1", 1e28).
TEST(IoBadInputFuzzRegressions, ObjColourLineOutsideZeroToOne) {
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "vc.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvc 0 0" + std::string(28, '4') + " 1\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "vc.obj"), "vc.obj:4", "vertex colour", "0..1");
  dtf::test::writeAllBytes(d / "short.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvc 0.5\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "short.obj"), "short.obj:4", "three numbers");
  dtf::test::writeAllBytes(d / "ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvc 1 0 0\nvc 0 1 0\nvc 0 0 1\nf 1 2 3\n");
  EXPECT_EQ(readTriangleMesh(d / "ok.obj").triangles.size(), 1u);
}

// OpenMesh skips a line that starts with "\v" or "\f" (white space it does not trim), so such a
// vertex line makes no vertex; counting it would let a corner name a vertex that does not exist.
TEST(IoBadInputFuzzRegressions, ObjLinesOpenMeshSkipsAreNotCounted) {
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "ff.obj", "v 0 0 0\nv 1 0 0\n\fv 0 1 0\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "ff.obj"), "ff.obj:4", "vertex 3", "2 vertices");
  dtf::test::writeAllBytes(d / "tabs.obj", "\t v 0 0 0\nv 1 0 0  \r\n  v 0 1 0\n\tf 1 2 3\n");
  EXPECT_EQ(readTriangleMesh(d / "tabs.obj").triangles.size(), 1u);
}

// "mtllib": OpenMesh opens the named file beside the OBJ and casts each material's Kd to bytes
// for the faces that use it; a device there would be read forever.
TEST(IoBadInputFuzzRegressions, ObjMaterialLibraryIsChecked) {
  const fs::path d = dtf::test::freshTestDir();
  const std::string mesh = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  dtf::test::writeAllBytes(d / "m.mtl", "newmtl red\nKd 1 0 0\n");
  dtf::test::writeAllBytes(d / "ok.obj", mesh);
  EXPECT_EQ(readTriangleMesh(d / "ok.obj").triangles.size(), 1u);
  dtf::test::writeAllBytes(d / "m.mtl", "newmtl red\n\nKd 1 0 3e38\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "ok.obj"), (d / "m.mtl").string() + ":3", "diffuse colour '3e38'");
  fs::remove(d / "m.mtl");
  fs::create_directory(d / "m.mtl");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "ok.obj"), "ok.obj:1", "not a regular file");
  // A library that does not exist: OpenMesh reads the mesh without materials, and so do we.
  dtf::test::writeAllBytes(d / "none.obj", "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(readTriangleMesh(d / "none.obj").triangles.size(), 1u);
}

// fuzz_mesh_ply (60 s run): in an ASCII PLY a colour byte of "6e23" made OpenMesh's
// reader fail mid-vertex and read a face's list length from the broken stream, allocating
// gigabytes. Every ASCII value is now checked against its declared type, token by token.
TEST(IoBadInputFuzzRegressions, AsciiPlyValuesMustFitTheirTypes) {
  const fs::path d = dtf::test::freshTestDir();
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  dtf::test::writeAllBytes(d / "ok.ply", header + "0 0 0 255\n1 0 0 0\n0 1 0 7\n3 0 1 2\n");
  EXPECT_EQ(readTriangleMesh(d / "ok.ply").triangles.size(), 1u);
  dtf::test::writeAllBytes(d / "byte.ply", header + "0 0 0 255\n1 0 0 " + std::string(24, '6') + "\n0 1 0 7\n3 0 1 2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "byte.ply"), "byte.ply: data line 2", "outside the range", "vertex 1, red");
  dtf::test::writeAllBytes(d / "index.ply", header + "0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1.5 2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "index.ply"), "index.ply: data line 4", "'1.5' is not an integer");
  dtf::test::writeAllBytes(d / "count.ply", header + "0 0 0 1\n1 0 0 1\n0 1 0 1\n300 0 1 2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "count.ply"), "count.ply: data line 4", "'300' is outside the range");
  dtf::test::writeAllBytes(d / "short.ply", header + "0 0 0 1\n1 0 0 1\n0 1 0 1\n4 0 1 2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "short.ply"), "short.ply", "truncated", "face 0 of 1");
  // Values may wrap lines (OpenMesh reads tokens, not lines); float colours must be in 0..1.
  dtf::test::writeAllBytes(d / "wrapped.ply", header + "0 0\n0 255 1 0 0 0 0 1 0 7 3\n0 1 2\n");
  EXPECT_EQ(readTriangleMesh(d / "wrapped.ply").triangles.size(), 1u);
  std::string floatColour = header;
  floatColour.replace(floatColour.find("uchar red"), 9, "float red");
  dtf::test::writeAllBytes(d / "fcolour.ply", floatColour + "0 0 0 0.5\n1 0 0 1\n0 1 0 300\n3 0 1 2\n");
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "fcolour.ply"), "fcolour.ply: data line 3", "colour outside 0..1");
}

// The binary twin of the float-colour rule: OpenMesh casts float colours to bytes unchecked.
TEST(IoBadInputFuzzRegressions, BinaryPlyFloatColoursMustBeInZeroToOne) {
  const fs::path d = dtf::test::freshTestDir();
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto file = [&](float red) {
    std::string bytes = header;
    auto put = [&](const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); };
    const float v[3][6] = {{0, 0, 0, red, 0, 0}, {1, 0, 0, 0, 1, 0}, {0, 1, 0, 0, 0, 1}};
    put(v, sizeof v);
    const unsigned char three = 3;
    const int32_t corners[3] = {0, 1, 2};
    put(&three, 1);
    put(corners, sizeof corners);
    return bytes;
  };
  dtf::test::writeAllBytes(d / "ok.ply", file(0.5f));
  const TriangleMesh ok = readTriangleMesh(d / "ok.ply");
  EXPECT_EQ(ok.triangles.size(), 1u);
  ASSERT_EQ(ok.colors.size(), 3u);
  dtf::test::writeAllBytes(d / "bright.ply", file(300.f));
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "bright.ply"), "bright.ply", "vertex 0: red 300", "outside 0..1");
  dtf::test::writeAllBytes(d / "nan.ply", file(std::nanf("")));
  EXPECT_INPUT_ERROR(readTriangleMesh(d / "nan.ply"), "nan.ply", "outside 0..1");
}

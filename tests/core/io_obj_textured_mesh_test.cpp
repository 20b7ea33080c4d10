// The textured OBJ reader on the real world's files: polygons, negative indices, every corner
// form, materials and textures (a PNG named .jpg, a missing texture, a missing .mtl), and the
// files it must refuse, each error naming the file.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/io/obj_textured_mesh.h"
#include "io_test_util.h"

namespace dtf {
namespace {

namespace fs = std::filesystem;
using test::freshTestDir;
using test::writeAllBytes;

bool anyContains(const std::vector<std::string>& lines, const std::string& part) {
  for (const auto& l : lines)
    if (l.find(part) != std::string::npos) return true;
  return false;
}

// A 4 x 2 red/blue PNG written under `file` (whatever its extension says).
void writePngBytes(const fs::path& file) {
  cv::Mat image(2, 4, CV_8UC3, cv::Scalar(0, 0, 255));
  image.col(3).setTo(cv::Scalar(255, 0, 0));
  std::vector<unsigned char> bytes;
  ASSERT_TRUE(cv::imencode(".png", image, bytes));
  writeAllBytes(file, std::string(bytes.begin(), bytes.end()));
}

const char* kQuadObj =
    "# a unit square as one quad and a triangle fan, with materials\r\n"
    "mtllib model.mtl\r\n"
    "o square\r\n"
    "v 0 0 0\r\n"
    "v 1 0 0\r\n"
    "v 1 1 0\r\n"
    "v 0 1 \\\r\n"
    "  0\r\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "usemtl painted\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "usemtl plain\n"
    "f -4//1 -2//1 -1//1\n"
    "s off\n"
    "l 1 2\n";

TEST(IoObjTexturedMesh, ReadsPolygonsNegativeIndicesCornerFormsAndAPngNamedJpg) {
  const fs::path dir = freshTestDir();
  writeAllBytes(dir / "model.obj", kQuadObj);
  writeAllBytes(dir / "model.mtl",
                "newmtl painted\nKd 0.5 0.25 1\nmap_Kd -s 1 1 1 images\\texture0.jpg\n"
                "newmtl plain\nKd 0.1 0.2 0.3\n");
  fs::create_directories(dir / "images");
  writePngBytes(dir / "images" / "texture0.jpg");

  const TexturedObj obj = readTexturedObj(dir / "model.obj");
  ASSERT_EQ(obj.mesh.vertices.size(), 4u);
  EXPECT_FLOAT_EQ(obj.mesh.vertices[3].y(), 1.0f);
  EXPECT_FLOAT_EQ(obj.mesh.vertices[3].z(), 0.0f);  // the continued line
  ASSERT_EQ(obj.mesh.triangles.size(), 3u);          // quad -> 2, triangle -> 1
  EXPECT_EQ(obj.mesh.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(obj.mesh.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(obj.mesh.triangles[2], Eigen::Vector3i(0, 2, 3));  // -4, -2, -1 of 4 vertices
  EXPECT_EQ(obj.triangleTexcoords[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(obj.triangleTexcoords[2], Eigen::Vector3i(-1, -1, -1));
  ASSERT_EQ(obj.materials.size(), 2u);
  EXPECT_EQ(obj.triangleMaterials, (std::vector<int>{0, 0, 1}));
  EXPECT_TRUE(obj.warnings.empty()) << obj.warnings.front();
  const ObjMaterial& painted = obj.materials[0];
  EXPECT_EQ(painted.name, "painted");
  EXPECT_FLOAT_EQ(painted.diffuse.y(), 0.25f);
  EXPECT_EQ(painted.textureFile, dir / "images" / "texture0.jpg");
  EXPECT_EQ(painted.textureFormat, ImageFormat::Png);  // from the bytes, not the name
  ASSERT_FALSE(painted.texture.empty());
  EXPECT_EQ(painted.texture.cols, 4);
  EXPECT_TRUE(obj.materials[1].texture.empty());
  EXPECT_TRUE(obj.hasTexture());
}

TEST(IoObjTexturedMesh, FindsATextureBesideTheObjWhenTheNamedPathIsWrong) {
  const fs::path dir = freshTestDir();
  writeAllBytes(dir / "model.obj", kQuadObj);
  writeAllBytes(dir / "model.mtl", "newmtl painted\nmap_Kd ../../elsewhere/texture0.jpg\nnewmtl plain\n");
  fs::create_directories(dir / "images");
  writePngBytes(dir / "images" / "texture0.jpg");
  const TexturedObj obj = readTexturedObj(dir / "model.obj");
  EXPECT_EQ(obj.materials[0].textureFile, dir / "images" / "texture0.jpg");
  EXPECT_TRUE(obj.hasTexture());
  EXPECT_TRUE(obj.warnings.empty());
}

TEST(IoObjTexturedMesh, AMissingTextureIsAWarningNamingItAndTheGeometryIsKept) {
  const fs::path dir = freshTestDir();
  writeAllBytes(dir / "model.obj", kQuadObj);
  writeAllBytes(dir / "model.mtl", "newmtl painted\nmap_Kd gone.png\nnewmtl plain\n");
  const TexturedObj obj = readTexturedObj(dir / "model.obj");
  EXPECT_EQ(obj.mesh.triangles.size(), 3u);
  EXPECT_FALSE(obj.hasTexture());
  ASSERT_EQ(obj.warnings.size(), 1u);
  EXPECT_NE(obj.warnings[0].find((dir / "gone.png").string()), std::string::npos) << obj.warnings[0];
  EXPECT_NE(obj.warnings[0].find("not found"), std::string::npos) << obj.warnings[0];
}

TEST(IoObjTexturedMesh, ATextureThatCannotBeDecodedIsAWarningNamingIt) {
  const fs::path dir = freshTestDir();
  writeAllBytes(dir / "model.obj", kQuadObj);
  writeAllBytes(dir / "model.mtl", "newmtl painted\nmap_Kd broken.jpg\nnewmtl plain\n");
  writeAllBytes(dir / "broken.jpg", "this is not an image at all");
  const TexturedObj obj = readTexturedObj(dir / "model.obj");
  EXPECT_EQ(obj.mesh.triangles.size(), 3u);
  EXPECT_FALSE(obj.hasTexture());
  ASSERT_EQ(obj.warnings.size(), 1u);
  EXPECT_NE(obj.warnings[0].find((dir / "broken.jpg").string()), std::string::npos) << obj.warnings[0];
}

TEST(IoObjTexturedMesh, AMissingMtlIsAWarningNamingItAndItsMaterialsAreReportedUndefined) {
  const fs::path dir = freshTestDir();
  writeAllBytes(dir / "model.obj", kQuadObj);
  const TexturedObj obj = readTexturedObj(dir / "model.obj");
  EXPECT_EQ(obj.mesh.triangles.size(), 3u);
  EXPECT_TRUE(anyContains(obj.warnings, (dir / "model.mtl").string()));
  EXPECT_TRUE(anyContains(obj.warnings, "material 'painted' is used but defined in no material file"));
}

TEST(IoObjTexturedMesh, RefusesFilesWithNoFacesAndBadCornersNamingTheFile) {
  const fs::path dir = freshTestDir();
  const fs::path file = dir / "model.obj";
  writeAllBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string(), "no faces");
  writeAllBytes(file, "");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string(), "no faces");
  writeAllBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string() + ":4", "out of range");
  writeAllBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string() + ":4", "out of range");
  writeAllBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string() + ":4", "index 0");
  writeAllBytes(file, "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string() + ":2", "finite");
  writeAllBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/5 2/1 3/1\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string() + ":4", "texture coordinate");
  writeAllBytes(file, "v 0 0\n");
  EXPECT_INPUT_ERROR(readTexturedObj(file), file.string() + ":1", "3 coordinates");
  EXPECT_INPUT_ERROR(readTexturedObj(dir / "absent.obj"), (dir / "absent.obj").string());
}

TEST(IoObjTexturedMesh, ReadsVertexColours) {
  const fs::path dir = freshTestDir();
  writeAllBytes(dir / "model.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
  const TexturedObj obj = readTexturedObj(dir / "model.obj");
  ASSERT_EQ(obj.mesh.colors.size(), 3u);
  EXPECT_FLOAT_EQ(obj.mesh.colors[1].y(), 1.0f);
}

}  // namespace
}  // namespace dtf

// Reading the textured Wavefront OBJ models of the real world (ShapeNet / NOCS obj_models,
// object scans): geometry, texture coordinates and materials from the .mtl, with the texture
// images themselves. Written here rather than through OpenMesh (core/io/mesh_file.h), which
// keeps only manifold connectivity (so it splits the vertices of the non-manifold ShapeNet
// models), drops the per-corner texture coordinates of "f v/vt" faces and reads no textures.
//
// What is accepted: "v x y z [w | r g b]", "vt u [v [w]]", "vn", "f" with "v", "v/vt", "v//vn" and
// "v/vt/vn" corners, negative (relative) indices, polygons (fan-triangulated), "l"/"p"/"o"/"g"/
// "s" and unknown statements (ignored), "mtllib" (every file named on the line, relative to the
// OBJ's folder), "usemtl", line continuations ("\" at the end of a line), CRLF line ends.
// From the .mtl: "newmtl", "Kd", "map_Kd" (options such as "-s 1 1 1" skipped; the last word is the
// file, relative to the .mtl's folder, with "\" taken as "/").
//
// The real world, handled as warnings (the geometry is still used; each names the file): a
// missing .mtl, a material used but defined nowhere, a texture that is missing, a texture that
// cannot be decoded. A texture whose bytes are another format than its name says (ShapeNet's PNGs
// named .jpg) is decoded from its bytes, not its name, and is no warning. When a texture is not
// found where named, the same file name is looked for in the OBJ's folder and in images/ beside it
// (ShapeNet's layout) before it is reported missing.
//
// Errors (InputError naming the file and line): a missing or unreadable OBJ, an OBJ with no faces,
// a face corner index out of range or zero, a non-finite coordinate, a statement with too few or
// unparsable numbers.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/io/image_file.h"

namespace dtf {

struct ObjMaterial {
  std::string name;
  Eigen::Vector3f diffuse = Eigen::Vector3f::Constant(0.8f);  // Kd (0.8 when not given, as OBJ viewers do)
  std::filesystem::path textureFile;  // map_Kd where it was found (or as named when missing); empty when none
  cv::Mat texture;                    // decoded as stored (8-bit BGR / BGRA / gray); empty when none or unusable
  ImageFormat textureFormat = ImageFormat::Other;  // from the bytes
};

struct TexturedObj {
  TriangleMesh mesh;  // every "v" (colours when every "v" line has them), triangles; no normals
  std::vector<Eigen::Vector2f> texcoords;          // every "vt" (u, v)
  std::vector<Eigen::Vector3i> triangleTexcoords;  // per triangle: indices into texcoords, (-1,-1,-1) when the face has none
  std::vector<int> triangleMaterials;              // per triangle: index into materials, -1 when none
  std::vector<ObjMaterial> materials;
  std::vector<std::string> warnings;               // each names the file it is about
  // Whether any material has a decoded texture.
  bool hasTexture() const;
};

TexturedObj readTexturedObj(const std::filesystem::path& file);

}  // namespace dtf

// Triangle meshes on disk, through OpenMesh: PLY (written binary little-endian with float xyz,
// optional float normals, uchar rgb) and Wavefront OBJ (text; normals as vn; vertex colours are
// read from "v x y z r g b" lines but not written: OpenMesh's OBJ writer has none). The format
// follows the extension (.ply / .obj, any case).
#pragma once
#include <filesystem>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Reads vertices, triangles (polygons are fan-triangulated by OpenMesh), and normals and colours
// when the file has them (colours scaled to 0..1). Throws InputError naming the file when it is
// missing, empty, truncated, not a mesh in that format, or has an unsupported extension.
// OpenMesh keeps only manifold connectivity: a face it cannot attach gets its own copies of its
// vertices, so such files read with more vertices than they store (same triangles, same shape).
TriangleMesh readTriangleMesh(const std::filesystem::path& file);

// Atomic write. Normals and colours are written when the mesh has one per vertex. The same
// manifold rule applies: vertices of non-manifold or degenerate triangles are duplicated.
// Throws InputError for an unsupported extension, triangle indices out of range, or normals /
// colours whose count differs from the vertex count.
void writeTriangleMesh(const std::filesystem::path& file, const TriangleMesh& mesh);

}  // namespace dtf

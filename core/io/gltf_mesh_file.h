// Triangle meshes from glTF 2.0 files (.gltf with its buffers, or binary .glb), through tinygltf:
// every triangle primitive of every node of the default scene (all nodes when the file has no
// scene), moved by the node transforms into the file's frame and merged into one mesh. Positions
// only (the viewer normalises and fits shapes; colours and normals are not needed).
#pragma once
#include <filesystem>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Throws InputError naming the file when it is missing, not glTF, holds no triangles, or an
// accessor is out of range or of an unsupported type (positions must be float VEC3).
TriangleMesh readGltfTriangleMesh(const std::filesystem::path& file);

}  // namespace dtf

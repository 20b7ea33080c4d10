// Checks made before handing a mesh file to OpenMesh, whose readers report few failures: a
// missing or empty file, and for PLY a header that parses and, for binary PLY, enough bytes after
// it for every element it declares (OpenMesh would otherwise read a truncated file as zeros); for
// OBJ, vertex lines with x y z and face corners that name existing vertices.
#pragma once
#include <filesystem>
#include <string>

namespace dtf::detail {

// ext is ".ply" or ".obj". Throws InputError naming the file.
void checkMeshFileBeforeReading(const std::filesystem::path& file, const std::string& ext);

}  // namespace dtf::detail

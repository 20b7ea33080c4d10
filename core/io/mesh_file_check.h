// Checks made before handing a mesh file to OpenMesh, whose readers trust the file: a missing,
// empty or irregular file here, then the format's rules (core/io/ply_file_check.h,
// core/io/obj_file_check.h).
#pragma once
#include <Eigen/Core>
#include <vector>
#include <filesystem>
#include <string>

namespace dtf::detail {

// ext is ".ply" or ".obj". Throws InputError naming the file.
void checkMeshFileBeforeReading(const std::filesystem::path& file, const std::string& ext);

// After reading: every vertex coordinate finite (a binary PLY can store NaN or inf as floats).
// Throws InputError naming the file and the first bad vertex.
void requireFiniteVertices(const std::vector<Eigen::Vector3f>& vertices, const std::filesystem::path& file);

}  // namespace dtf::detail

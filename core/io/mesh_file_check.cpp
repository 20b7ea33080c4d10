#include "core/io/mesh_file_check.h"

#include "core/common/error.h"
#include "core/io/obj_file_check.h"
#include "core/io/ply_file_check.h"

namespace dtf::detail {

namespace fs = std::filesystem;

void checkMeshFileBeforeReading(const fs::path& file, const std::string& ext) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file.string(), "file not found");
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string(), "not a regular file");
  uintmax_t bytes = fs::file_size(file, ec);
  if (ec) throw InputError(file.string(), "cannot be read: " + ec.message());
  if (bytes == 0) throw InputError(file.string(), "empty file (0 bytes)");
  if (ext == ".ply") checkPlyBeforeReading(file, bytes);
  if (ext == ".obj") checkObjBeforeReading(file);
}

void requireFiniteVertices(const std::vector<Eigen::Vector3f>& vertices, const std::filesystem::path& file) {
  for (size_t i = 0; i < vertices.size(); ++i)
    if (!vertices[i].allFinite())
      throw InputError(file.string(), "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
}

}  // namespace dtf::detail

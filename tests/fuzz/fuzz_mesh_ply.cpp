// libFuzzer target: PLY meshes (readTriangleMesh, OpenMesh's reader) and the point-cloud reader
// of the same files.
#include "core/io/mesh_file.h"
#include "core/io/point_cloud_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = dtf::fuzz::scratchDir() / "mesh.ply";
  dtf::fuzz::writeBytes(file, data, size);
  dtf::fuzz::expectReadOrError([&] { dtf::readTriangleMesh(file); });
  dtf::fuzz::expectReadOrError([&] { dtf::readPointCloudPly(file); });
  return 0;
}

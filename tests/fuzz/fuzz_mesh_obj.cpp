// libFuzzer target: Wavefront OBJ meshes (readTriangleMesh, OpenMesh's reader).
#include "core/io/mesh_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = dtf::fuzz::scratchDir() / "mesh.obj";
  dtf::fuzz::writeBytes(file, data, size);
  dtf::fuzz::expectReadOrError([&] { dtf::readTriangleMesh(file); });
  return 0;
}

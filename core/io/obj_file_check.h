// Checks an OBJ file before OpenMesh's OBJ reader sees it. That reader trusts the file: corner
// indices are used unchecked, colours become bytes through an unchecked float-to-uchar cast, and
// "mtllib" opens whatever path follows it. Each rule below mirrors how OpenMesh 9 reads a line,
// so that what we count is what it creates (every rule came from a tests/fuzz/fuzz_mesh_obj.cpp
// find; the regressions are in tests/core/io_bad_input_fuzz_regressions_test.cpp).
#pragma once
#include <filesystem>

namespace dtf::detail {

// Throws InputError naming the file and line (or the material file and its line).
void checkObjBeforeReading(const std::filesystem::path& file);

}  // namespace dtf::detail

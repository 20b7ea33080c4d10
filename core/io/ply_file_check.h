// Checks a PLY file before OpenMesh's PLY reader sees it: a header it can parse (its parser
// loops forever on some malformed lines), for binary PLY enough bytes for every element declared
// (it would read a truncated file as zeros), and for ASCII PLY every value read the way OpenMesh
// reads it, token by token in the header's element and property order, fitting its declared type
// (a colour byte of "6e23" made OpenMesh read a list length from a failed stream and allocate
// gigabytes: tests/fuzz/fuzz_mesh_ply.cpp). Float colours, ASCII or binary, must lie in 0..1:
// OpenMesh casts them to bytes unchecked.
#pragma once
#include <cstdint>
#include <filesystem>

namespace dtf::detail {

// Throws InputError naming the file and the header or data line.
void checkPlyBeforeReading(const std::filesystem::path& file, uintmax_t fileBytes);

}  // namespace dtf::detail

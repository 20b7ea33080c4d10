// Reading a whole (small) input file: JSON configs, manifests, meta.txt, results. One place that
// tells the user what is wrong with the path itself before any parser sees the bytes, because an
// std::ifstream opened on a folder "succeeds" on Linux and then reads nothing, which parsers report
// as a baffling "unexpected end of input".
#pragma once
#include <filesystem>
#include <string>

namespace dtf {

// The file's bytes. Throws InputError(file, ...) when it does not exist, is a folder (or another
// non-regular file such as a FIFO, which could block), or cannot be read.
std::string readWholeFile(const std::filesystem::path& file);

// The path checks of readWholeFile alone, for readers that open the file themselves: throws
// InputError(file, ...) unless `file` is (or links to) a regular file. A FIFO or a device such
// as /dev/urandom would block the reader or never end; a dangling link or a link loop is named
// as such rather than as a missing file. `noun` completes "is a folder, not a(n) ...".
void requireRegularFile(const std::filesystem::path& file, const std::string& noun = "file");

}  // namespace dtf

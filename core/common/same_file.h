// Whether two paths name the same file, for commands that write a result next to their inputs:
// `--out` equal to an input (the same path, another spelling of it, a link or a hard link to it)
// would replace that input with the result.
#pragma once
#include <filesystem>
#include <string>

namespace dtf {

// True when `a` and `b` are the same file: equivalent when both exist (links and hard links
// included), else the same path after resolving ".", "..", links and the working folder.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws InputError(outOption, ...) naming both paths when `out` is the same file as `input`.
// Call before any work, so that a mistaken command costs nothing and destroys nothing.
void requireOutputIsNotInput(const std::filesystem::path& out, const std::string& outOption,
                             const std::filesystem::path& input, const std::string& inputOption);

}  // namespace dtf

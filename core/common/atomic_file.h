// Writing files so that an interrupted run leaves either the old file or the new one, never a torn
// one: everything goes to a temporary name beside the target and is renamed into place.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

namespace dtf {

// Calls write(tmpPath) to produce the content at a temporary path in the target's folder, then
// fsyncs and renames it onto `target`. On any exception the temporary file is removed and the
// exception propagates (the old target, if any, is untouched). Throws InputError when the folder
// does not exist or is not writable.
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(const std::filesystem::path& tmpPath)>& write);

// Convenience: atomically writes `bytes` to `target`.
void writeBytesAtomically(const std::filesystem::path& target, const std::string& bytes);

}  // namespace dtf

// Reading a JSON input file (configs, manifests, ground truth, intrinsics) with one wording for
// every failure, so each reader only has to check the document's contents.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

namespace dtf {

// The parsed document. Throws InputError(file, ...) for a missing file, a folder or other
// non-regular file (readWholeFile), and text that is not JSON ("not valid JSON: <parser's reason>").
nlohmann::json readJsonFile(const std::filesystem::path& file);

}  // namespace dtf

#include "core/common/json_file.h"

#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  const std::string text = readWholeFile(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace dtf

// Reading a network config's JSON object strictly, shared by the pose and point-classifier
// configs: a missing key keeps its default, a key of the wrong type or one the config does not
// know is an InputError naming `where` (the file and section), so a typo never trains silently
// with a default.
#pragma once
#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "core/common/error.h"

namespace dtf::nets {

// Reads j[key] into out when present.
template <typename T>
void readField(const nlohmann::json& j, const char* key, T& out, const std::string& where) {
  if (!j.contains(key)) return;
  try {
    out = j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(where, std::string("field '") + key + "' has the wrong type: " + j.at(key).dump());
  }
}

// j must be an object whose keys are all in `allowed`.
inline void checkKeys(const nlohmann::json& j, const std::set<std::string>& allowed, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "expected a JSON object, got " + j.dump());
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key())) throw InputError(where, "unknown field '" + it.key() + "'");
}

}  // namespace dtf::nets

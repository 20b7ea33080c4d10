#include "core/common/category.h"

namespace dtf {

namespace {
const std::array<std::string, 7> kNames = {"distractor", "bottle", "bowl", "camera", "can", "laptop", "mug"};
}

const std::string& categoryName(Category c) { return kNames.at(static_cast<size_t>(c)); }

std::optional<Category> categoryFromName(const std::string& name) {
  for (size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<Category>(i);
  return std::nullopt;
}

std::optional<Category> categoryFromId(int id) {
  if (id < 0 || id > 6) return std::nullopt;
  return static_cast<Category>(id);
}

bool isAxisSymmetric(Category c, bool handleVisible) {
  switch (c) {
    case Category::Bottle:
    case Category::Bowl:
    case Category::Can: return true;
    case Category::Mug: return !handleVisible;
    default: return false;
  }
}

}  // namespace dtf

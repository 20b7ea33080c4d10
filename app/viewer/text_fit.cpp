#include "app/viewer/text_fit.h"

namespace dtf::viewer {

std::string elidePathFront(const std::string& path, float maxWidth, const std::function<float(const std::string&)>& textWidth) {
  if (textWidth(path) <= maxWidth) return path;
  // Whole components first: drop folders from the front while the rest does not fit.
  for (size_t slash = path.find('/', 1); slash != std::string::npos; slash = path.find('/', slash + 1)) {
    const std::string candidate = "..." + path.substr(slash);
    if (textWidth(candidate) <= maxWidth) return candidate;
  }
  // Not even the last component fits: its end, character by character.
  for (size_t cut = 1; cut < path.size(); ++cut) {
    const std::string candidate = "..." + path.substr(cut);
    if (textWidth(candidate) <= maxWidth) return candidate;
  }
  return "...";
}

}  // namespace dtf::viewer

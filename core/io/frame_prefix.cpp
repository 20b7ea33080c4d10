#include "core/io/frame_prefix.h"

namespace dtf {

std::string framePrefixOf(const std::string& argument) {
  for (const char* suffix :
       {"_color.png", "_color.jpg", "_color.jpeg", "_depth.png", "_mask.png", "_coord.png", "_meta.txt", "_gt.json"}) {
    const std::string s(suffix);
    if (argument.size() > s.size() && argument.compare(argument.size() - s.size(), s.size(), s) == 0 &&
        argument[argument.size() - s.size() - 1] != '/')
      return argument.substr(0, argument.size() - s.size());
  }
  return argument;
}

}  // namespace dtf

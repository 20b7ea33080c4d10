#include "app/viewer/viewer_options.h"

#include <cstdio>
#include <stdexcept>

namespace dtf::viewer {

void parseSize(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 ||
      h < 16 || w > 16384 || h > 16384)
    throw std::invalid_argument("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 1280x800 (16..16384 each)");
  *width = w;
  *height = h;
}

}  // namespace dtf::viewer

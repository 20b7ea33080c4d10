// Fitting a path into a width on one line: leading folders give way to "..." first, so the end
// of the path (the frame's name) stays whole; a line that wraps inside a name is hard to read.
#pragma once
#include <functional>
#include <string>

namespace dtf::viewer {

// `path` if it fits in maxWidth (as measured by textWidth), else ".../" + its last components
// that fit, else "..." + the end of its last component that fits.
std::string elidePathFront(const std::string& path, float maxWidth, const std::function<float(const std::string&)>& textWidth);

}  // namespace dtf::viewer

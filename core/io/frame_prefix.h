// A frame as the user names it on a command line: its prefix DIR/NNNN, or any one of its files
// (DIR/NNNN_color.png, _depth.png, ...), which a shell's tab completion gives.
#pragma once
#include <string>

namespace dtf {

// `argument` with a frame file's suffix (_color.png, _color.jpg, _color.jpeg, _depth.png,
// _mask.png, _coord.png, _meta.txt, _gt.json) taken off; any other argument unchanged.
std::string framePrefixOf(const std::string& argument);

}  // namespace dtf

// Where some of the panels' widgets were drawn this frame, by name ("frame.path", "objects.detect",
// "objects.prediction3", "editor.pc1", ...): the --state-out report lists them so that a test
// driving the real window with X events finds what to click without guessing pixels.
#pragma once
#include <array>
#include <map>
#include <string>

namespace dtf::viewer {

// x, y, width, height in ImGui's coordinates (window points).
using UiItems = std::map<std::string, std::array<float, 4>>;

// Records ImGui's last item (the widget just drawn) under `name`.
void noteItem(UiItems& items, const std::string& name);

}  // namespace dtf::viewer

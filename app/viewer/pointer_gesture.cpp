#include "app/viewer/pointer_gesture.h"

#include <imgui.h>

#include <cmath>

namespace dtf::viewer {
namespace {

// When button `b` went down this frame: its window event's time, else ImGui's clock.
double pressTime(const std::vector<render::InputEvent>& fed, int b) {
  for (const render::InputEvent& e : fed)
    if (e.kind == render::InputEvent::Kind::MouseButton && e.code == b && e.down) return e.seconds;
  return ImGui::GetTime();
}

}  // namespace

void trackPointer(PointerGesture& g, const ImGuiIO& io, const std::vector<render::InputEvent>& fed) {
  g.clicked = g.doubleClicked = false;
  g.orbitX = g.orbitY = g.panX = g.panY = 0.f;
  const bool pointerValid = io.MousePos.x > -1e30f && io.MousePos.y > -1e30f;
  for (int b = 0; b < 3; ++b) {
    PointerGesture::Button& button = g.buttons[b];
    // A press over a panel belongs to the panel for its whole drag.
    if (io.MouseClicked[b] && !io.WantCaptureMouse && pointerValid) {
      button = PointerGesture::Button{};
      button.down = true;
      button.pressX = button.lastX = io.MouseClickedPos[b].x;
      button.pressY = button.lastY = io.MouseClickedPos[b].y;
      button.pressSeconds = pressTime(fed, b);
    }
    if (!button.down) continue;
    if (pointerValid) {
      const float fromPressX = io.MousePos.x - button.pressX, fromPressY = io.MousePos.y - button.pressY;
      if (!button.dragging && std::hypot(fromPressX, fromPressY) > PointerGesture::kClickSlopPx) button.dragging = true;
      if (button.dragging) {
        const float dx = io.MousePos.x - button.lastX, dy = io.MousePos.y - button.lastY;
        (b == 0 ? g.orbitX : g.panX) += dx;
        (b == 0 ? g.orbitY : g.panY) += dy;
        button.lastX = io.MousePos.x;
        button.lastY = io.MousePos.y;
      }
    }
    if (io.MouseReleased[b] || !io.MouseDown[b]) {
      if (b == 0 && !button.dragging) {
        g.clicked = true;
        g.clickX = button.pressX;
        g.clickY = button.pressY;
        ++g.clicks;
        g.doubleClicked = button.pressSeconds - g.lastClickSeconds < PointerGesture::kDoubleClickSeconds &&
                          std::hypot(button.pressX - g.lastClickX, button.pressY - g.lastClickY) <= 2 * PointerGesture::kClickSlopPx;
        // A third click starts a new pair rather than making a second double click.
        g.lastClickSeconds = g.doubleClicked ? -1e9 : button.pressSeconds;
        g.lastClickX = button.pressX;
        g.lastClickY = button.pressY;
      }
      button.down = button.dragging = false;
    }
  }
}

}  // namespace dtf::viewer

// The 3D view's mouse as gestures: a drag orbits (left) or pans (right, middle) by the motion since
// the button went down, never by the pointer's jump from where it was last seen; a press and
// release that moved less than kClickSlopPx is a click, not a drag, and two clicks close in time
// (timed by their window events, so it holds at a low frame rate) and place are a double click.
// trackPointer fills it at the start of every frame; the scene view orbits from it and picking
// reads `clicked` / `doubleClicked`.
#pragma once
#include <vector>

#include "render/input_queue.h"

struct ImGuiIO;

namespace dtf::viewer {

struct PointerGesture {
  static constexpr float kClickSlopPx = 4.f;
  static constexpr double kDoubleClickSeconds = 0.4;

  // This frame's outcome (reset by every trackPointer). Positions are ImGui's (window points;
  // times io.DisplayFramebufferScale for the renderer's pixels).
  bool clicked = false;        // a left click released this frame in the 3D view (pressed off the panels)
  bool doubleClicked = false;  // that click was the second of a double click
  float clickX = 0, clickY = 0;
  float orbitX = 0, orbitY = 0;  // left-drag motion to apply this frame
  float panX = 0, panY = 0;      // right- or middle-drag motion to apply this frame
  long clicks = 0;               // clicks so far (the GUI test reads it)

  // Between frames: each button's press.
  struct Button {
    bool down = false;      // pressed in the 3D view and not yet released
    bool dragging = false;  // moved beyond kClickSlopPx since the press
    float pressX = 0, pressY = 0, lastX = 0, lastY = 0;
    double pressSeconds = 0;
  };
  Button buttons[3];
  double lastClickSeconds = -1e9;  // the press time of the last click (for the double click)
  float lastClickX = 0, lastClickY = 0;
};

// Updates `gesture` from this frame's ImGui io (after NewFrame) and the window events fed to it
// (ImGuiLayer::fedEvents; empty headless, where ImGui's clock times the presses).
void trackPointer(PointerGesture& gesture, const ImGuiIO& io, const std::vector<render::InputEvent>& fed);

}  // namespace dtf::viewer

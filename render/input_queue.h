// The window's input events in arrival order, fed to ImGui at most one change per key or mouse
// button per frame. ImGui 1.86 (Debian's) reads a polled key state, so a key pressed and released
// between two frames never showed as pressed; this queue "trickles" them instead (as ImGui 1.87's
// own input queue does): the press is seen down for one frame, the release the next, whatever the
// frame time. No window or ImGui needed, so the rules are unit-tested.
#pragma once
#include <cstddef>
#include <deque>
#include <vector>

namespace dtf::render {

struct InputEvent {
  enum class Kind { Key, Char, MouseButton, MousePos, Scroll, Focus };
  Kind kind = Kind::Key;
  int code = 0;         // Key: the GLFW key code; MouseButton: 0 left, 1 right, 2 middle; Char: the code point
  bool down = false;    // Key, MouseButton: pressed; Focus: gained
  float x = 0, y = 0;   // MousePos: window coordinates (-FLT_MAX when the pointer left); Scroll: offsets
  double seconds = 0;   // when it arrived (glfwGetTime), so a double click is timed by its events
};

class InputQueue {
 public:
  void push(const InputEvent& event) { pending_.push_back(event); }
  // The events for one frame, taken from the front in order. It stops before an event that would
  // hide an earlier one of this frame: a second change of the same key or button, a key change
  // after a mouse button changed (or the reverse), a pointer move or a scroll after a button
  // changed (so a click happens where the button went down), a button release after a move (so a
  // drag sees its last position with the button down). The first event always goes, so
  // every frame makes progress.
  std::vector<InputEvent> takeFrame();
  bool empty() const { return pending_.empty(); }
  size_t size() const { return pending_.size(); }

 private:
  std::deque<InputEvent> pending_;
};

}  // namespace dtf::render

#include "render/input_queue.h"

#include <set>

namespace dtf::render {

std::vector<InputEvent> InputQueue::takeFrame() {
  std::vector<InputEvent> frame;
  std::set<int> keysChanged, buttonsChanged;
  bool scrolled = false, moved = false;
  while (!pending_.empty()) {
    const InputEvent& e = pending_.front();
    bool stop = false;
    switch (e.kind) {
      case InputEvent::Kind::Key:
        stop = keysChanged.count(e.code) > 0 || !buttonsChanged.empty();
        if (!stop) keysChanged.insert(e.code);
        break;
      case InputEvent::Kind::MouseButton:
        // A release waits for a frame of its own after a move, so that a drag (a slider's) sees
        // where the pointer went with the button still down.
        stop = buttonsChanged.count(e.code) > 0 || !keysChanged.empty() || scrolled || (moved && !e.down);
        if (!stop) buttonsChanged.insert(e.code);
        break;
      case InputEvent::Kind::MousePos:
        stop = !buttonsChanged.empty();
        if (!stop) moved = true;
        break;
      case InputEvent::Kind::Scroll:
        stop = !buttonsChanged.empty();
        if (!stop) scrolled = true;
        break;
      case InputEvent::Kind::Char:
      case InputEvent::Kind::Focus:
        break;
    }
    if (stop && !frame.empty()) break;
    frame.push_back(e);
    pending_.pop_front();
  }
  return frame;
}

}  // namespace dtf::render

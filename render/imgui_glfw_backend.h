// Dear ImGui's platform side for a GLFW window, written for this project instead of Debian's
// imgui_impl_glfw.cpp (1.86), which polls the key and button state once a frame and so loses a
// key tapped between two frames. Every GLFW key, character, button, pointer and scroll event goes
// into an InputQueue; each frame takes its share (input_queue.h's trickle rules) and sets ImGui's
// io from them, so ImGui::IsKeyPressed fires once for every press at any frame rate. Also display
// size, time step, clipboard and cursor shapes, as the Debian backend did.
#pragma once
#include <vector>

#include "render/input_queue.h"

struct GLFWwindow;
struct GLFWcursor;

namespace dtf::render {

class ImGuiGlfwPlatform {
 public:
  // Needs the ImGui context current; installs the window's input callbacks (one window at a
  // time), chaining to callbacks installed before.
  explicit ImGuiGlfwPlatform(GLFWwindow* window);
  ~ImGuiGlfwPlatform();
  ImGuiGlfwPlatform(const ImGuiGlfwPlatform&) = delete;
  ImGuiGlfwPlatform& operator=(const ImGuiGlfwPlatform&) = delete;

  // Before ImGui::NewFrame: sizes, time step, this frame's events.
  void newFrame();
  // The events fed to ImGui by the last newFrame, in order (for gestures timed by their events,
  // such as a double click at a low frame rate).
  const std::vector<InputEvent>& fedEvents() const { return fed_; }

  void push(const InputEvent& event);  // the callbacks' entry

 private:
  void apply(const InputEvent& event);
  void updateCursorShape();

  GLFWwindow* window_;
  InputQueue queue_;
  std::vector<InputEvent> fed_;
  double time_ = 0;
  GLFWcursor* cursors_[9] = {};
};

}  // namespace dtf::render

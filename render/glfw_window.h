// A desktop window with its OpenGL core context (GLFW 3.3 needs an X display; under test it runs
// in xvfb-run). The scene still renders into an OffscreenRenderer, blitted to the window.
#pragma once
#include <string>
#include <vector>

#include "render/gl_context.h"

struct GLFWwindow;

namespace dtf::render {

class GlfwWindow final : public GlContext {
 public:
  // Throws GlUnavailable when GLFW cannot start (no display) or no 3.3+ core context exists.
  GlfwWindow(int width, int height, const std::string& title);
  ~GlfwWindow() override;

  void makeCurrent() override;
  GlBackend backend() const override { return GlBackend::GlfwWindow; }

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void pollEvents();
  void swapBuffers();
  // Size of the default framebuffer in pixels (differs from the window size on HiDPI screens).
  void framebufferSize(int* width, int* height) const;
  // The paths dropped onto the window (glfwSetDropCallback) since the last call, one list per
  // drop, in the order dropped.
  std::vector<std::vector<std::string>> takeDroppedPaths();
  // The monitor's content scale for this window (1 on a 96 dpi screen, 2 on a typical HiDPI one).
  float contentScale() const { return windowContentScale(window_); }
  static float windowContentScale(GLFWwindow* window);

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace dtf::render

#include "render/glfw_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "render/gl_api.h"

namespace dtf::render {
namespace {

std::string lastGlfwError() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
}

GlProc glfwProc(const char* name) { return glfwGetProcAddress(name); }

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
  if (!glfwInit()) throw GlUnavailable("GLFW: " + lastGlfwError());
  for (int version : {45, 43, 41, 33}) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, version / 10);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, version % 10);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_) break;
  }
  if (!window_) {
    std::string reason = lastGlfwError();
    glfwTerminate();
    throw GlUnavailable("GLFW: no window with an OpenGL 3.3+ core context: " + reason);
  }
  makeCurrent();
  glfwSwapInterval(1);
}

GlfwWindow::~GlfwWindow() {
  forgetGlFunctions(this);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindow::makeCurrent() {
  glfwMakeContextCurrent(window_);
  loadGlFunctions(glfwProc, this);
}

bool GlfwWindow::shouldClose() const { return glfwWindowShouldClose(window_); }
void GlfwWindow::pollEvents() { glfwPollEvents(); }
void GlfwWindow::swapBuffers() { glfwSwapBuffers(window_); }
void GlfwWindow::framebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(window_, width, height);
}

}  // namespace dtf::render

#include "render/glfw_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <map>

#include "render/gl_api.h"

namespace dtf::render {
namespace {

std::string lastGlfwError() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
}

GlProc glfwProc(const char* name) { return glfwGetProcAddress(name); }

// Drops wait here per window until takeDroppedPaths (GLFW calls back from glfwPollEvents, on the
// thread that polls; the window's user pointer is left to the input code).
std::map<GLFWwindow*, std::vector<std::vector<std::string>>>& pendingDrops() {
  static std::map<GLFWwindow*, std::vector<std::vector<std::string>>> drops;
  return drops;
}

void onDrop(GLFWwindow* window, int count, const char** paths) {
  std::vector<std::string> drop;
  for (int i = 0; i < count; ++i)
    if (paths[i]) drop.emplace_back(paths[i]);
  if (!drop.empty()) pendingDrops()[window].push_back(std::move(drop));
}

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
  glfwSetDropCallback(window_, onDrop);
}

GlfwWindow::~GlfwWindow() {
  forgetGlFunctions(this);
  pendingDrops().erase(window_);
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
float GlfwWindow::windowContentScale(GLFWwindow* window) {
  float x = 1.f, y = 1.f;
  glfwGetWindowContentScale(window, &x, &y);
  const float scale = std::max(x, y);
  return scale > 0.f && scale < 16.f ? scale : 1.f;  // a broken monitor report must not blow the UI up
}

void GlfwWindow::framebufferSize(int* width, int* height) const {
  glfwGetFramebufferSize(window_, width, height);
}
std::vector<std::vector<std::string>> GlfwWindow::takeDroppedPaths() {
  auto it = pendingDrops().find(window_);
  if (it == pendingDrops().end()) return {};
  std::vector<std::vector<std::string>> drops = std::move(it->second);
  pendingDrops().erase(it);
  return drops;
}

}  // namespace dtf::render

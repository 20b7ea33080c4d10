// Dear ImGui drawn by its OpenGL3 renderer backend into the bound framebuffer: a window's (the
// GLFW platform backend feeds input and sizes) or, headless, an OffscreenRenderer's colour target
// with no platform backend at all (the caller gives display size and time step), so the viewer
// can make screenshots without a display.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/input_queue.h"

struct GLFWwindow;
struct ImGuiContext;

namespace dtf::render {

class ImGuiGlfwPlatform;

class ImGuiLayer {
 public:
  // window: null for headless. Needs the GL context current. iniPath: where ImGui keeps its
  // window layout; empty keeps none (deterministic pictures).
  explicit ImGuiLayer(GLFWwindow* window = nullptr, const std::string& iniPath = "");
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Starts a frame. Headless: the display is width x height pixels and deltaSeconds passed since
  // the last frame; with a window both come from GLFW and the arguments are ignored.
  void newFrame(int width, int height, float deltaSeconds);
  // ImGui::Render(), then draws into the framebuffer bound now (for an OffscreenRenderer, call its
  // bindColorOnly() first).
  void render();
  // The window's input events the last newFrame gave ImGui (empty headless): see input_queue.h.
  const std::vector<InputEvent>& fedEvents() const;

  // High-DPI: the UI's scale (font size and style sizes). 0, the default, follows the window's
  // content scale (glfwGetWindowContentScale; headless 1); a positive value forces it (--ui-scale).
  // The font atlas is rebuilt at the scaled size (crisp text, not a stretched 13 px font) at the
  // next newFrame whenever the scale changes, e.g. when the window moves to another monitor.
  void setUiScale(float scale) { forcedScale_ = scale; }
  float uiScale() const { return appliedScale_; }
  static constexpr float kBaseFontPixels = 13.f;  // ImGui's default font at scale 1

 private:
  GLFWwindow* window_;
  std::unique_ptr<ImGuiGlfwPlatform> platform_;
  std::string iniPath_;
  void applyUiScale();
  float forcedScale_ = 0.f, appliedScale_ = 1.f;
  ImGuiContext* context_ = nullptr;
};

}  // namespace dtf::render

// Dear ImGui drawn by its OpenGL3 renderer backend into the bound framebuffer: a window's (the
// GLFW platform backend feeds input and sizes) or, headless, an OffscreenRenderer's colour target
// with no platform backend at all (the caller gives display size and time step), so the viewer
// can make screenshots without a display.
#pragma once
#include <string>

struct GLFWwindow;
struct ImGuiContext;

namespace dtf::render {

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

 private:
  GLFWwindow* window_;
  std::string iniPath_;
  ImGuiContext* context_ = nullptr;
};

}  // namespace dtf::render

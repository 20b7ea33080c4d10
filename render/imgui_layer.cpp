#include "render/imgui_layer.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <stdexcept>

namespace dtf::render {

ImGuiLayer::ImGuiLayer(GLFWwindow* window, const std::string& iniPath) : window_(window), iniPath_(iniPath) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = iniPath_.empty() ? nullptr : iniPath_.c_str();
  ImGui::StyleColorsDark();
  if (window_ && !ImGui_ImplGlfw_InitForOpenGL(window_, true)) {
    ImGui::DestroyContext(context_);
    throw std::runtime_error("ImGui: GLFW backend failed to start");
  }
  if (!ImGui_ImplOpenGL3_Init("#version 410 core")) {
    if (window_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(context_);
    throw std::runtime_error("ImGui: OpenGL3 backend failed to start");
  }
}

ImGuiLayer::~ImGuiLayer() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  if (window_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(context_);
}

void ImGuiLayer::newFrame(int width, int height, float deltaSeconds) {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_NewFrame();
  if (window_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DisplayFramebufferScale = ImVec2(1.f, 1.f);
    io.DeltaTime = deltaSeconds > 0.f ? deltaSeconds : 1.f / 60.f;  // ImGui asserts on 0
  }
  ImGui::NewFrame();
}

void ImGuiLayer::render() {
  ImGui::SetCurrentContext(context_);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace dtf::render

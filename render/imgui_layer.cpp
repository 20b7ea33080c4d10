#include "render/imgui_layer.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cmath>
#include <stdexcept>

#include "render/glfw_window.h"
#include "render/imgui_glfw_backend.h"

namespace dtf::render {

ImGuiLayer::ImGuiLayer(GLFWwindow* window, const std::string& iniPath) : window_(window), iniPath_(iniPath) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = iniPath_.empty() ? nullptr : iniPath_.c_str();
  ImGui::StyleColorsDark();
  if (window_) platform_ = std::make_unique<ImGuiGlfwPlatform>(window_);
  if (!ImGui_ImplOpenGL3_Init("#version 410 core")) {
    platform_.reset();
    ImGui::DestroyContext(context_);
    throw std::runtime_error("ImGui: OpenGL3 backend failed to start");
  }
}

ImGuiLayer::~ImGuiLayer() {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_Shutdown();
  platform_.reset();
  ImGui::DestroyContext(context_);
}

void ImGuiLayer::newFrame(int width, int height, float deltaSeconds) {
  ImGui::SetCurrentContext(context_);
  ImGui_ImplOpenGL3_NewFrame();
  applyUiScale();
  if (platform_) {
    platform_->newFrame();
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

void ImGuiLayer::applyUiScale() {
  const float wanted = forcedScale_ > 0.f ? forcedScale_ : (window_ ? GlfwWindow::windowContentScale(window_) : 1.f);
  if (wanted == appliedScale_) return;
  appliedScale_ = wanted;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = std::round(kBaseFontPixels * wanted);
  io.Fonts->AddFontDefault(&font);
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  // From the unscaled style each time, so that scaling twice does not compound.
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(wanted);
  ImGui::GetStyle() = style;
}

const std::vector<InputEvent>& ImGuiLayer::fedEvents() const {
  static const std::vector<InputEvent> none;
  return platform_ ? platform_->fedEvents() : none;
}

}  // namespace dtf::render

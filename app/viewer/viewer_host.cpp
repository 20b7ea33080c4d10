#include "app/viewer/viewer_host.h"

#include <filesystem>

#include "render/glfw_window.h"

namespace dtf::viewer {
namespace {

class WindowHost final : public ViewerHost {
 public:
  WindowHost(int width, int height, const std::string& iniPath)
      : window_(width, height, "dtf-viewer"), renderer_(width, height), imgui_(window_.handle(), iniPath) {}
  ~WindowHost() override { window_.makeCurrent(); }

  bool beginFrame(float deltaSeconds) override {
    window_.pollEvents();
    if (window_.shouldClose()) return false;
    window_.makeCurrent();
    int w = 0, h = 0;
    window_.framebufferSize(&w, &h);
    if (w > 0 && h > 0) renderer_.resize(w, h);  // minimised windows report 0x0
    imgui_.newFrame(w, h, deltaSeconds);
    return true;
  }

  void endFrame() override {
    renderer_.bindColorOnly();
    imgui_.render();
    int w = 0, h = 0;
    window_.framebufferSize(&w, &h);
    renderer_.blitColorTo(0, w, h);
    window_.swapBuffers();
  }

  render::OffscreenRenderer& renderer() override { return renderer_; }
  render::ImGuiLayer& imgui() override { return imgui_; }
  const render::GlContext& context() const override { return window_; }
  const std::vector<render::InputEvent>& inputEvents() const override { return imgui_.fedEvents(); }
  std::vector<std::vector<std::string>> takeDroppedPaths() override { return window_.takeDroppedPaths(); }

 private:
  // Order matters: members are destroyed bottom-up while the window's context is still alive.
  render::GlfwWindow window_;
  render::OffscreenRenderer renderer_;
  render::ImGuiLayer imgui_;
};

class HeadlessHost final : public ViewerHost {
 public:
  HeadlessHost(int width, int height)
      : context_(render::createOffscreenContext()), renderer_(width, height), imgui_() {}

  bool beginFrame(float deltaSeconds) override {
    context_->makeCurrent();
    imgui_.newFrame(renderer_.width(), renderer_.height(), deltaSeconds);
    return true;
  }

  void endFrame() override {
    renderer_.bindColorOnly();
    imgui_.render();
  }

  render::OffscreenRenderer& renderer() override { return renderer_; }
  render::ImGuiLayer& imgui() override { return imgui_; }
  const render::GlContext& context() const override { return *context_; }
  const std::vector<render::InputEvent>& inputEvents() const override { return imgui_.fedEvents(); }

 private:
  std::unique_ptr<render::GlContext> context_;
  render::OffscreenRenderer renderer_;
  render::ImGuiLayer imgui_;
};

}  // namespace

std::unique_ptr<ViewerHost> makeWindowHost(int width, int height, const std::string& iniPath) {
  if (!iniPath.empty()) {
    std::error_code ec;  // no folder: ImGui silently keeps no layout
    std::filesystem::create_directories(std::filesystem::path(iniPath).parent_path(), ec);
  }
  return std::make_unique<WindowHost>(width, height, iniPath);
}
std::unique_ptr<ViewerHost> makeHeadlessHost(int width, int height) {
  return std::make_unique<HeadlessHost>(width, height);
}

}  // namespace dtf::viewer

#include "app/viewer/viewer_app.h"

#include <imgui.h>

#include <chrono>
#include <iostream>

#include "app/viewer/scene_view.h"
#include "app/viewer/shortcuts.h"
#include "app/viewer/viewer_host.h"
#include "render/pinhole_projection.h"
#include "render/png_file.h"

namespace dtf::viewer {

ViewerApp::ViewerApp(ViewerOptions options) : options_(std::move(options)) {
  state_.framePrefix = options_.framePrefix;
  if (!state_.framePrefix.empty()) state_.status = "Frame loading arrives with the io library (issue 8).";
}

void ViewerApp::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Scene", nullptr, &sceneOpen_);
    ImGui::MenuItem("Frame", nullptr, &frameOpen_);
    ImGui::MenuItem("Help", "F1", &helpOpen_);
    ImGui::Separator();
    if (ImGui::MenuItem("Reset view", "R")) resetView(state_);
    if (ImGui::MenuItem("Sensor view", "C")) snapToSensor(state_);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Esc")) quit_ = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

bool ViewerApp::frame(ViewerHost& host, SceneView& scene, float deltaSeconds) {
  if (!host.beginFrame(deltaSeconds)) return false;
  // User UI first: it may change what the panels and the scene show.
  drawMenuBar();
  if (handleShortcuts(state_, &helpOpen_)) quit_ = true;
  // Panels.
  if (sceneOpen_) scenePanel_.draw(state_, &sceneOpen_);
  if (frameOpen_) framePanel_.draw(state_, &frameOpen_);
  if (helpOpen_) helpPanel_.draw(state_, &helpOpen_);
  // Scene.
  render::OffscreenRenderer& renderer = host.renderer();
  scene.handleInput(state_, static_cast<float>(render::intrinsicsForFov(renderer.width(), renderer.height(),
                                                                        SceneView::kVerticalFovDegrees).fy));
  scene.draw(renderer, state_);
  // ImGui::Render over the scene, then show.
  host.endFrame();
  ++state_.frameNumber;
  state_.frameSeconds = deltaSeconds;
  return !quit_;
}

int ViewerApp::run() {
  std::unique_ptr<ViewerHost> host;
  if (!options_.headless) {
    try {
      host = makeWindowHost(options_.width, options_.height);
    } catch (const render::GlUnavailable& e) {
      std::cerr << "dtf-viewer: no window (" << e.what() << "); rendering headless\n";
      options_.headless = true;
      if (options_.screenshotPath.empty()) options_.screenshotPath = "dtf-viewer.png";
    }
  }
  if (!host) host = makeHeadlessHost(options_.width, options_.height);
  std::cout << "dtf-viewer: " << (options_.headless ? "headless" : "window") << ", OpenGL "
            << host->context().description() << "\n";
  // Headless with no frame count: enough frames for ImGui to lay its windows out.
  const long frames = options_.frames > 0 ? options_.frames : (options_.headless ? 3 : 0);

  SceneView scene;
  auto last = std::chrono::steady_clock::now();
  // Headless frames advance a fixed 1/60 s, so pictures do not depend on timing.
  float delta = 1.f / 60.f;
  while (frames == 0 || state_.frameNumber < frames) {
    if (!frame(*host, scene, delta)) break;
    auto now = std::chrono::steady_clock::now();
    if (!options_.headless) delta = std::chrono::duration<float>(now - last).count();
    last = now;
  }
  if (!options_.screenshotPath.empty()) {
    render::writePng(options_.screenshotPath, host->renderer().readColor());
    std::cout << "dtf-viewer: wrote " << options_.screenshotPath << "\n";
  }
  return 0;
}

}  // namespace dtf::viewer

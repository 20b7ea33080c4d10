#include "app/viewer/viewer_app.h"

#include <imgui.h>

#include <chrono>
#include <iostream>

#include "app/viewer/frame_actions.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shortcuts.h"
#include "app/viewer/viewer_host.h"
#include "render/pinhole_projection.h"
#include "render/png_file.h"

namespace dtf::viewer {

ViewerApp::ViewerApp(ViewerOptions options, bool persistSettings) : options_(std::move(options)) {
  state_.persistSettings = persistSettings;
  if (persistSettings && !settingsFolder().empty()) state_.settings = loadSettings(settingsFolder() / "settings.json");
  if (!options_.framePrefix.empty()) {
    openInput(state_, options_.framePrefix);
  } else if (!options_.noDemo) {
    const std::filesystem::path demo = findDemoFolder();
    if (!demo.empty())
      openInput(state_, demo.string());
    else
      state_.status = "No bundled demo (assets/demo) found: open a frame or a folder.";
  }
  selectObject(state_, options_.select);
  if (options_.imageMode == "depth") state_.imageMode = ImageMode::Depth;
  if (!options_.panels.empty()) {
    auto wanted = [&](const char* name) {
      for (const std::string& p : options_.panels)
        if (p == name) return true;
      return false;
    };
    sceneOpen_ = wanted("scene");
    frameOpen_ = wanted("frame");
    imageOpen_ = wanted("image");
    objectsOpen_ = wanted("objects");
    helpOpen_ = wanted("help");
  }
}

void ViewerApp::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Previous frame", "PageUp")) stepFrame(state_, -1);
    if (ImGui::MenuItem("Next frame", "PageDown")) stepFrame(state_, +1);
    if (ImGui::BeginMenu("Recent", !state_.settings.recent.empty())) {
      for (const std::string& r : std::vector<std::string>(state_.settings.recent))
        if (ImGui::MenuItem(r.c_str())) openInput(state_, r);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Esc")) quit_ = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Scene", nullptr, &sceneOpen_);
    ImGui::MenuItem("Frame", nullptr, &frameOpen_);
    ImGui::MenuItem("Image", nullptr, &imageOpen_);
    ImGui::MenuItem("Objects", nullptr, &objectsOpen_);
    ImGui::MenuItem("Help", "F1", &helpOpen_);
    ImGui::Separator();
    if (ImGui::MenuItem("Reset view", "R")) resetView(state_);
    if (ImGui::MenuItem("Sensor view", "C")) snapToSensor(state_);
    ImGui::EndMenu();
  }
  if (!state_.framePrefix.empty()) {
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(state_.framePrefix.c_str()).x - 20);
    ImGui::TextDisabled("%s", state_.framePrefix.c_str());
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
  if (imageOpen_) imagePanel_.draw(state_, scene, &imageOpen_);
  if (objectsOpen_) objectsPanel_.draw(state_, &objectsOpen_);
  if (helpOpen_) helpPanel_.draw(state_, &helpOpen_);
  drawErrorPopup(state_);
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
      host = makeWindowHost(options_.width, options_.height,
                            settingsFolder().empty() ? "" : (settingsFolder() / "imgui.ini").string());
    } catch (const render::GlUnavailable& e) {
      std::cerr << "dtf-viewer: no window (" << e.what() << "); rendering headless\n";
      options_.headless = true;
      if (options_.screenshotPath.empty()) options_.screenshotPath = "dtf-viewer.png";
    }
  }
  if (!host) host = makeHeadlessHost(options_.width, options_.height);
  std::cout << "dtf-viewer: " << (options_.headless ? "headless" : "window") << ", OpenGL "
            << host->context().description() << "\n";
  if (!state_.error.empty()) std::cerr << "dtf-viewer: " << state_.error << "\n";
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

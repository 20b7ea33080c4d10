#include "app/viewer/screenshot.h"

#include <imgui.h>

#include <algorithm>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "app/viewer/scene_view.h"
#include "app/viewer/viewer_state.h"
#include "core/io/image_file.h"
#include "render/offscreen_renderer.h"

namespace dtf::viewer {
namespace {

// Premultiplied BGRA (what the colour target holds on a transparent background) to straight
// alpha, which PNG stores; fully transparent pixels stay (0, 0, 0, 0).
cv::Mat unpremultiply(const cv::Mat& bgra) {
  cv::Mat out = bgra.clone();
  for (int y = 0; y < out.rows; ++y) {
    cv::Vec4b* row = out.ptr<cv::Vec4b>(y);
    for (int x = 0; x < out.cols; ++x) {
      const int a = row[x][3];
      if (a == 0 || a == 255) continue;
      for (int c = 0; c < 3; ++c) row[x][c] = static_cast<uchar>(std::min(255, (row[x][c] * 255 + a / 2) / a));
    }
  }
  return out;
}

}  // namespace

ScreenshotScope screenshotScopeFromName(const std::string& name) {
  if (name == "full") return ScreenshotScope::Full;
  if (name == "view") return ScreenshotScope::View;
  throw std::invalid_argument("--screenshot-scope '" + name + "': expected full (with the panels) or view (the 3D view alone)");
}

ScreenshotCapture::ScreenshotCapture(const ViewerState& state, render::OffscreenRenderer& renderer)
    : renderer_(renderer), settings_(state.screenshot), active_(!state.screenshotRequest.empty()) {
  if (active_ && settings_.transparent) renderer_.setTransparentBackground(true);
}

ScreenshotCapture::~ScreenshotCapture() { renderer_.setTransparentBackground(false); }

void ScreenshotCapture::afterScene(SceneView& scene, const ViewerState& state) {
  if (!active_) return;
  const int n = settings_.supersample;
  if (n == 2 || n == 4) {
    // Its own targets, made for this one picture: at 4x a 1280x800 window is 20 megapixels.
    render::OffscreenRenderer big(n * renderer_.width(), n * renderer_.height());
    big.setTransparentBackground(settings_.transparent);
    big.setPixelScale(static_cast<float>(n));
    scene.draw(big, state);
    std::unique_ptr<render::OffscreenRenderer> scratch;
    if (n == 4) scratch = std::make_unique<render::OffscreenRenderer>(2 * renderer_.width(), 2 * renderer_.height());
    big.downsampleColorInto(renderer_, scratch.get());
  }
  if (settings_.scope == ScreenshotScope::View) view_ = renderer_.readColorAlpha();
}

cv::Mat ScreenshotCapture::picture() {
  cv::Mat bgra = settings_.scope == ScreenshotScope::View ? view_ : renderer_.readColorAlpha();
  if (settings_.transparent) return unpremultiply(bgra);
  cv::Mat bgr;
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

void ScreenshotCapture::save(ViewerState& state) {
  if (!active_) return;
  const std::string path = state.screenshotRequest;
  state.screenshotRequest.clear();
  try {
    writePngAtomically(path, picture());
    state.status = "saved " + path;
  } catch (const std::exception& e) {
    state.error = e.what();
  }
}

void drawScreenshotMenu(ViewerState& state, const std::string& path) {
  if (!ImGui::BeginMenu("Screenshot")) return;
  if (ImGui::MenuItem("Save screenshot", "F12")) state.screenshotRequest = path;
  ImGui::Separator();
  ScreenshotSettings& s = state.screenshot;
  if (ImGui::MenuItem("Whole window", nullptr, s.scope == ScreenshotScope::Full)) s.scope = ScreenshotScope::Full;
  if (ImGui::MenuItem("3D view only (no panels)", nullptr, s.scope == ScreenshotScope::View)) s.scope = ScreenshotScope::View;
  ImGui::Separator();
  ImGui::MenuItem("Transparent background", nullptr, &s.transparent);
  ImGui::Separator();
  for (int n : {1, 2, 4}) {
    const std::string label = n == 1 ? "No supersampling" : "Supersample " + std::to_string(n) + "x";
    if (ImGui::MenuItem(label.c_str(), nullptr, s.supersample == n)) s.supersample = n;
  }
  ImGui::EndMenu();
}

}  // namespace dtf::viewer

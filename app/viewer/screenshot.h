// Screenshots: of the whole window or of the 3D view alone (without the panels), on a transparent
// background (PNG with alpha, 0 where nothing is drawn), supersampled (the 3D view drawn at 2x or
// 4x the size and box-filtered down). F12, the Export panel's button and the Screenshot menu ask
// for one (ViewerState::screenshotRequest) with ViewerState::screenshot's settings; headless, the
// last frame is taken the same way (--screenshot with --screenshot-scope, --transparent,
// --supersample).
#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace dtf::render {
class OffscreenRenderer;
}

namespace dtf::viewer {

struct ViewerState;
class SceneView;

enum class ScreenshotScope { Full, View };

struct ScreenshotSettings {
  ScreenshotScope scope = ScreenshotScope::Full;
  bool transparent = false;
  int supersample = 1;  // 1, 2 or 4
};

// "full" / "view" (the command line's words) and back; throws std::invalid_argument otherwise.
ScreenshotScope screenshotScopeFromName(const std::string& name);

// One screenshot taken during one frame, in the frame's order (viewer_app.h):
//   ScreenshotCapture shot(state, renderer);  // before the scene draws: inactive without a request
//   scene.draw(renderer, state); shot.afterScene(scene, state);
//   host.endFrame(); shot.save(state);         // after the panels
class ScreenshotCapture {
 public:
  ScreenshotCapture(const ViewerState& state, render::OffscreenRenderer& renderer);
  ~ScreenshotCapture();  // the renderer's background is opaque again
  ScreenshotCapture(const ScreenshotCapture&) = delete;
  ScreenshotCapture& operator=(const ScreenshotCapture&) = delete;

  bool active() const { return active_; }
  // Supersampled: draws the 3D view again at N times the size and averages it down into the
  // renderer's colour target (the panels then draw over it); scope View keeps the picture now.
  void afterScene(SceneView& scene, const ViewerState& state);
  // The picture as asked: BGR, or BGRA (straight alpha) when transparent.
  cv::Mat picture();
  // Writes the picture to state.screenshotRequest and clears the request; the status line says
  // where, a failure goes to state.error.
  void save(ViewerState& state);

 private:
  render::OffscreenRenderer& renderer_;
  ScreenshotSettings settings_;
  bool active_ = false;
  cv::Mat view_;  // scope View: the 3D view before the panels (premultiplied BGRA)
};

// The Screenshot menu: save (F12), and the settings: scope, transparent, supersample.
void drawScreenshotMenu(ViewerState& state, const std::string& path);

}  // namespace dtf::viewer

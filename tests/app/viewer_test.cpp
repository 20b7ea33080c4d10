// The viewer's frame loop stepped headless (the same loop as with a window), its UI logic, and a
// golden picture of the empty 3D view with its panels.
#include <gtest/gtest.h>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shortcuts.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"

namespace dtf::viewer {
namespace {

TEST(ViewerOptions, ParsesSizesAndRejectsNonsense) {
  int w = 0, h = 0;
  parseSize("640x400", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 400);
  for (const char* bad : {"640", "640x", "x400", "640x400x2", "640by400", "8x8", "-640x400"})
    EXPECT_THROW(parseSize(bad, &w, &h), std::invalid_argument) << bad;
}

TEST(ViewerState, ResetAndSensorViewSetTheCamera) {
  ViewerState state;
  state.camera.rotate(100.f, 50.f);
  state.camera.zoom(3.f);
  resetView(state);
  EXPECT_TRUE(state.camera.worldToCamera().isApprox(ViewerState::defaultCamera().worldToCamera()));
  snapToSensor(state);
  EXPECT_TRUE(state.camera.worldToCamera().isApprox(Eigen::Matrix4f::Identity(), 1e-6f));
}

TEST(ViewerApp, HeadlessFramesLookRight) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(520, 340);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;  // the empty viewer, whatever assets/demo holds
  ViewerApp app(options);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  EXPECT_EQ(app.state().frameNumber, 3);
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_empty");
}

}  // namespace
}  // namespace dtf::viewer

// Camera views as JSON (ctrl-C / ctrl-V, --camera, named views in the settings file), the UI
// scale (--ui-scale, high-DPI screens) and the screenshot options (scope, transparency,
// supersampling), stepped headless.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "app/viewer/camera_json.h"
#include "app/viewer/camera_views.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"
#include "app/viewer/viewer_settings.h"
#include "core/common/error.h"
#include "fixed_tmp_path.h"

namespace dtf::viewer {
namespace {
namespace fs = std::filesystem;

const std::string kDemoFrame = (fs::path(DTF_SOURCE_DIR) / "assets/demo/clean/0000").string();

fs::path tempFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dtf_camera_json_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string errorOf(const std::string& text) {
  try {
    parseCameraJson(text, "here");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void expectSameCamera(const render::OrbitCamera& a, const render::OrbitCamera& b) {
  EXPECT_TRUE(a.target.isApprox(b.target, 1e-5f)) << a.target.transpose() << " vs " << b.target.transpose();
  EXPECT_NEAR(a.distance, b.distance, 1e-5f);
  EXPECT_NEAR(a.yawRadians, b.yawRadians, 1e-5f);
  EXPECT_NEAR(a.pitchRadians, b.pitchRadians, 1e-5f);
}

TEST(CameraJson, RoundTripsBothViews) {
  CameraView v;
  v.view = ViewMode::Shape;
  v.camera.target = {0.125f, -0.3f, 1.75f};
  v.camera.distance = 2.345f;
  v.camera.yawRadians = -0.61f;
  v.camera.pitchRadians = 0.44f;
  const std::string json = cameraToJson(v);
  EXPECT_NE(json.find("\"view\":\"shape\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"fov_deg\":50"), std::string::npos) << json;
  EXPECT_EQ(json.find('\n'), std::string::npos) << "one line: " << json;
  const CameraView back = parseCameraJson(json, "test");
  EXPECT_EQ(back.view, ViewMode::Shape);
  expectSameCamera(back.camera, v.camera);
  // Degrees, not radians, in the text; "view" and "fov_deg" may be left out.
  const CameraView typed = parseCameraJson(R"({"target":[0,0,1],"distance":2,"yaw_deg":90,"pitch_deg":-30})", "t");
  EXPECT_EQ(typed.view, ViewMode::Scene);
  EXPECT_NEAR(typed.camera.yawRadians, 1.5707963f, 1e-6f);
  EXPECT_NEAR(typed.camera.pitchRadians, -0.5235988f, 1e-6f);
}

TEST(CameraJson, BadTextSaysWhatIsWrong) {
  const std::string good = R"("target":[0,0,1],"distance":2,"yaw_deg":10,"pitch_deg":20)";
  EXPECT_NE(errorOf("{\"target\":").find("here: camera JSON: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf("[1,2,3]").find("expected an object"), std::string::npos);
  EXPECT_NE(errorOf("{" + good + ",\"zoom\":3}").find("unknown key \"zoom\""), std::string::npos);
  EXPECT_NE(errorOf(R"({"target":[0,0,1],"yaw_deg":10,"pitch_deg":20})").find("missing \"distance\""), std::string::npos);
  EXPECT_NE(errorOf(R"({"target":[0,0],"distance":2,"yaw_deg":10,"pitch_deg":20})").find("\"target\" must be [x, y, z]"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"target":[0,"a",1],"distance":2,"yaw_deg":10,"pitch_deg":20})").find("\"y\" must be a number"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"target":[0,0,1],"distance":0,"yaw_deg":10,"pitch_deg":20})").find("\"distance\" must be at least"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"target":[0,0,1],"distance":2,"yaw_deg":10,"pitch_deg":95})").find("\"pitch_deg\" must be within"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"target":[0,0,1],"distance":2,"yaw_deg":1e300,"pitch_deg":5})").find("finite"), std::string::npos);
  EXPECT_NE(errorOf("{" + good + ",\"fov_deg\":30}").find("fixed 50 degree"), std::string::npos);
  EXPECT_NE(errorOf("{" + good + ",\"view\":\"top\"}").find("\"view\" must be \"scene\" or \"shape\""), std::string::npos);
}

TEST(CameraJson, ArgumentIsAFileOrInlineJson) {
  const fs::path dir = tempFolder("argument");
  const fs::path file = dir / "view.json";
  std::ofstream(file) << R"({"view":"scene","target":[0.1,0.2,0.9],"distance":1.5,"yaw_deg":30,"pitch_deg":10})" << "\n";
  EXPECT_NEAR(readCameraArgument(file.string()).camera.distance, 1.5f, 1e-6f);
  EXPECT_NEAR(readCameraArgument(R"(  {"target":[0,0,1],"distance":3,"yaw_deg":0,"pitch_deg":0})").camera.distance, 3.f, 1e-6f);
  try {
    readCameraArgument((dir / "missing.json").string());
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad.json") << "{\"distance\": 2}\n";
  try {
    readCameraArgument((dir / "bad.json").string());
    ADD_FAILURE() << "a camera without a target was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: camera JSON: missing \"target\""), std::string::npos) << e.what();
  }
}

TEST(CameraViews, NamedViewsSurviveTheSettingsFileAndOldFilesStillLoad) {
  const fs::path dir = tempFolder("settings");
  ViewerState state;
  state.camera.yawRadians = 0.3f;
  ASSERT_TRUE(saveNamedView(state, "front"));
  state.camera.yawRadians = -1.2f;
  ASSERT_TRUE(saveNamedView(state, "side"));
  state.camera.yawRadians = 0.9f;
  ASSERT_TRUE(saveNamedView(state, "front"));  // replaces, keeps its place
  EXPECT_FALSE(saveNamedView(state, "  "));
  ASSERT_EQ(state.settings.views.size(), 2u);
  state.settings.addRecent("/data/scene/0000");
  saveSettings(dir / "settings.json", state.settings);

  ViewerState again;
  again.settings = loadSettings(dir / "settings.json");
  ASSERT_EQ(again.settings.views.size(), 2u);
  EXPECT_EQ(again.settings.views[0].name, "front");
  EXPECT_EQ(again.settings.recent, std::vector<std::string>{"/data/scene/0000"});
  ASSERT_TRUE(restoreNamedView(again, "side"));
  EXPECT_NEAR(again.camera.yawRadians, -1.2f, 1e-5f);
  ASSERT_TRUE(restoreNamedView(again, "front"));
  EXPECT_NEAR(again.camera.yawRadians, 0.9f, 1e-5f);
  EXPECT_FALSE(restoreNamedView(again, "top"));
  ASSERT_TRUE(deleteNamedView(again, "front"));
  EXPECT_EQ(again.settings.views.size(), 1u);

  // A file from before named views; and one whose views are partly broken.
  std::ofstream(dir / "old.json") << R"({"recent": ["/a/0000", "/b"]})";
  EXPECT_EQ(loadSettings(dir / "old.json").recent.size(), 2u);
  EXPECT_TRUE(loadSettings(dir / "old.json").views.empty());
  std::ofstream(dir / "broken.json") << R"({"recent": [], "views": [{"name": "ok", "camera": {"distance": 1}}, {"name": 3}, "x"]})";
  EXPECT_EQ(loadSettings(dir / "broken.json").views.size(), 1u);
}

// Ctrl+C / Ctrl+V through the frame loop and ImGui's clipboard; bad text changes nothing.
TEST(CameraViews, CtrlCThenCtrlVRestoresTheCamera) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(320, 240);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;
  ViewerApp app(options);
  ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  ImGuiIO& io = ImGui::GetIO();
  auto chord = [&](int key) {
    io.KeyCtrl = true;
    io.KeysDown[key] = true;
    ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  };
  app.state().camera.yawRadians = 0.25f;
  app.state().camera.distance = 1.8f;
  const render::OrbitCamera copied = app.state().camera;
  chord('C');
  const std::string clipboard = ImGui::GetClipboardText() ? ImGui::GetClipboardText() : "";
  EXPECT_EQ(clipboard, cameraToJson(activeCamera(app.state())));
  expectSameCamera(app.state().camera, copied);  // Ctrl+C is not C (the sensor's view)
  app.state().camera.rotate(120.f, -40.f);
  app.state().camera.zoom(2.f);
  const ImageMode mode = app.state().imageMode;
  chord('V');
  expectSameCamera(app.state().camera, copied);
  EXPECT_EQ(app.state().imageMode, mode);  // Ctrl+V is not V (colour / depth)
  EXPECT_EQ(app.state().status, "camera pasted");

  ImGui::SetClipboardText("not a camera");
  app.state().camera.zoom(1.f);
  const render::OrbitCamera moved = app.state().camera;
  chord('V');
  expectSameCamera(app.state().camera, moved);
  EXPECT_NE(app.state().status.find("camera not pasted: clipboard: camera JSON: not valid JSON"), std::string::npos)
      << app.state().status;
  EXPECT_TRUE(app.state().error.empty()) << app.state().error;
}

TEST(CameraViews, CameraOptionSetsTheStartView) {
  DTF_REQUIRE_GL();
  ViewerOptions options;
  options.noDemo = true;
  options.camera = R"({"view":"shape","target":[0,0,0],"distance":3.5,"yaw_deg":-60,"pitch_deg":15})";
  ViewerApp app(options);
  EXPECT_EQ(app.state().viewMode, ViewMode::Shape);
  EXPECT_NEAR(app.state().shapeCamera.distance, 3.5f, 1e-6f);
  options.camera = R"({"distance":-1})";
  EXPECT_NE(ViewerApp(options).state().error.find("--camera: camera JSON"), std::string::npos);
}

// The 3D view alone (no panels) of the demo frame, as a screenshot with `settings`.
cv::Mat viewScreenshot(const std::string& name, ScreenshotSettings settings, int width = 320, int height = 240) {
  auto host = makeHeadlessHost(width, height);
  SceneView scene;
  ViewerOptions options;
  options.framePrefix = kDemoFrame;
  ViewerApp app(options);
  EXPECT_TRUE(app.state().error.empty()) << app.state().error;
  app.state().showPoints = false;  // 300k points of noise would make each baseline a megabyte
  app.state().camera.target = {0.f, 0.05f, 0.85f};
  app.state().camera.distance = 0.9f;
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  const fs::path file = tempFolder(name) / (name + ".png");
  app.state().screenshot = settings;
  app.state().screenshotRequest = file.string();
  EXPECT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  EXPECT_TRUE(app.state().screenshotRequest.empty());
  EXPECT_EQ(app.state().status, "saved " + file.string());
  return cv::imread(file.string(), cv::IMREAD_UNCHANGED);
}

TEST(Screenshot, TransparentViewHasAlphaZeroWhereNothingIsDrawn) {
  DTF_REQUIRE_GL();
  const cv::Mat picture = viewScreenshot("transparent", {ScreenshotScope::View, true, 1});
  ASSERT_EQ(picture.type(), CV_8UC4);
  std::vector<cv::Mat> channels;
  cv::split(picture, channels);
  const cv::Mat& alpha = channels[3];
  // Only 0 and 255: every layer is opaque and there are no panels in the picture.
  EXPECT_EQ(cv::countNonZero(alpha == 0) + cv::countNonZero(alpha == 255), static_cast<int>(alpha.total()));
  EXPECT_EQ(alpha.at<uchar>(0, 0), 0);  // a corner above the grid: nothing there
  const double covered = cv::countNonZero(alpha) / static_cast<double>(alpha.total());
  EXPECT_GT(covered, 0.1);
  EXPECT_LT(covered, 0.9);
  cv::Mat bgr, alpha3;
  cv::cvtColor(picture, bgr, cv::COLOR_BGRA2BGR);
  cv::cvtColor(alpha, alpha3, cv::COLOR_GRAY2BGR);
  render::test::expectMatchesGolden(bgr, "viewer_transparent_view");
  render::test::expectMatchesGolden(alpha3, "viewer_transparent_view_alpha");
}

TEST(Screenshot, SupersampledViewIsBoxFilteredDown) {
  DTF_REQUIRE_GL();
  const cv::Mat plain = viewScreenshot("plain", {ScreenshotScope::View, false, 1});
  const cv::Mat twice = viewScreenshot("supersample2", {ScreenshotScope::View, false, 2});
  const cv::Mat four = viewScreenshot("supersample4", {ScreenshotScope::View, false, 4});
  ASSERT_EQ(plain.type(), CV_8UC3);
  ASSERT_EQ(twice.size(), plain.size());
  ASSERT_EQ(four.size(), plain.size());
  // The same picture, smoother: the mean moves little, the edges differ.
  cv::Mat diff;
  cv::absdiff(plain, twice, diff);
  EXPECT_LT(cv::mean(diff.reshape(1))[0], 6.0);
  EXPECT_GT(cv::countNonZero(diff.reshape(1)), 500);
  cv::absdiff(twice, four, diff);
  EXPECT_LT(cv::mean(diff.reshape(1))[0], 3.0);
  render::test::expectMatchesGolden(twice, "viewer_supersample2_view");
  render::test::expectMatchesGolden(four, "viewer_supersample4_view");
}

TEST(Screenshot, TransparentSupersampledEdgesAreNotDarkened) {
  DTF_REQUIRE_GL();
  const cv::Mat picture = viewScreenshot("transparent4", {ScreenshotScope::View, true, 4});
  ASSERT_EQ(picture.type(), CV_8UC4);
  std::vector<cv::Mat> channels;
  cv::split(picture, channels);
  // Partly covered pixels exist (averaged edges), and their colour is straight, not faded to black.
  const cv::Mat partial = (channels[3] > 0) & (channels[3] < 255);
  ASSERT_GT(cv::countNonZero(partial), 100);
  const cv::Mat opaque = channels[3] == 255;
  const cv::Mat gray = [&] {
    cv::Mat g, bgr;
    cv::cvtColor(picture, bgr, cv::COLOR_BGRA2BGR);
    cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    return g;
  }();
  EXPECT_GT(cv::mean(gray, partial)[0], 0.6 * cv::mean(gray, opaque)[0]);
}

// --ui-scale 2: the font atlas at 26 px, the style and the panel columns twice as large.
TEST(UiScale, TwiceTheScaleDoublesFontPanelsAndLayout) {
  DTF_REQUIRE_GL();
  const fs::path link = test::fixedTmpPath("dtf_viewer_camera_demo");
  DTF_SKIP_UNLESS_FIXED_PATH(link, "dtf_viewer_camera_demo");
  std::error_code ec;
  fs::remove(link, ec);
  fs::create_directory_symlink(fs::path(DTF_SOURCE_DIR) / "assets/demo/clean", link);
  auto host = makeHeadlessHost(1600, 1000);
  host->imgui().setUiScale(2.f);
  SceneView scene;
  ViewerOptions options;
  options.framePrefix = (link / "0000").string();
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  app.state().showPoints = false;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  EXPECT_FLOAT_EQ(host->imgui().uiScale(), 2.f);
  EXPECT_FLOAT_EQ(ImGui::GetFontSize(), 26.f);
  EXPECT_FLOAT_EQ(ImGui::GetStyle().WindowPadding.x, 16.f);
  EXPECT_FLOAT_EQ(app.state().layout.scale, 2.f);
  EXPECT_FLOAT_EQ(app.state().layout.leftWidth(), 2 * 260.f);  // 0.22 x 1600 = 352 < 520
  ImGuiWindow* window = ImGui::FindWindowByName("Scene");
  ASSERT_NE(window, nullptr);
  EXPECT_NEAR(window->Pos.x, 16.f, 0.5f);
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_ui_scale_2");
}

}  // namespace
}  // namespace dtf::viewer

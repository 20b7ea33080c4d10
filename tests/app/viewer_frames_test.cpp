// The viewer's frame handling on a small synthesized data set (the scene synthesizer, the
// same writer `dtf synth` uses): resolving inputs, stepping, selection, bad input keeping the
// scene, the 3D data of a frame, the recent-files settings, and a golden picture of a frame with
// its ground-truth boxes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "../render/scene_test_instances.h"
#include "app/viewer/frame_actions.h"
#include "app/viewer/frame_images.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"
#include "core/common/error.h"
#include "core/data/scene_synthesizer.h"
#include "core/io/mesh_file.h"
#include "render/scene_renderer.h"
#include "fixed_tmp_path.h"

namespace dtf::viewer {
namespace {
namespace fs = std::filesystem;

// DIR/instances/test/*.ply and DIR/scenes/test/000{0,1,2}, made once per process (needs GL).
const fs::path& dataSet() {
  static const fs::path dir = [] {
    const fs::path d = test::fixedTmpPath("dtf_viewer_test_data");  // fixed: its path shows in the golden picture
    if (d.empty()) return d;
    fs::create_directories(d / "instances" / "test");
    for (const ShapeInstance& s : render::test::sceneTestInstances())
      writeTriangleMesh(d / "instances" / "test" / (s.name + ".ply"), s.mesh);
    SceneSynthOptions o;
    o.sceneDir = d / "scenes" / "test";
    o.split = "test";
    o.scenes = 3;
    o.seed = 7;
    o.workerThreads = 1;
    o.layout.minObjects = 2;
    synthesizeScenes(render::test::sceneTestInstances(), o, render::openGlSceneRenderers());
    return d;
  }();
  return dir;
}

#define DTF_NEED_DATA()                                   \
  DTF_REQUIRE_GL();                                       \
  const fs::path root = dataSet();                        \
  DTF_SKIP_UNLESS_FIXED_PATH(root, "dtf_viewer_test_data"); \
  const std::string first = (root / "scenes/test/0000").string()

TEST(FrameList, ResolvesRootsFoldersAndPrefixes) {
  DTF_NEED_DATA();
  FrameList fromRoot = resolveFrameInput(root.string());
  ASSERT_EQ(fromRoot.prefixes.size(), 3u);
  EXPECT_EQ(fromRoot.index, 0);
  EXPECT_EQ(fromRoot.current(), first);
  EXPECT_EQ(resolveFrameInput((root / "scenes/test").string()).prefixes, fromRoot.prefixes);
  FrameList fromPrefix = resolveFrameInput((root / "scenes/test/0002").string());
  EXPECT_EQ(fromPrefix.index, 2);
  EXPECT_THROW(resolveFrameInput((root / "scenes/test/0009").string()), InputError);
  EXPECT_THROW(resolveFrameInput((root / "instances").string()), InputError);
  EXPECT_THROW(resolveFrameInput(""), InputError);
}

TEST(FrameScene, BackProjectsValidDepthAndFindsInstanceMeshes) {
  DTF_NEED_DATA();
  const FrameScene s = loadFrameScene(first);
  EXPECT_EQ(static_cast<int>(s.cloud.points.size()), cv::countNonZero(s.frame.depthMm));
  EXPECT_EQ(s.cloud.colors.size(), s.cloud.points.size());
  ASSERT_TRUE(s.frame.gt.has_value());
  ASSERT_GE(s.groundTruth.size(), 2u);
  for (const SceneObject& o : s.groundTruth) EXPECT_FALSE(o.mesh.vertices.empty()) << o.model;
  EXPECT_GT(s.depthMaxM, s.depthMinM);
  EXPECT_GT(s.depthMinM, 0.f);
  // Half the pixels per axis: about a quarter of the points.
  const FrameScene coarse = loadFrameScene(first, 2);
  EXPECT_LT(coarse.cloud.points.size(), s.cloud.points.size() / 3);
}

TEST(FrameActions, StepSelectAndBadInputKeepsTheScene) {
  DTF_NEED_DATA();
  ViewerState state;
  ASSERT_TRUE(openInput(state, root.string())) << state.error;
  EXPECT_EQ(state.framePrefix, first);
  const long version = state.sceneVersion;
  EXPECT_FALSE(stepFrame(state, -1));  // already the first
  EXPECT_TRUE(stepFrame(state, +5));   // clamped to the last
  EXPECT_EQ(state.frames.index, 2);
  EXPECT_GT(state.sceneVersion, version);
  selectObject(state, 1);
  EXPECT_EQ(state.selected, 1);
  selectObject(state, 99);
  EXPECT_EQ(state.selected, -1);
  selectObject(state, 0);
  EXPECT_TRUE(stepFrame(state, -1));
  EXPECT_EQ(state.selected, -1);  // a new frame has other objects

  const auto shown = state.scene;
  const std::string shownPrefix = state.framePrefix;
  EXPECT_FALSE(openInput(state, (root / "no_such_thing").string()));
  EXPECT_NE(state.error.find("no_such_thing"), std::string::npos) << state.error;
  EXPECT_EQ(state.scene, shown);
  EXPECT_EQ(state.framePrefix, shownPrefix);
  // A frame whose colour file is corrupt: the reader's InputError names it.
  const fs::path bad = root / "bad";
  fs::create_directories(bad);
  for (const char* part : {"_depth.png", "_mask.png", "_meta.txt"})
    fs::copy_file(first + part, bad / (std::string("0000") + part), fs::copy_options::overwrite_existing);
  std::ofstream(bad / "0000_color.png") << "not a png";
  state.error.clear();
  EXPECT_FALSE(openInput(state, (bad / "0000").string()));
  EXPECT_NE(state.error.find("0000_color.png"), std::string::npos) << state.error;
  EXPECT_EQ(state.scene, shown);
  EXPECT_EQ(state.settings.recent.front(), root.string());  // failures are not remembered
}

TEST(ViewerSettings, RecentFilesRoundTripWithoutDuplicates) {
  const fs::path file = fs::temp_directory_path() / ("dtf_viewer_settings_" + std::to_string(::getpid())) / "s.json";
  ViewerSettings s;
  for (int i = 0; i < 14; ++i) s.addRecent("frame" + std::to_string(i));
  s.addRecent("frame12");
  ASSERT_EQ(s.recent.size(), ViewerSettings::kMaxRecent);
  EXPECT_EQ(s.recent[0], "frame12");
  EXPECT_EQ(s.recent[1], "frame13");
  saveSettings(file, s);
  EXPECT_EQ(loadSettings(file).recent, s.recent);
  std::ofstream(file) << "{ corrupt";
  EXPECT_TRUE(loadSettings(file).recent.empty());
  EXPECT_TRUE(loadSettings(file.parent_path() / "missing.json").recent.empty());
  fs::remove_all(file.parent_path());
}

TEST(FrameImages, DepthMapAndBoxesDrawWhereExpected) {
  cv::Mat depth(40, 60, CV_16UC1, cv::Scalar(1000));
  depth(cv::Rect(0, 0, 10, 10)).setTo(0);
  depth(cv::Rect(50, 30, 10, 10)).setTo(2000);
  const cv::Mat c = colorizeDepth(depth, 1.f, 2.f);
  EXPECT_EQ(c.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));           // no reading: black
  EXPECT_GT(c.at<cv::Vec3b>(20, 20)[0], c.at<cv::Vec3b>(20, 20)[2]);  // near: blue
  EXPECT_GT(c.at<cv::Vec3b>(35, 55)[2], c.at<cv::Vec3b>(35, 55)[0]);  // far: red
  CameraIntrinsics k{100, 100, 29.5, 19.5, 60, 40};
  ObjectPose pose;
  pose.t = {0, 0, 1};
  pose.size = {0.2, 0.2, 0.2};
  cv::Mat image(40, 60, CV_8UC3, cv::Scalar(0, 0, 0));
  drawProjectedBox(image, pose, k, cv::Scalar(0, 255, 0), 1, false);
  // The front face (z = 0.9) spans u = 29.5 +- 11.1: its left edge is lit, the centre is not.
  int leftEdge = 0;
  for (int u = 17; u <= 19; ++u) leftEdge = std::max<int>(leftEdge, image.at<cv::Vec3b>(20, u)[1]);
  EXPECT_GT(leftEdge, 100);
  EXPECT_EQ(image.at<cv::Vec3b>(20, 30)[1], 0);
}

TEST(ViewerApp, DemoFrameWithBoxesLooksRight) {
  DTF_NEED_DATA();
  auto host = makeHeadlessHost(800, 500);
  SceneView scene;
  ViewerOptions options;
  options.framePrefix = (root / "scenes/test/0001").string();
  options.select = 0;
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  // Default tolerance (golden_image.h): mean |difference| <= 1, <= 1% of pixels off by > 16.
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_frame_boxes");
}

}  // namespace
}  // namespace dtf::viewer

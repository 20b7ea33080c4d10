// Bad model files in the viewer: a truncated detector, pose or field weights file, or
// field.dtfw, must show an error that names the file and leave the viewer usable: the scene that
// was open stays open, and another frame can still be opened afterwards.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "app/viewer/detection_job.h"
#include "app/viewer/frame_actions.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/viewer_app.h"

namespace dtf::viewer {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = fs::path(DTF_SOURCE_DIR) / "assets";

// A copy of the shipped assets' model files under a fresh folder, with `cut` (relative to the
// assets folder) truncated to its first `bytes` bytes.
fs::path assetsWithTruncatedFile(const std::string& cut, size_t bytes) {
  const fs::path root = fs::temp_directory_path() / ("dtf_viewer_bad_models_" + std::to_string(::getpid())) /
                        fs::path(cut).filename();
  fs::remove_all(root);
  fs::create_directories(root);
  for (const char* dir : {"detector", "pose", "field"})
    fs::copy(kAssets / dir, root / dir, fs::copy_options::recursive);
  std::ifstream in(kAssets / cut, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(bytes));
  std::ofstream(root / cut, std::ios::binary | std::ios::trunc).write(head.data(), in.gcount());
  return root;
}

DetectionOutcome detectWith(const fs::path& assets, std::shared_ptr<const FrameScene> scene) {
  DetectionJob job(modelFoldersIn(assets));
  EXPECT_TRUE(job.start(std::move(scene), 1, 0));
  job.wait();
  auto outcome = job.take();
  EXPECT_TRUE(outcome.has_value());
  return outcome ? *outcome : DetectionOutcome{};
}

class ViewerBadModel : public ::testing::TestWithParam<const char*> {};

TEST_P(ViewerBadModel, DetectNamesTheFileAndKeepsTheScene) {
  const std::string cut = GetParam();
  const fs::path assets = assetsWithTruncatedFile(cut, 4000);
  ViewerState state;
  ASSERT_TRUE(openInput(state, (kAssets / "demo/clean/0000").string())) << state.error;
  const auto scene = state.scene;
  const long version = state.sceneVersion;
  DetectionOutcome outcome = detectWith(assets, state.scene);
  outcome.sceneVersion = version;
  EXPECT_NE(outcome.error.find(fs::path(cut).filename().string()), std::string::npos) << outcome.error;
  EXPECT_FALSE(applyDetections(state, outcome));
  EXPECT_EQ(state.error, outcome.error);
  EXPECT_EQ(state.scene, scene) << "the open scene must stay";
  EXPECT_TRUE(state.predictions.empty());
  // Still usable: the next frame opens.
  state.error.clear();
  EXPECT_TRUE(stepFrame(state, +1)) << state.error;
  EXPECT_NE(state.scene, scene);
  EXPECT_TRUE(state.error.empty()) << state.error;
}

INSTANTIATE_TEST_SUITE_P(TruncatedWeights, ViewerBadModel,
                         ::testing::Values("detector/detector.pt", "pose/pose.pt", "field/model/field.pt"));

TEST(ViewerBadModel, TruncatedFieldWeightsDisableTheEditorWithTheFileNamed) {
  const fs::path assets = assetsWithTruncatedFile("field/field.dtfw", 5000);
  ViewerOptions options;
  options.headless = true;
  options.assets = assets.string();
  options.framePrefix = (kAssets / "demo/clean/0000").string();
  options.edit = "mug";
  ViewerApp app(options, /*persistSettings=*/false);
  EXPECT_NE(app.state().error.find("field.dtfw"), std::string::npos) << app.state().error;
  EXPECT_NE(app.state().error.find("truncated"), std::string::npos) << app.state().error;
  ASSERT_TRUE(app.state().scene) << "the frame still opens";
  EXPECT_EQ(app.state().scene->frame.prefix, options.framePrefix);
}

TEST(ViewerBadModel, AMissingAssetsFolderIsAnError) {
  ViewerOptions options;
  options.headless = true;
  options.noDemo = true;
  options.assets = "/nonexistent/assets";
  ViewerApp app(options, false);
  EXPECT_NE(app.state().error.find("/nonexistent/assets"), std::string::npos) << app.state().error;
}

TEST(ViewerBadModel, ADetectorFolderWithoutWeightsIsAnErrorNamingIt) {
  ViewerOptions options;
  options.headless = true;
  options.noDemo = true;
  options.pipeline.detector = (kAssets / "pose").string();  // a model folder, but not a detector's
  ViewerApp app(options, false);
  EXPECT_NE(app.state().error.find(options.pipeline.detector), std::string::npos) << app.state().error;
  EXPECT_NE(app.state().error.find("--detector"), std::string::npos) << app.state().error;
}

TEST(ViewerBadModel, APoseFolderWithoutAManifestIsAnErrorNamingIt) {
  ViewerOptions options;
  options.headless = true;
  options.noDemo = true;
  options.pipeline.pose = (kAssets / "detector").string();  // a model folder, but not a pose model's
  ViewerApp app(options, false);
  EXPECT_NE(app.state().error.find(options.pipeline.pose), std::string::npos) << app.state().error;
  EXPECT_NE(app.state().error.find("--pose"), std::string::npos) << app.state().error;
}

// The previous pose model, chosen by --pose, runs Detect on the demo frame and gives other poses
// than the shipped one (so the option reaches the pipeline).
TEST(ViewerPoseOption, TheKeptV3PoseModelRunsDetect) {
  auto detectWith = [](const std::string& pose) {
    ViewerOptions options;
    options.headless = true;
    options.pipeline.pose = pose;
    options.framePrefix = (kAssets / "demo/clean/0000").string();
    options.detect = true;
    ViewerApp app(options, false);
    EXPECT_TRUE(app.state().error.empty()) << app.state().error;
    return app.state().predictions;
  };
  const auto v3 = detectWith((kAssets / "pose_v3").string());
  const auto shipped = detectWith("");
  ASSERT_FALSE(v3.empty());
  ASSERT_EQ(v3.size(), shipped.size());
  double largestSizeGap = 0;
  for (size_t i = 0; i < v3.size(); ++i)
    largestSizeGap = std::max(largestSizeGap, (v3[i].pose.size - shipped[i].pose.size).norm());
  EXPECT_GT(largestSizeGap, 1e-4);
}

// The other shipped detector, chosen by --detector, runs Detect on the demo frame.
TEST(ViewerDetectorOption, TheKeptV5DetectorRunsDetect) {
  ViewerOptions options;
  options.headless = true;
  options.pipeline.detector = (kAssets / "detector_v5").string();
  options.framePrefix = (kAssets / "demo/clean/0000").string();
  options.detect = true;
  ViewerApp app(options, false);
  EXPECT_TRUE(app.state().error.empty()) << app.state().error;
  EXPECT_FALSE(app.state().predictions.empty());
}

}  // namespace
}  // namespace dtf::viewer

// The viewer on a user's own capture: colour + depth + camera, no mask, meta, coord or gt (a copy
// of a shipped demo frame with those left out). It opens as a prefix, a folder, a frame's file
// or two explicit files, shows no ground truth instead of an error, Detect runs on it and lists
// the detections that got no pose, and the detections export.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/viewer/detection_job.h"
#include "app/viewer/export_actions.h"
#include "app/viewer/frame_actions.h"
#include "app/viewer/shape_actions.h"
#include "core/field/field_weights.h"
#include "core/io/image_file.h"

namespace dtf::viewer {
namespace {

namespace fs = std::filesystem;
const fs::path kAssets = fs::path(DTF_SOURCE_DIR) / "assets";

// DIR/0000_color.png, 0000_depth.png, intrinsics.json: the demo's frame 0000 as a sensor gives it.
fs::path bareCapture(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dtf_viewer_bare_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  for (const char* f : {"0000_color.png", "0000_depth.png", "intrinsics.json"})
    fs::copy_file(kAssets / "demo/clean" / f, d / f);
  return d;
}

TEST(ViewerBareCapture, OpensAsPrefixFolderOrFileWithoutGroundTruth) {
  const fs::path d = bareCapture("open");
  for (const fs::path& input : {d / "0000", d, d / "0000_color.png"}) {
    ViewerState state;
    ASSERT_TRUE(openInput(state, input.string())) << input << ": " << state.error;
    EXPECT_TRUE(state.error.empty()) << state.error;
    EXPECT_EQ(state.framePrefix, (d / "0000").string());
    EXPECT_TRUE(state.scene->groundTruth.empty());
    EXPECT_TRUE(state.scene->frame.mask.empty());
    EXPECT_GT(state.scene->cloud.points.size(), 100000u);
  }
}

TEST(ViewerBareCapture, ExplicitFilesAndDepthScaleGiveTheSameScene) {
  const fs::path d = bareCapture("files");
  ViewerState byPrefix;
  ASSERT_TRUE(openInput(byPrefix, (d / "0000").string())) << byPrefix.error;
  // TUM-style: the same depths at 5000 units per metre, under names of the user's own.
  cv::Mat tum;
  byPrefix.scene->frame.depthMm.convertTo(tum, CV_16U, 5.0);
  writePngAtomically(d / "depth_tum.png", tum);
  fs::copy_file(d / "0000_color.png", d / "rgb.png");
  CaptureSpec spec;
  spec.color = (d / "rgb.png").string();
  spec.depth = (d / "depth_tum.png").string();
  spec.intrinsics = "577.5,577.5,319.5,239.5";
  spec.depthScale = 5000;
  ViewerState byFiles;
  ASSERT_TRUE(openCapture(byFiles, spec)) << byFiles.error;
  ASSERT_EQ(byFiles.scene->cloud.points.size(), byPrefix.scene->cloud.points.size());
  for (size_t i = 0; i < byFiles.scene->cloud.points.size(); ++i)
    ASSERT_EQ(byFiles.scene->cloud.points[i], byPrefix.scene->cloud.points[i]) << i;
  // Stepping keeps the explicit files (a list of one frame) instead of looking for rgb_color.png.
  EXPECT_FALSE(stepFrame(byFiles, +1));
  // Incomplete flags fail naming the flag, and nothing opens.
  spec.depth.clear();
  ViewerState incomplete;
  EXPECT_FALSE(openCapture(incomplete, spec));
  EXPECT_NE(incomplete.error.find("--color"), std::string::npos) << incomplete.error;
  EXPECT_FALSE(incomplete.scene);
}

TEST(ViewerBareCapture, DetectRunsAndListsObjectsWithoutEnoughDepth) {
  const fs::path d = bareCapture("detect");
  ViewerState state;
  ASSERT_TRUE(openInput(state, (d / "0000").string())) << state.error;
  DetectionJob job(modelFoldersIn(kAssets));
  ASSERT_TRUE(job.start(state.scene, state.sceneVersion, 0));
  job.wait();
  auto outcome = job.take();
  ASSERT_TRUE(outcome.has_value());
  ASSERT_TRUE(outcome->error.empty()) << outcome->error;
  ASSERT_TRUE(applyDetections(state, *outcome)) << state.error;
  ASSERT_FALSE(state.predictions.empty());
  EXPECT_TRUE(state.leftOutDetections.empty());
  for (const PredictedObject& p : state.predictions) EXPECT_EQ(p.groundTruth, -1);
  // Export works without ground truth: every detection meshed as the viewer does it (one a
  // frame), then all of them at their poses with the point cloud.
  state.field = std::make_shared<const field::FieldWeights>(field::readFieldWeights(kAssets / "field/field.dtfw"));
  for (size_t i = 0; i < state.predictions.size(); ++i) updateShapes(state, 0);
  const std::string exported = exportObjects(state, {(d / "all.glb").string(), true, true, true, true});
  EXPECT_NE(exported.find(std::to_string(state.predictions.size()) + " object"), std::string::npos) << exported;
  EXPECT_GT(fs::file_size(d / "all.glb"), 1000u);

  // The same frame with a hole where the best detection is: its object has no depth left and
  // is listed with the reason, not lost.
  const PredictedObject best = state.predictions.front();
  cv::Mat depth = cv::imread((d / "0000_depth.png").string(), cv::IMREAD_UNCHANGED);
  const CameraIntrinsics& k = state.scene->frame.intrinsics;
  const Eigen::Vector2d centre = k.project(best.pose.t);
  const double radius = 0.6 * k.fx * best.pose.size.norm() / best.pose.t.z();
  cv::Mat hole(depth.size(), CV_8UC1, cv::Scalar(0));
  cv::circle(hole, cv::Point(static_cast<int>(centre.x()), static_cast<int>(centre.y())), static_cast<int>(radius),
             cv::Scalar(255), cv::FILLED);
  depth.setTo(0, hole);
  writePngAtomically(d / "0000_depth.png", depth);
  ViewerState holed;
  ASSERT_TRUE(openInput(holed, (d / "0000").string())) << holed.error;
  ASSERT_TRUE(job.start(holed.scene, holed.sceneVersion, 0));
  job.wait();
  outcome = job.take();
  ASSERT_TRUE(outcome.has_value());
  ASSERT_TRUE(outcome->error.empty()) << outcome->error;
  ASSERT_TRUE(applyDetections(holed, *outcome)) << holed.error;
  bool listed = false;
  for (const std::string& line : holed.leftOutDetections) listed |= line.find("valid depth points") != std::string::npos;
  EXPECT_TRUE(listed) << "the detection on the hole must be listed as left out (" << holed.leftOutDetections.size()
                      << " line(s); status: " << holed.detectStatus << ")";
  clearPredictions(holed);
  EXPECT_TRUE(holed.leftOutDetections.empty());
}

}  // namespace
}  // namespace dtf::viewer

// Picking (app/viewer/picking.h): the ray through the boxes, the id target's object, the image's
// mask, what a pick selects, the hover text, the double click's camera, and a click on the demo
// frame's real picture through the app.
#include <gtest/gtest.h>

#include <cmath>

#include "../render/gl_test_context.h"
#include "app/viewer/frame_actions.h"
#include "app/viewer/picking.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"
#include "render/pinhole_projection.h"

namespace dtf::viewer {
namespace {

ObjectPose boxAt(double x, double z, double size) {
  ObjectPose p;
  p.t = {x, 0.0, z};
  p.size = {size, size, size};
  return p;
}

TEST(Picking, RayEntersBoxesInFrontNotBehindOrBeside) {
  const ObjectPose box = boxAt(0, 1, 0.2);
  const Eigen::Vector3d forward(0, 0, 1);
  ASSERT_TRUE(rayEntersBox(Eigen::Vector3d::Zero(), forward, box));
  EXPECT_NEAR(*rayEntersBox(Eigen::Vector3d::Zero(), forward, box), 0.9, 1e-9);
  EXPECT_FALSE(rayEntersBox(Eigen::Vector3d::Zero(), -forward, box));                     // behind
  EXPECT_FALSE(rayEntersBox(Eigen::Vector3d(0.15, 0, 0), forward, box));                  // beside
  EXPECT_NEAR(*rayEntersBox(Eigen::Vector3d(0, 0, 1), forward, box), 0.0, 1e-12);         // inside
  // Turned 45 degrees about y: its corner reaches x = 0.1 * sqrt(2).
  ObjectPose turned = box;
  turned.R = rotationAboutY(M_PI / 4);
  EXPECT_TRUE(rayEntersBox(Eigen::Vector3d(0.13, 0, 0), forward, turned));
  EXPECT_FALSE(rayEntersBox(Eigen::Vector3d(0.15, 0, 0), forward, turned));
  // Thin along the ray's axis (parallel to two slabs).
  ObjectPose flat = boxAt(0, 1, 0.2);
  flat.size.y() = 1e-3;
  EXPECT_TRUE(rayEntersBox(Eigen::Vector3d::Zero(), forward, flat));
  EXPECT_FALSE(rayEntersBox(Eigen::Vector3d(0, 0.01, 0), forward, flat));
}

// Two ground-truth objects (mask ids 3 and 7) and two detections: 0 on the first object, 1 on
// nothing, further back.
ViewerState twoObjects() {
  ViewerState state;
  auto scene = std::make_shared<FrameScene>();
  scene->groundTruth.resize(2);
  scene->groundTruth[0].category = Category::Mug;
  scene->groundTruth[0].pose = boxAt(0, 1, 0.2);
  scene->groundTruth[0].instanceId = 3;
  scene->groundTruth[1].category = Category::Bowl;
  scene->groundTruth[1].pose = boxAt(0.5, 1, 0.2);
  scene->groundTruth[1].instanceId = 7;
  scene->frame.intrinsics = CameraIntrinsics::camera25();
  const CameraIntrinsics& k = scene->frame.intrinsics;
  scene->frame.mask = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(255));
  scene->frame.mask(cv::Rect(10, 10, 20, 20)).setTo(3);
  state.scene = scene;
  state.predictions.resize(2);
  state.predictions[0].category = Category::Mug;
  state.predictions[0].score = 0.9f;
  state.predictions[0].pose = boxAt(0.01, 1, 0.2);
  state.predictions[0].groundTruth = 0;
  state.predictions[1].category = Category::Can;
  state.predictions[1].score = 0.5f;
  state.predictions[1].pose = boxAt(-0.5, 2, 0.2);
  return state;
}

TEST(Picking, AlongTheRayTheNearestShownBoxAndTheMatchedDetectionStandsForItsTruth) {
  using K = PickHit::Kind;
  ViewerState state = twoObjects();
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_EQ(pickAlongRay(state, o, {0, 0, 1}), (PickHit{K::Prediction, 0}));  // matched to truth 0
  EXPECT_EQ(pickAlongRay(state, o, {0.5, 0, 1}), (PickHit{K::GroundTruth, 1}));
  EXPECT_EQ(pickAlongRay(state, o, {-0.25, 0, 1}), (PickHit{K::Prediction, 1}));
  EXPECT_FALSE(pickAlongRay(state, o, {0, 1, 0}));
  state.showPredictions = false;
  EXPECT_EQ(pickAlongRay(state, o, {0, 0, 1}), (PickHit{K::GroundTruth, 0}));
  EXPECT_FALSE(pickAlongRay(state, o, {-0.25, 0, 1}));
  state.showPredictions = true;
  state.showGroundTruth = false;
  EXPECT_FALSE(pickAlongRay(state, o, {0.5, 0, 1}));
  // A detection the score filter hides is not there to pick.
  state.minListedScore = 0.6f;
  EXPECT_FALSE(pickAlongRay(state, o, {-0.25, 0, 1}));
}

TEST(Picking, TheIdTargetNamesTheObjectWhereItHoldsOne) {
  using K = PickHit::Kind;
  ViewerState state = twoObjects();
  EXPECT_EQ(hitFromRenderId(state, 1), (PickHit{K::GroundTruth, 1}));
  EXPECT_EQ(hitFromRenderId(state, 1001), (PickHit{K::Prediction, 1}));
  EXPECT_FALSE(hitFromRenderId(state, 2));
  EXPECT_FALSE(hitFromRenderId(state, 1002));
  EXPECT_FALSE(hitFromRenderId(state, -1));
  // The view from the sensor: the image centre looks at both boxes at x = 0.
  state.camera.snapToSensor(1.f);
  const int w = 640, h = 480;
  EXPECT_EQ(pickInView(state, 0.5 * (w - 1), 0.5 * (h - 1), w, h, -1), (PickHit{K::Prediction, 0}));  // by the ray
  EXPECT_EQ(pickInView(state, 0.5 * (w - 1), 0.5 * (h - 1), w, h, 1), (PickHit{K::GroundTruth, 1}));  // by the id
  EXPECT_EQ(pickInView(state, 0.5 * (w - 1), 0.5 * (h - 1), w, h, 0), (PickHit{K::Prediction, 0}));   // truth 0's detection
  EXPECT_FALSE(pickInView(state, 0, 0, w, h, -1));
}

TEST(Picking, OnTheImageTheMaskNamesTheTruthAndTheBoxesTheDetections) {
  using K = PickHit::Kind;
  ViewerState state = twoObjects();
  const CameraIntrinsics& k = state.scene->frame.intrinsics;
  EXPECT_EQ(pickInImage(state, 15, 15), (PickHit{K::Prediction, 0}));  // mask 3 = truth 0, detected as 0
  state.showPredictions = false;
  EXPECT_EQ(pickInImage(state, 15, 15), (PickHit{K::GroundTruth, 0}));
  state.showPredictions = true;
  // Off the masks: detection 1's box, where it projects.
  const Eigen::Vector3d c = state.predictions[1].pose.t;
  EXPECT_EQ(pickInImage(state, k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy), (PickHit{K::Prediction, 1}));
  EXPECT_FALSE(pickInImage(state, k.width - 5, 5));
  EXPECT_FALSE(pickInImage(state, -50, -50));
}

TEST(Picking, APickSelectsInTheTableAndTheEditorANothingDeselects) {
  ViewerState state = twoObjects();
  applyPick(state, {PickHit::Kind::GroundTruth, 1});
  EXPECT_EQ(state.selected, 1);
  EXPECT_EQ(state.selectedPrediction, -1);
  applyPick(state, {PickHit::Kind::Prediction, 1});
  EXPECT_EQ(state.selected, -1);
  EXPECT_EQ(state.selectedPrediction, 1);
  applyPick(state, {});
  EXPECT_EQ(state.selected, -1);
  EXPECT_EQ(state.selectedPrediction, -1);
  // The editor on a detection follows the pick.
  state.field = std::make_shared<const field::FieldWeights>(
      field::readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw"));
  for (PredictedObject& p : state.predictions) p.deformCode.assign(static_cast<size_t>(state.field->deformNet.codeDim), 0.f);
  ASSERT_TRUE(editPrediction(state, 0));
  applyPick(state, {PickHit::Kind::Prediction, 1});
  EXPECT_EQ(state.editor.prediction(), 1);
  EXPECT_EQ(state.editor.category(), Category::Can);
}

TEST(Picking, HoverTextAndTheDoubleClicksCamera) {
  ViewerState state = twoObjects();
  EXPECT_EQ(describePick(state, {PickHit::Kind::Prediction, 0}), "object 0: mug, score 0.90, 0.20 x 0.20 x 0.20 m");
  EXPECT_EQ(describePick(state, {PickHit::Kind::GroundTruth, 1}), "ground truth 1: bowl, 0.20 x 0.20 x 0.20 m");
  EXPECT_EQ(describePick(state, {}), "");
  const render::OrbitCamera c = focusedCamera(ViewerState::defaultCamera(), state.scene->groundTruth[1].pose, 50.f);
  EXPECT_TRUE(c.target.isApprox(Eigen::Vector3f(0.5f, 0.f, 1.f)));
  EXPECT_FLOAT_EQ(c.yawRadians, ViewerState::defaultCamera().yawRadians);
  // The diagonal (0.35 m) spans half the 50 degree view: 0.35 / tan(25 deg) away.
  EXPECT_NEAR(c.distance, std::sqrt(3.0) * 0.2 / std::tan(25.0 * M_PI / 180.0), 1e-4);
}

// A click at each ground-truth object's centre on the demo frame's real picture selects it;
// a double click turns the camera to it; a click on the empty top of the view deselects.
TEST(ViewerApp, AClickInTheViewSelectsTheObjectUnderIt) {
  DTF_REQUIRE_GL();
  const int w = 640, h = 400;
  auto host = makeHeadlessHost(w, h);
  SceneView scene;
  ViewerOptions options;
  options.framePrefix = (std::filesystem::path(DTF_SOURCE_DIR) / "assets/demo/clean/0000").string();
  options.panels = {"none"};  // no panel over the view
  ViewerApp app(options);
  ViewerState& state = app.state();
  ASSERT_TRUE(state.error.empty()) << state.error;
  ASSERT_TRUE(state.scene && state.scene->groundTruth.size() >= 2);
  state.showPoints = false;  // the picture is the objects' meshes and boxes
  ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  const CameraIntrinsics view = render::intrinsicsForFov(w, h, SceneView::kVerticalFovDegrees);
  auto project = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector4f c = state.camera.worldToCamera() * Eigen::Vector4f(p.cast<float>().x(), p.cast<float>().y(), p.cast<float>().z(), 1.f);
    return Eigen::Vector2f(static_cast<float>(view.fx * c.x() / c.z() + view.cx), static_cast<float>(view.fy * c.y() / c.z() + view.cy));
  };
  int byId = 0;
  for (int k = 0; k < static_cast<int>(state.scene->groundTruth.size()); ++k) {
    const ObjectPose& pose = state.scene->groundTruth[static_cast<size_t>(k)].pose;
    // The id target holds the object's box edges (and its mesh, where the frame has one).
    const Eigen::Vector2f corner = project(pose.t + pose.R * (0.5 * pose.size));
    byId += host->renderer().readIdAt(static_cast<int>(std::lround(corner.x())), static_cast<int>(std::lround(corner.y()))) == k;
    const Eigen::Vector2f centre = project(pose.t);
    const float u = centre.x(), v = centre.y();
    state.pointer.clicked = true;
    state.pointer.doubleClicked = false;
    state.pointer.clickX = u + 0.5f;
    state.pointer.clickY = v + 0.5f;
    pickInSceneView(state, host->renderer());
    EXPECT_EQ(state.selected, k) << "object " << k << " at " << u << ", " << v;
  }
  EXPECT_GT(byId, 0);  // the id target is read where the picture is
  state.pointer.doubleClicked = true;
  pickInSceneView(state, host->renderer());
  const int last = static_cast<int>(state.scene->groundTruth.size()) - 1;
  EXPECT_TRUE(state.camera.target.isApprox(state.scene->groundTruth[static_cast<size_t>(last)].pose.t.cast<float>()));
  state.camera = cameraForScene(*state.scene);
  ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  ASSERT_EQ(host->renderer().readIdAt(2, 2), -1);
  state.pointer.clicked = true;
  state.pointer.doubleClicked = false;
  state.pointer.clickX = 2.5f;
  state.pointer.clickY = 2.5f;
  pickInSceneView(state, host->renderer());
  EXPECT_EQ(state.selected, -1);
}

}  // namespace
}  // namespace dtf::viewer

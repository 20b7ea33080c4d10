// The viewer's field features without a picture (PCA sliders, the code editor, interpolation
// endpoints, matching detections to the truth, export) and two golden pictures (the code editor
// open, the interpolation at t = 0.5). They use the shipped field weights, assets/field/field.dtfw.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "app/viewer/code_pca.h"
#include "app/viewer/export_actions.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"
#include "core/common/error.h"
#include "core/field/field_mesh.h"
#include "core/io/mesh_file.h"

namespace dtf::viewer {
namespace {

const field::FieldWeights& shippedWeights() {
  static const field::FieldWeights w = field::readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw");
  return w;
}

TEST(CodePca, SlidersRoundTripAndDirectionsAreOrthonormal) {
  const CodePca pca = categoryCodePca(shippedWeights(), Category::Mug, 4);
  ASSERT_EQ(pca.components(), 4);
  EXPECT_TRUE((pca.directions.transpose() * pca.directions).isApprox(Eigen::MatrixXf::Identity(4, 4), 1e-4f));
  for (int k = 1; k < 4; ++k) EXPECT_GE(pca.stddev[k - 1], pca.stddev[k]);
  const std::vector<float> c = {1.5f, -0.5f, 0.25f, 2.f};
  const std::vector<float> back = pca.coefficients(pca.code(c));
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[static_cast<size_t>(k)], c[static_cast<size_t>(k)], 1e-3f);
}

TEST(CodeEditor, SlidersMoveTheCodeResetRestoresItAndTheMeshFollows) {
  const auto& w = shippedWeights();
  const int mug = w.instancesOf(Category::Mug).at(0);
  const std::vector<float> v(w.deformCodes.row(mug).data(), w.deformCodes.row(mug).data() + w.deformCodes.cols());
  CodeEditor e;
  e.begin(w, Category::Mug, v, 3);
  // The exact field first (the speed-ups are checked at the end).
  e.shape.options.templateGrid = false;
  e.shape.options.walkSurface = false;
  EXPECT_EQ(e.prediction(), 3);
  ASSERT_TRUE(e.shape.update(w, /*interacting=*/true));
  EXPECT_EQ(e.shape.meshResolution(), e.shape.options.coarseResolution);
  ASSERT_TRUE(e.shape.update(w, false));  // released: the fine mesh replaces the coarse one
  EXPECT_EQ(e.shape.meshResolution(), e.shape.options.fineResolution);
  EXPECT_FALSE(e.shape.update(w, false));  // nothing changed: no work
  const TriangleMesh before = e.shape.mesh();
  EXPECT_FALSE(before.empty());
  e.setCoefficient(0, e.coefficients()[0] + 2.f);
  EXPECT_NE(e.code(), v);
  ASSERT_TRUE(e.shape.update(w, false));
  EXPECT_NE(e.shape.mesh().vertices.size(), 0u);
  EXPECT_FALSE(e.shape.mesh().vertices == before.vertices);
  e.reset();
  EXPECT_EQ(e.code(), v);
  ASSERT_TRUE(e.shape.update(w, false));
  EXPECT_EQ(e.shape.mesh().triangles, before.triangles);
  // The same shape as meshing g + v directly.
  const TriangleMesh direct = field::extractShapeMesh(field::FieldEvaluator(w, field::instanceShape(w, mug)),
                                                     {e.shape.options.fineResolution, true, 1.5f, 1, true});
  EXPECT_EQ(e.shape.mesh().triangles, direct.triangles);
  EXPECT_FALSE(e.shape.usedTemplateGrid());
  // The speed-ups: the template grid is built once the template code has stayed the same for two
  // updates, and the mesh is then the one of the grid and the surface walk.
  e.shape.options.templateGrid = true;
  e.shape.options.walkSurface = true;
  ASSERT_TRUE(e.shape.update(w, false));
  EXPECT_TRUE(e.shape.usedTemplateGrid());
  EXPECT_GT(e.shape.lastGridMs(), 0);
  const field::ShapeCode g = field::instanceShape(w, mug);
  const TriangleMesh fast = field::extractShapeMesh(
      field::FieldEvaluator(w, g, field::FieldEvaluator::buildTemplateGrid(w, g.templateCode)),
      {e.shape.options.fineResolution, true, 1.5f, 1, true, 1});
  EXPECT_EQ(e.shape.mesh().triangles, fast.triangles);
}

TEST(CodeEditor, AFreeShapeStartsAtTheCategorysMeanCode) {
  const auto& w = shippedWeights();
  CodeEditor e;
  e.begin(w, Category::Camera, {}, -1);
  const CodePca pca = categoryCodePca(w, Category::Camera);
  ASSERT_EQ(e.code().size(), static_cast<size_t>(pca.mean.size()));
  for (size_t i = 0; i < e.code().size(); ++i) EXPECT_FLOAT_EQ(e.code()[i], pca.mean[static_cast<long>(i)]);
  for (float c : e.coefficients()) EXPECT_NEAR(c, 0.f, 1e-4f);  // every slider centred
  e.setCoefficient(1, 1.f);
  e.reset();
  for (float c : e.coefficients()) EXPECT_NEAR(c, 0.f, 1e-4f);
}

TEST(Interpolation, EndpointsEqualTheTwoCodesMeshesAndBadNamesAreErrors) {
  const auto& w = shippedWeights();
  ViewerState state;
  state.field = std::make_shared<const field::FieldWeights>(w);
  const std::string a = w.instanceNames.at(static_cast<size_t>(w.instancesOf(Category::Mug).at(0)));
  const std::string b = w.instanceNames.at(static_cast<size_t>(w.instancesOf(Category::Mug).at(1)));
  ASSERT_TRUE(startInterpolation(state, a + "," + b + ",0"));
  EXPECT_EQ(state.viewMode, ViewMode::Shape);
  state.interpolation.shape.options.templateGrid = false;  // the exact field, to compare with meshOf
  state.interpolation.shape.options.walkSurface = false;
  auto meshOf = [&](const std::string& name) {
    return field::extractShapeMesh(field::FieldEvaluator(w, field::instanceShape(w, w.instanceIndex(name))),
                                   {state.interpolation.shape.options.fineResolution, true, 1.5f, 1, true});
  };
  updateShapes(state, 0.f);
  EXPECT_EQ(state.interpolation.shape.mesh().triangles, meshOf(a).triangles);
  state.interpolation.setT(1.f);
  updateShapes(state, 0.f);
  EXPECT_EQ(state.interpolation.shape.mesh().triangles, meshOf(b).triangles);
  // Playing ping-pongs inside [0, 1].
  state.interpolation.playing = true;
  for (int i = 0; i < 50; ++i) {
    state.interpolation.advance(0.1f);
    ASSERT_GE(state.interpolation.t(), 0.f);
    ASSERT_LE(state.interpolation.t(), 1.f);
  }
  for (const char* bad : {"mug", "mug,nothing_0000", "mug,bowl,1.5", "mug,bowl,x", "mug,object:0"}) {
    state.error.clear();
    EXPECT_FALSE(startInterpolation(state, bad)) << bad;
    EXPECT_FALSE(state.error.empty()) << bad;
  }
  EXPECT_TRUE(startInterpolation(state, "mug,bowl"));
  EXPECT_FLOAT_EQ(state.interpolation.t(), 0.5f);
}

ObjectPose poseAt(double x, double size) {
  ObjectPose p;
  p.t = {x, 0.0, 1.0};
  p.size = {size, size, size};
  return p;
}

TEST(PredictedObjects, MatchTheSameCategoryByIouOneToOne) {
  std::vector<SceneObject> truth(2);
  truth[0].category = Category::Mug;
  truth[0].pose = poseAt(0, 0.1);
  truth[1].category = Category::Bowl;
  truth[1].pose = poseAt(0.3, 0.1);
  std::vector<PredictedObject> pred(3);
  pred[0].category = Category::Mug, pred[0].score = 0.9f, pred[0].pose = poseAt(0.0, 0.1);
  pred[1].category = Category::Mug, pred[1].score = 0.5f, pred[1].pose = poseAt(0.01, 0.1);  // a duplicate
  pred[2].category = Category::Can, pred[2].score = 0.8f, pred[2].pose = poseAt(0.3, 0.1);    // wrong category
  matchToGroundTruth(pred, truth);
  EXPECT_EQ(pred[0].groundTruth, 0);
  EXPECT_NEAR(pred[0].iou, 1.0, 1e-6);
  EXPECT_NEAR(pred[0].translationErrorCm, 0.0, 1e-9);
  EXPECT_EQ(pred[1].groundTruth, -1);
  EXPECT_EQ(pred[2].groundTruth, -1);
}

TEST(ShapeActions, StaleDetectionsAreDroppedAndEditingNeedsAnObject) {
  ViewerState state;
  state.field = std::make_shared<const field::FieldWeights>(shippedWeights());
  state.sceneVersion = 4;
  DetectionOutcome stale;
  stale.sceneVersion = 3;
  stale.objects.resize(2);
  EXPECT_FALSE(applyDetections(state, stale));
  EXPECT_TRUE(state.predictions.empty());
  DetectionOutcome fresh = stale;
  fresh.sceneVersion = 4;
  fresh.objects[1].category = Category::Can;
  fresh.droppedAsDistractors = 3;
  ASSERT_TRUE(applyDetections(state, fresh));
  EXPECT_EQ(state.predictions.size(), 2u);
  // The status says what the pipeline left out, or the user wonders where a detection went.
  EXPECT_NE(state.detectStatus.find("3 dropped as distractors"), std::string::npos) << state.detectStatus;
  EXPECT_EQ(state.detectStatus.find("depth"), std::string::npos) << state.detectStatus;
  EXPECT_FALSE(editPrediction(state, 2));
  ASSERT_TRUE(editPrediction(state, 1));
  EXPECT_EQ(state.selectedPrediction, 1);
  EXPECT_EQ(state.editor.category(), Category::Can);
  clearPredictions(state);  // a new frame: the editor lets go of the object
  EXPECT_FALSE(state.editor.active());
  DetectionOutcome failed;
  failed.sceneVersion = 4;
  failed.error = "model.pt: truncated";
  EXPECT_FALSE(applyDetections(state, failed));
  EXPECT_EQ(state.error, "model.pt: truncated");
}

TEST(ExportActions, WritesEachFormatAndLeavesNothingOnError) {
  const auto dir = std::filesystem::temp_directory_path() / ("dtf_viewer_export_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto& w = shippedWeights();
  ViewerState state;
  state.field = std::make_shared<const field::FieldWeights>(w);
  DetectionOutcome outcome;
  outcome.sceneVersion = state.sceneVersion;
  outcome.objects.resize(2);
  for (size_t k = 0; k < 2; ++k) {
    outcome.objects[k].category = Category::Mug;
    outcome.objects[k].pose = poseAt(0.2 * static_cast<double>(k), 0.1);
    outcome.objects[k].mesh = field::extractShapeMesh(field::FieldEvaluator(w, field::categoryTemplate(w, Category::Mug)), {32, true, 1.5f, 1, true});
  }
  ASSERT_TRUE(applyDetections(state, outcome));
  for (const char* name : {"all.glb", "all.gltf", "all.ply", "all.obj"}) {
    const std::string msg = exportObjects(state, {(dir / name).string(), true, true, false, true});
    EXPECT_NE(msg.find("2 object"), std::string::npos) << msg;
    EXPECT_GT(std::filesystem::file_size(dir / name), 1000u) << name;
  }
  const TriangleMesh merged = readTriangleMesh(dir / "all.ply");
  EXPECT_EQ(merged.triangles.size(), 2 * outcome.objects[0].mesh.triangles.size());
  EXPECT_THROW(exportObjects(state, {(dir / "sel.glb").string(), false, true, false, true}), InputError);  // nothing selected
  EXPECT_FALSE(std::filesystem::exists(dir / "sel.glb"));
  EXPECT_THROW(exportObjects(state, {(dir / "x.stl").string(), true, true, false, true}), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.stl"));
  selectPrediction(state, 1);
  EXPECT_NO_THROW(exportObjects(state, {(dir / "sel.glb").string(), false, false, false, true}));
  std::filesystem::remove_all(dir);
}

// Golden pictures. Default tolerance (golden_image.h): mean |difference| <= 1 per channel and at
// most 1% of pixels off by more than 16.
TEST(ViewerApp, CodeEditorOpenLooksRight) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(800, 500);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;
  options.edit = "mug";
  options.panels = {"editor"};
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_code_editor");
}

TEST(ViewerApp, InterpolationHalfwayLooksRight) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(800, 500);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;
  const auto& w = shippedWeights();
  const std::vector<int> mugs = w.instancesOf(Category::Mug);
  options.interp = w.instanceNames.at(static_cast<size_t>(mugs.at(0))) + "," + w.instanceNames.at(static_cast<size_t>(mugs.at(3))) + ",0.5";
  options.panels = {"interp"};
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_interpolation");
}

}  // namespace
}  // namespace dtf::viewer

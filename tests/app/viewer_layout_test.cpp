// The viewer's layout and what it shows: panels that fit the window from 800x600 up without
// overlapping, a frame path elided at its front, the shape view's start view from the front,
// detections in score order behind a score filter, --select out of range as an error, and golden
// pictures of the demo frame with detections at 800x600, 1280x800 (the default size) and 1920x1080.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <Eigen/LU>
#include <filesystem>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "fixed_tmp_path.h"
#include "app/viewer/panel_layout.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/shape_camera.h"
#include "app/viewer/text_fit.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"
#include "core/field/field_weights.h"

namespace dtf::viewer {
namespace {
namespace fs = std::filesystem;
const fs::path kAssets = fs::path(DTF_SOURCE_DIR) / "assets";
// The bundled demo's clean frames through a link at a fixed path: the path shows in the pictures.
const std::string& demoFrame() {
  static const std::string frame = [] {
    const fs::path link = test::fixedTmpPath("dtf_viewer_layout_demo");
    if (link.empty()) return std::string();
    std::error_code ec;
    fs::remove(link, ec);
    fs::create_directory_symlink(kAssets / "demo/clean", link);
    return (link / "0000").string();
  }();
  return frame;
}

// The options a test on the demo frame starts from; skips when the fixed link is not ours.
#define DTF_DEMO_VIEWER_OPTIONS(options) \
  ViewerOptions options;                 \
  options.framePrefix = demoFrame();     \
  DTF_SKIP_UNLESS_FIXED_PATH(options.framePrefix, "dtf_viewer_layout_demo")

struct Size {
  int width, height;
};
const Size kSizes[] = {{800, 600}, {1280, 800}, {1920, 1080}};

TEST(PanelLayout, ColumnsFitTheWindowAndLeaveEachPanelItsShare) {
  for (const Size& size : kSizes) {
    SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height));
    std::array<bool, kPanelCount> open;
    open.fill(true);
    PanelLayout layout;
    layout.beginFrame(static_cast<float>(size.width), static_cast<float>(size.height), 19.f, open);
    EXPECT_GE(layout.leftWidth(), 260.f);
    EXPECT_GE(layout.rightWidth(), 340.f);
    EXPECT_LT(layout.slot(PanelId::Scene).x + layout.leftWidth(), layout.rightX());  // the columns do not meet
    EXPECT_LE(layout.rightX() + layout.rightWidth(), static_cast<float>(size.width));
    // Every panel as tall as it may be: each still starts on screen with its least height free.
    for (int p = 0; p < kPanelCount; ++p) {
      const PanelId id = static_cast<PanelId>(p);
      const PanelSlot s = layout.slot(id);
      EXPECT_GE(s.y, 19.f) << p;
      EXPECT_LE(s.y + std::min(PanelLayout::minHeight(id), s.maxHeight), layout.bottom() + 0.5f) << p;
      EXPECT_LE(s.y + s.maxHeight, layout.bottom() + 0.5f) << p;
      layout.placed(id, s.maxHeight);
    }
  }
}

TEST(TextFit, PathsLoseTheirFrontFoldersFirst) {
  auto chars = [](const std::string& s) { return static_cast<float>(s.size()); };
  EXPECT_EQ(elidePathFront("assets/demo/clean/0000", 40, chars), "assets/demo/clean/0000");
  EXPECT_EQ(elidePathFront("/tmp/dtf_viewer_test_data/scenes/test/0001", 25, chars), ".../scenes/test/0001");
  EXPECT_EQ(elidePathFront("/tmp/dtf_viewer_test_data/scenes/test/0001", 9, chars), ".../0001");
  EXPECT_EQ(elidePathFront("/tmp/a_very_long_frame_name", 10, chars), "...me_name");
}

// Where the shape view's camera stands, in the shape's canonical frame (+y up, front +z).
Eigen::Vector3f canonicalPosition(const render::OrbitCamera& camera) {
  const Eigen::Vector4f world = (Eigen::Vector4f() << camera.position(), 1.f).finished();
  return (canonicalToWorld().inverse() * world).head<3>();
}

TEST(ShapeCamera, StartsInFrontToTheRightAndAbove) {
  for (Category c : kCategories) {
    const Eigen::Vector3f p = canonicalPosition(shapeCameraFor(c));
    EXPECT_GT(p.z(), 0.5f * p.norm()) << categoryName(c);  // mostly in front: the lens, the screen
    EXPECT_GT(p.x(), 0.f) << categoryName(c);               // the mug's handle side
    EXPECT_GT(p.y(), 0.f) << categoryName(c);               // above
  }
}

TEST(ShapeCamera, EditingAndResettingAimAtTheShapesCategory) {
  ViewerState state;
  state.field = std::make_shared<const field::FieldWeights>(field::readFieldWeights(kAssets / "field/field.dtfw"));
  ASSERT_TRUE(editTemplate(state, Category::Laptop));
  EXPECT_TRUE(state.shapeCamera.worldToCamera().isApprox(shapeCameraFor(Category::Laptop).worldToCamera()));
  EXPECT_GT(canonicalPosition(state.shapeCamera).z(), 0.f);
  state.shapeCamera.rotate(300.f, 0.f);
  aimShapeCamera(state);
  EXPECT_TRUE(state.shapeCamera.worldToCamera().isApprox(shapeCameraFor(Category::Laptop).worldToCamera()));
}

PredictedObject prediction(Category c, float score) {
  PredictedObject p;
  p.category = p.detectedCategory = c;
  p.score = p.detectorScore = score;
  return p;
}

TEST(Detections, AreListedInScoreOrderWithNearZeroScoresFiltered) {
  ViewerState state;
  DetectionOutcome outcome;
  outcome.sceneVersion = state.sceneVersion;
  outcome.objects = {prediction(Category::Mug, 0.4f), prediction(Category::Can, 0.01f), prediction(Category::Bowl, 0.9f)};
  ASSERT_TRUE(applyDetections(state, outcome));
  ASSERT_EQ(state.predictions.size(), 3u);
  EXPECT_EQ(state.predictions[0].category, Category::Bowl);
  EXPECT_EQ(state.predictions[1].category, Category::Mug);
  EXPECT_EQ(state.predictions[2].category, Category::Can);
  EXPECT_TRUE(predictionShown(state, 0));
  EXPECT_FALSE(predictionShown(state, 2));
  EXPECT_EQ(hiddenPredictions(state), 1);
  selectPrediction(state, 2);  // the selected one shows whatever its score
  EXPECT_TRUE(predictionShown(state, 2));
  selectPrediction(state, -1);
  state.minListedScore = 0.f;
  EXPECT_EQ(hiddenPredictions(state), 0);
}

TEST(ViewerOptions, SelectBeyondTheObjectsIsAnErrorNamingTheCount) {
  DTF_DEMO_VIEWER_OPTIONS(options);
  options.select = 99;
  ViewerApp app(options);
  const std::string& error = app.state().error;
  EXPECT_NE(error.find("--select 99"), std::string::npos) << error;
  EXPECT_NE(error.find("6 ground-truth object(s) (0..5)"), std::string::npos) << error;
  options.select = 5;
  EXPECT_EQ(ViewerApp(options).state().selected, 5);
}

// The rectangle of the ImGui window `name` after the last frame (empty when it was not drawn).
ImRect windowRect(const char* name) {
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  if (!w || !w->WasActive) return {};
  return w->Rect();
}

// Each panel drawn, inside the window, and clear of the others.
void expectApart(const std::vector<std::string>& panels, Size size) {
  const ImRect screen(0, 0, static_cast<float>(size.width), static_cast<float>(size.height));
  for (size_t a = 0; a < panels.size(); ++a) {
    const ImRect ra = windowRect(panels[a].c_str());
    EXPECT_GT(ra.GetArea(), 0.f) << panels[a] << " not drawn";
    EXPECT_TRUE(screen.Contains(ra)) << panels[a] << " reaches outside the window";
    for (size_t b = a + 1; b < panels.size(); ++b)
      EXPECT_FALSE(ra.Overlaps(windowRect(panels[b].c_str()))) << panels[a] << " overlaps " << panels[b];
  }
}

// The demo frame with six detections of fixed scores and poses (the ground truth's, moved 1 cm;
// one barely scored), so that the pictures do not depend on the detector's arithmetic or timing.
void showFixedDetections(ViewerApp& app) {
  ViewerState& state = app.state();
  DetectionOutcome outcome;
  outcome.sceneVersion = state.sceneVersion;
  const float scores[] = {0.62f, 0.97f, 0.02f, 0.88f, 0.75f, 0.91f};
  const auto& truth = state.scene->groundTruth;
  for (size_t k = 0; k < truth.size(); ++k) {
    PredictedObject p = prediction(truth[k].category, scores[k % 6]);
    p.pose = truth[k].pose;
    p.pose.t.x() += 0.01;
    // The code of the category's first training instance: a plausible shape, fixed.
    const std::vector<int> instances = state.field->instancesOf(truth[k].category);
    if (!instances.empty()) {
      const auto v = state.field->deformCodes.row(instances.front());
      p.deformCode.assign(v.data(), v.data() + v.size());
    }
    p.meshPending = true;
    outcome.objects.push_back(p);
  }
  matchToGroundTruth(outcome.objects, truth);
  outcome.seconds = 0.25;
  ASSERT_TRUE(applyDetections(state, outcome));
  for (size_t k = 0; k < state.predictions.size(); ++k) updateShapes(state, 0.f);
}

class ViewerLayoutAtSize : public ::testing::TestWithParam<Size> {};

TEST_P(ViewerLayoutAtSize, PanelsFitWithoutOverlapAndLookRight) {
  DTF_REQUIRE_GL();
  const Size size = GetParam();
  auto host = makeHeadlessHost(size.width, size.height);
  SceneView scene;
  DTF_DEMO_VIEWER_OPTIONS(options);
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  ASSERT_TRUE(app.state().field);
  ASSERT_EQ(app.state().scene->groundTruth.size(), 6u);
  showFixedDetections(app);
  app.state().showPoints = false;  // 300k points of noise would make each baseline a megabyte or more
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));

  expectApart({"Scene", "Frame", "Image", "Objects"}, size);
  // Default tolerance (golden_image.h): mean |difference| <= 1, <= 1% of pixels off by > 16.
  render::test::expectMatchesGolden(host->renderer().readColor(),
                                    "viewer_layout_" + std::to_string(size.width) + "x" + std::to_string(size.height));
}

INSTANTIATE_TEST_SUITE_P(Sizes, ViewerLayoutAtSize, ::testing::ValuesIn(kSizes), [](const auto& info) {
  return std::to_string(info.param.width) + "x" + std::to_string(info.param.height);
});

// Every panel open at the smallest size: the two columns share the height, none overlaps.
TEST(ViewerLayout, AllPanelsOpenAt800x600DoNotOverlap) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(800, 600);
  SceneView scene;
  DTF_DEMO_VIEWER_OPTIONS(options);
  options.panels = {"scene", "frame", "image", "objects", "editor", "interp", "export"};
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  showFixedDetections(app);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  expectApart({"Scene", "Frame", "Latent code", "Export", "Image", "Interpolation", "Objects"}, {800, 600});
}

// Dragging a panel by its title bar hands the layout to the user: the panel stays where dropped.
TEST(ViewerLayout, DraggingAPanelStopsTheArranging) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(800, 600);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;
  ViewerApp app(options);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  const ImRect before = windowRect("Scene");
  ASSERT_TRUE(app.state().layout.arrange);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(before.Min.x + 120, before.Min.y + 8);  // on the title bar, clear of its buttons
  ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  io.MouseDown[0] = true;
  ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  for (int i = 1; i <= 4; ++i) {
    io.MousePos = ImVec2(before.Min.x + 120 + 30 * i, before.Min.y + 8 + 40 * i);
    ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  }
  io.MouseDown[0] = false;
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  EXPECT_FALSE(app.state().layout.arrange);
  EXPECT_GT(windowRect("Scene").Min.y, before.Min.y + 60);
}

// --view shape with nothing chosen: no empty cube, but what to do, and the code editor's panel.
TEST(ViewerLayout, AnEmptyShapeViewSaysWhatToDo) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(800, 600);
  SceneView scene;
  DTF_DEMO_VIEWER_OPTIONS(options);
  options.view = "shape";
  ViewerApp app(options);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  EXPECT_GT(windowRect("##empty shape view").GetArea(), 0.f);
  EXPECT_GT(windowRect("Latent code").GetArea(), 0.f);
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_shape_view_empty");
}

}  // namespace
}  // namespace dtf::viewer

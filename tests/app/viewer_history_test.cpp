// Undo / redo of the shape edits (app/viewer/edit_history.h): entries as the app observes the
// state once per frame, a slider drag as one entry, the redo tail dropped by a new edit, the bound,
// detections' codes, the scripted --edit-steps / --undo, and the History panel's picture.
#include <gtest/gtest.h>

#include "../render/gl_test_context.h"
#include "../render/golden_image.h"
#include "app/viewer/edit_script.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_host.h"

namespace dtf::viewer {
namespace {

const std::shared_ptr<const field::FieldWeights>& shippedWeights() {
  static const auto w = std::make_shared<const field::FieldWeights>(
      field::readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw"));
  return w;
}

// A state with the code editor on the mug template, its first observation taken.
ViewerState mugEditor() {
  ViewerState state;
  state.field = shippedWeights();
  EXPECT_TRUE(editTemplate(state, Category::Mug));
  state.history.observe(state, false);
  return state;
}

TEST(EditHistory, EditUndoRedoAndANewEditDropsTheRedoTail) {
  ViewerState state = mugEditor();
  const std::vector<float> start = state.editor.code();
  EXPECT_EQ(state.history.undoDepth(), 0);
  EXPECT_FALSE(state.history.undo(state));

  state.editor.setCoefficient(0, 1.5f);
  state.history.observe(state, false);
  const std::vector<float> first = state.editor.code();
  state.editor.setTemplateCategory(Category::Bowl);
  state.history.observe(state, false);
  state.history.observe(state, false);  // nothing changed: no entry
  ASSERT_EQ(state.history.undoDepth(), 2);
  EXPECT_EQ(state.history.name(1), "PC 1 = 1.50");
  EXPECT_EQ(state.history.name(2), "template g: bowl");
  EXPECT_EQ(state.history.undoName(), "template g: bowl");

  ASSERT_TRUE(state.history.undo(state));
  EXPECT_EQ(state.editor.templateCategory(), Category::Mug);
  EXPECT_EQ(state.editor.code(), first);
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_EQ(state.editor.code(), start);
  EXPECT_EQ(state.history.redoDepth(), 2);
  state.history.observe(state, false);  // an undo is not an edit
  EXPECT_EQ(state.history.redoDepth(), 2);
  ASSERT_TRUE(state.history.redo(state));
  EXPECT_EQ(state.editor.code(), first);
  EXPECT_EQ(state.history.redoName(), "template g: bowl");

  // A new edit after an undo: the template switch can no longer be redone.
  state.editor.setCoefficient(1, -1.f);
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoDepth(), 2);
  EXPECT_EQ(state.history.redoDepth(), 0);
  EXPECT_FALSE(state.history.redo(state));
  EXPECT_EQ(state.history.name(2), "PC 2 = -1.00");
  // Jump to the start and back to the end.
  ASSERT_TRUE(state.history.jumpTo(state, 0));
  EXPECT_EQ(state.editor.code(), start);
  ASSERT_TRUE(state.history.jumpTo(state, 2));
  EXPECT_NEAR(state.editor.coefficients()[1], -1.f, 1e-4f);
}

TEST(EditHistory, ASliderDragFromPressToReleaseIsOneEntry) {
  ViewerState state = mugEditor();
  const std::vector<float> start = state.editor.code();
  // Frames while the slider is held: the code follows the pointer, the history waits.
  for (int i = 1; i <= 10; ++i) {
    state.editor.setCoefficient(0, 0.2f * static_cast<float>(i));
    state.history.observe(state, /*gestureActive=*/true);
  }
  EXPECT_EQ(state.history.undoDepth(), 0);
  state.history.observe(state, false);  // released
  ASSERT_EQ(state.history.undoDepth(), 1);
  EXPECT_EQ(state.history.name(1), "PC 1 = 2.00");
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_EQ(state.editor.code(), start);  // back to before the press, not to a step of the drag
}

TEST(EditHistory, EditorTargetsInterpolationAndAPlayingTAreHandled) {
  ViewerState state = mugEditor();
  ASSERT_TRUE(editTemplate(state, Category::Laptop));
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoName(), "edit the laptop template");
  state.editor = CodeEditor{};  // the editor's Close button
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoName(), "close the editor");
  ASSERT_TRUE(state.history.undo(state));
  ASSERT_TRUE(state.editor.active());
  EXPECT_EQ(state.editor.category(), Category::Laptop);
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_EQ(state.editor.category(), Category::Mug);

  ASSERT_TRUE(startInterpolation(state, "mug,bowl,0.2"));
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoName(), "interpolate mug template - bowl template");
  state.interpolation.setT(0.7f);
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoName(), "interpolation t = 0.70");
  const int depth = state.history.undoDepth();
  state.interpolation.playing = true;  // t moves by itself: no entries
  for (int i = 0; i < 5; ++i) {
    state.interpolation.advance(0.1f);
    state.history.observe(state, false);
  }
  EXPECT_EQ(state.history.undoDepth(), depth);
  state.interpolation.playing = false;
  state.interpolation.speed = 1.2f;
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoName(), "interpolation speed 1.20 /s");
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_FLOAT_EQ(state.interpolation.speed, 0.4f);
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_FLOAT_EQ(state.interpolation.t(), 0.2f);
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_FALSE(state.interpolation.ready());
}

TEST(EditHistory, IsBoundedTheOldestEntriesGo) {
  ViewerState state = mugEditor();
  const int n = EditHistory::kMaxEntries + 25;
  for (int i = 1; i <= n; ++i) {
    state.editor.setCoefficient(0, 0.01f * static_cast<float>(i));
    state.history.observe(state, false);
  }
  EXPECT_EQ(state.history.undoDepth(), EditHistory::kMaxEntries);
  EXPECT_EQ(state.history.name(0), "start");
  while (state.history.undo(state)) {
  }
  // The oldest position kept is after the 25th edit.
  EXPECT_NEAR(state.editor.coefficients()[0], 0.25f, 1e-3f);
}

TEST(EditHistory, UndoingADetectionsCodeEditRestoresTheDetectionAndNewDetectionsForgetIt) {
  ViewerState state;
  state.field = shippedWeights();
  const auto& w = *state.field;
  DetectionOutcome outcome;
  outcome.sceneVersion = state.sceneVersion;
  outcome.objects.resize(2);
  for (size_t k = 0; k < 2; ++k) {
    outcome.objects[k].category = Category::Mug;
    outcome.objects[k].score = 0.9f - 0.1f * static_cast<float>(k);
    outcome.objects[k].deformCode.assign(static_cast<size_t>(w.deformNet.codeDim), 0.f);
  }
  ASSERT_TRUE(applyDetections(state, outcome));
  state.history.observe(state, false);
  ASSERT_TRUE(editPrediction(state, 1));
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoName(), "edit object 1");
  const std::vector<float> predicted = state.predictions[1].deformCode;
  state.editor.setCoefficient(0, 2.f);
  state.history.observe(state, false);
  // The editor writes its code into the detection once re-meshed: part of that entry.
  state.editor.shape.options.fineResolution = 32;
  updateShapes(state, 0.f);
  ASSERT_NE(state.predictions[1].deformCode, predicted);
  state.history.observe(state, false);
  EXPECT_EQ(state.history.undoDepth(), 2);
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_EQ(state.predictions[1].deformCode, predicted);
  EXPECT_EQ(state.editor.code(), predicted);
  ASSERT_TRUE(state.history.undo(state));
  EXPECT_FALSE(state.editor.active());
  ASSERT_TRUE(state.history.redo(state));
  EXPECT_EQ(state.editor.prediction(), 1);
  // New detections: "object 1" would be another object now.
  ASSERT_TRUE(applyDetections(state, outcome));
  EXPECT_EQ(state.history.undoDepth(), 0);
  EXPECT_EQ(state.history.redoDepth(), 0);
}

TEST(EditScript, StepsAreEntriesUndoLeavesThemToRedoAndBadStepsAreErrors) {
  ViewerState state;
  state.field = shippedWeights();
  ASSERT_TRUE(editTemplate(state, Category::Mug));
  runEditSteps(state, {"pc1=1.5", "pc2=-1", "template=bowl", "v0=0.25"}, 1);
  EXPECT_TRUE(state.error.empty()) << state.error;
  EXPECT_EQ(state.history.undoDepth(), 3);
  EXPECT_EQ(state.history.redoDepth(), 1);
  EXPECT_EQ(state.history.redoName(), "v[0] = 0.250");
  EXPECT_EQ(state.editor.templateCategory(), Category::Bowl);
  for (const char* bad : {"pc0=1", "pc99=1", "pc1=x", "template=chair", "t=0.5", "frobnicate"}) {
    state.error.clear();
    runEditSteps(state, {bad}, 0);
    EXPECT_NE(state.error.find(bad), std::string::npos) << bad << ": " << state.error;
  }
  state.error.clear();
  runEditSteps(state, {}, 9);
  EXPECT_NE(state.error.find("--undo 9"), std::string::npos) << state.error;
}

// The History panel after four scripted edits and one undo (the undone entry greyed) beside the
// code editor. Default tolerance (golden_image.h).
TEST(ViewerApp, HistoryPanelLooksRight) {
  DTF_REQUIRE_GL();
  auto host = makeHeadlessHost(800, 500);
  SceneView scene;
  ViewerOptions options;
  options.noDemo = true;
  options.edit = "mug";
  options.editSteps = {"pc1=1.5", "pc2=-1", "template=bowl", "pc1=-0.5"};
  options.undo = 1;
  options.panels = {"editor", "history"};
  ViewerApp app(options);
  ASSERT_TRUE(app.state().error.empty()) << app.state().error;
  EXPECT_EQ(app.state().history.undoDepth(), 3);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(app.frame(*host, scene, 1.f / 60.f));
  EXPECT_EQ(app.state().history.undoDepth(), 3);  // drawing frames adds no entry
  render::test::expectMatchesGolden(host->renderer().readColor(), "viewer_history");
}

}  // namespace
}  // namespace dtf::viewer

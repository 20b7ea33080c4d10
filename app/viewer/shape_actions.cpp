#include "app/viewer/shape_actions.h"

#include <algorithm>
#include <sstream>

#include "core/common/error.h"
#include "core/field/field_mesh.h"

namespace dtf::viewer {
namespace {

// The editor and the interpolation need the field's weights; without them say why, once.
bool requireField(ViewerState& state) {
  if (state.field) return true;
  state.error = state.fieldStatus.empty() ? "No field weights (assets/field/field.dtfw) loaded." : state.fieldStatus;
  return false;
}

}  // namespace

bool applyDetections(ViewerState& state, DetectionOutcome outcome) {
  if (outcome.sceneVersion != state.sceneVersion) return false;
  if (!outcome.error.empty()) {
    state.error = outcome.error;
    state.detectStatus = "Detect failed.";
    return false;
  }
  state.predictions = std::move(outcome.objects);
  state.leftOutDetections = std::move(outcome.leftOut);
  std::stable_sort(state.predictions.begin(), state.predictions.end(),
                   [](const PredictedObject& a, const PredictedObject& b) { return a.score > b.score; });
  ++state.predictionsVersion;
  state.selectedPrediction = -1;
  if (state.editor.prediction() >= 0) state.editor = CodeEditor{};
  state.history.forgetPredictions();
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << state.predictions.size() << " object(s) in " << outcome.seconds << " s";
  if (outcome.loadSeconds > 0.05) s << " (+" << outcome.loadSeconds << " s loading models)";
  if (outcome.droppedAsDistractors > 0) s << "; " << outcome.droppedAsDistractors << " dropped as distractors";
  if (outcome.droppedOther > 0) s << "; " << outcome.droppedOther << " without enough depth";
  state.detectStatus = s.str();
  return true;
}

bool predictionShown(const ViewerState& state, size_t k) {
  return k < state.predictions.size() &&
         (state.predictions[k].score >= state.minListedScore || static_cast<int>(k) == state.selectedPrediction);
}

int hiddenPredictions(const ViewerState& state) {
  int n = 0;
  for (size_t k = 0; k < state.predictions.size(); ++k) n += !predictionShown(state, k);
  return n;
}

void clearPredictions(ViewerState& state) {
  state.predictions.clear();
  state.leftOutDetections.clear();
  ++state.predictionsVersion;
  state.selectedPrediction = -1;
  state.detectStatus.clear();
  if (state.editor.prediction() >= 0) state.editor = CodeEditor{};
  state.history.forgetPredictions();
}

void selectPrediction(ViewerState& state, int k) {
  state.selectedPrediction = k >= 0 && k < static_cast<int>(state.predictions.size()) ? k : -1;
}

bool editPrediction(ViewerState& state, int k) {
  if (!requireField(state)) return false;
  if (k < 0 || k >= static_cast<int>(state.predictions.size())) return false;
  selectPrediction(state, k);
  const PredictedObject& p = state.predictions[static_cast<size_t>(k)];
  state.editor.begin(*state.field, p.category, p.deformCode, k);
  state.shapeSource = ShapeSource::Editor;
  aimShapeCamera(state);
  return true;
}

bool editTemplate(ViewerState& state, Category category) {
  if (!requireField(state)) return false;
  state.editor.begin(*state.field, category, {}, -1);
  state.shapeSource = ShapeSource::Editor;
  aimShapeCamera(state);
  return true;
}

void applyEditorToPrediction(ViewerState& state) {
  const int k = state.editor.prediction();
  if (k < 0 || k >= static_cast<int>(state.predictions.size()) || state.editor.shape.mesh().empty()) return;
  PredictedObject& p = state.predictions[static_cast<size_t>(k)];
  p.mesh = state.editor.shape.mesh();
  p.mesh.colors.clear();  // the scene colours objects by their box
  p.deformCode = state.editor.code();
  ++state.predictionsVersion;
}

bool startInterpolation(ViewerState& state, const std::string& spec) {
  if (!requireField(state)) return false;
  try {
    std::vector<std::string> parts;
    std::stringstream in(spec);
    for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
    if (parts.size() < 2 || parts.size() > 3) throw InputError("--interp " + spec, "expected A,B or A,B,T");
    float t = 0.5f;
    if (parts.size() == 3) {
      size_t used = 0;
      try {
        t = std::stof(parts[2], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != parts[2].size() || !(t >= 0.f && t <= 1.f))
        throw InputError("--interp " + spec, "T must be a number in [0, 1], got '" + parts[2] + "'");
    }
    // "mesh": the fit of the user's mesh (user_mesh.h).
    auto endpoint = [&](const std::string& name) {
      if (name != "mesh") return resolveEndpoint(name, *state.field, state.predictions);
      if (std::optional<CodeEndpoint> e = userMeshEndpoint(state)) return *e;
      throw InputError("--interp " + spec, "'mesh' is the fit of a mesh of your own: open one first (--mesh FILE)");
    };
    state.interpolation.setEndpoints(endpoint(parts[0]), endpoint(parts[1]));
    state.interpolation.setT(t);
  } catch (const InputError& e) {
    state.error = e.what();
    return false;
  }
  state.shapeSource = ShapeSource::Interpolation;
  state.viewMode = ViewMode::Shape;
  aimShapeCamera(state);
  return true;
}

std::optional<Category> shownShapeCategory(const ViewerState& state) {
  if (state.shapeSource == ShapeSource::Editor && state.editor.active()) return state.editor.category();
  if (state.shapeSource == ShapeSource::Interpolation && state.interpolation.ready()) return state.interpolation.a().code.category;
  return std::nullopt;
}

void aimShapeCamera(ViewerState& state) { state.shapeCamera = shapeCameraFor(shownShapeCategory(state).value_or(Category::Mug)); }

void updateShapes(ViewerState& state, float deltaSeconds) {
  if (!state.field) return;
  // One pending detection mesh per frame, so the window stays responsive while they appear.
  for (PredictedObject& p : state.predictions) {
    if (!p.meshPending) continue;
    p.meshPending = false;
    try {
      const field::FieldEvaluator f(*state.field, field::deformedTemplate(*state.field, p.category, p.deformCode));
      p.mesh = field::extractShapeMesh(f, {kDetectionMeshResolution, true, 1.5f, 2, true});
    } catch (const InputError& e) {
      state.error = e.what();
    }
    ++state.predictionsVersion;
    break;
  }
  state.interpolation.advance(deltaSeconds);
  try {
    if (state.editor.active() && state.editor.shape.update(*state.field, state.interacting))
      if (!state.interacting) applyEditorToPrediction(state);
    if (state.interpolation.ready()) state.interpolation.shape.update(*state.field, state.interacting || state.interpolation.playing);
  } catch (const InputError& e) {
    state.error = e.what();
    state.editor = CodeEditor{};
  }
}

}  // namespace dtf::viewer

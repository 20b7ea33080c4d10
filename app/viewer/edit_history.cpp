#include "app/viewer/edit_history.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/viewer/shape_actions.h"
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {
namespace {

bool sameCode(const field::ShapeCode& a, const field::ShapeCode& b) {
  return a.category == b.category && a.deformed == b.deformed && a.templateCode == b.templateCode && a.deformCode == b.deformCode;
}
bool sameEndpoint(const CodeEndpoint& a, const CodeEndpoint& b) { return a.label == b.label && sameCode(a.code, b.code); }

// Which object or template the editor is on (a change of it re-begins the editor).
bool sameEditorTarget(const EditSnapshot::Editor& a, const EditSnapshot::Editor& b) {
  return a.active == b.active && (!a.active || (a.prediction == b.prediction && a.category == b.category && a.start == b.start));
}
bool sameEditor(const EditSnapshot::Editor& a, const EditSnapshot::Editor& b) {
  return sameEditorTarget(a, b) && (!a.active || (a.templateCategory == b.templateCategory && a.code == b.code));
}
bool sameEndpoints(const EditSnapshot::Interpolation& a, const EditSnapshot::Interpolation& b) {
  return a.ready == b.ready && (!a.ready || (sameEndpoint(a.a, b.a) && sameEndpoint(a.b, b.b)));
}
bool sameInterpolation(const EditSnapshot::Interpolation& a, const EditSnapshot::Interpolation& b) {
  return sameEndpoints(a, b) && a.t == b.t && a.speed == b.speed;
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// The one PCA slider (else the one raw value) that moved, named with its new value.
std::string describeCodeChange(const std::vector<float>& before, const std::vector<float>& after, const CodePca& pca) {
  if (before.size() == after.size() && pca.components() > 0 && pca.mean.size() == static_cast<long>(after.size())) {
    const std::vector<float> a = pca.coefficients(before), b = pca.coefficients(after);
    int moved = -1, count = 0;
    for (size_t k = 0; k < a.size(); ++k)
      if (std::abs(a[k] - b[k]) > 1e-3f) moved = static_cast<int>(k), ++count;
    if (count == 1) return "PC " + std::to_string(moved + 1) + format(" = %.2f", b[static_cast<size_t>(moved)]);
  }
  int moved = -1, count = 0;
  for (size_t i = 0; i < std::min(before.size(), after.size()); ++i)
    if (before[i] != after[i]) moved = static_cast<int>(i), ++count;
  if (count == 1) return "v[" + std::to_string(moved) + "]" + format(" = %.3f", after[static_cast<size_t>(moved)]);
  return "code";
}

void resetEditor(CodeEditor& editor) {
  const LiveShapeOptions options = editor.shape.options;
  editor = CodeEditor{};
  editor.shape.options = options;
}

}  // namespace

EditSnapshot captureEdits(const ViewerState& state) {
  EditSnapshot s;
  const CodeEditor& e = state.editor;
  s.editor.active = e.active();
  if (s.editor.active) {
    s.editor.category = e.category();
    s.editor.templateCategory = e.templateCategory();
    s.editor.prediction = e.prediction();
    s.editor.start = e.startCode();
    s.editor.code = e.code();
  }
  const Interpolation& in = state.interpolation;
  s.interpolation.ready = in.ready();
  if (in.ready()) {
    s.interpolation.a = in.a();
    s.interpolation.b = in.b();
  }
  s.interpolation.t = in.t();
  s.interpolation.speed = in.speed;
  for (const PredictedObject& p : state.predictions) s.predictionCodes.push_back(p.deformCode);
  return s;
}

void restoreEdits(ViewerState& state, const EditSnapshot& s) {
  // The detections' codes first: re-opening the editor on one starts from its snapshot's code.
  const size_t n = std::min(s.predictionCodes.size(), state.predictions.size());
  for (size_t k = 0; k < n; ++k) {
    PredictedObject& p = state.predictions[k];
    if (p.deformCode == s.predictionCodes[k]) continue;
    p.deformCode = s.predictionCodes[k];
    p.meshPending = true;  // updateShapes re-meshes it
    ++state.predictionsVersion;
  }
  const EditSnapshot::Editor& e = s.editor;
  CodeEditor& editor = state.editor;
  if (!e.active) {
    if (editor.active()) resetEditor(editor);
  } else if (state.field && e.prediction < static_cast<int>(state.predictions.size())) {
    if (!sameEditorTarget(captureEdits(state).editor, e)) {
      editor.begin(*state.field, e.category, e.start, e.prediction);
      if (e.prediction >= 0) selectPrediction(state, e.prediction);
      state.shapeSource = ShapeSource::Editor;
      aimShapeCamera(state);
    }
    editor.restore(e.code, e.templateCategory);
  }
  const EditSnapshot::Interpolation& i = s.interpolation;
  Interpolation& in = state.interpolation;
  if (!i.ready) {
    if (in.ready()) {
      const LiveShapeOptions options = in.shape.options;
      in = Interpolation{};
      in.shape.options = options;
    }
  } else if (!sameEndpoints(captureEdits(state).interpolation, i)) {
    in.setEndpoints(i.a, i.b);
    state.shapeSource = ShapeSource::Interpolation;
    aimShapeCamera(state);
  }
  in.setT(i.t);
  in.speed = i.speed;
}

std::string describeEdit(const EditSnapshot& before, const EditSnapshot& after, const ViewerState& state) {
  std::vector<std::string> parts;
  const EditSnapshot::Editor &e0 = before.editor, &e1 = after.editor;
  if (!sameEditorTarget(e0, e1)) {
    if (!e1.active)
      parts.push_back("close the editor");
    else
      parts.push_back(e1.prediction >= 0 ? "edit object " + std::to_string(e1.prediction) : "edit the " + categoryName(e1.category) + " template");
  } else if (e1.active) {
    if (e0.templateCategory != e1.templateCategory) parts.push_back("template g: " + categoryName(e1.templateCategory));
    if (e0.code != e1.code)
      parts.push_back(e1.code == e1.start ? "reset the code" : describeCodeChange(e0.code, e1.code, state.editor.pca()));
  }
  const EditSnapshot::Interpolation &i0 = before.interpolation, &i1 = after.interpolation;
  if (!sameEndpoints(i0, i1)) {
    parts.push_back(i1.ready ? "interpolate " + i1.a.label + " - " + i1.b.label : "interpolation cleared");
  } else {
    if (i0.t != i1.t) parts.push_back(format("interpolation t = %.2f", i1.t));
    if (i0.speed != i1.speed) parts.push_back(format("interpolation speed %.2f /s", i1.speed));
  }
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

void EditHistory::observe(ViewerState& state, bool gestureActive) {
  if (!seen_) {
    clear();
    seenState_ = captureEdits(state);
    states_ = {seenState_};
    names_ = {"start"};
    seen_ = true;
    return;
  }
  if (gestureActive) return;  // compared with the state before the drag once it ends
  EditSnapshot now = captureEdits(state);
  // A playing interpolation moves t every frame: that is not an edit; where it stops belongs to
  // the current position.
  if (state.interpolation.playing) {
    now.interpolation.t = seenState_.interpolation.t;
  } else if (seenPlaying_) {
    states_[static_cast<size_t>(position_)].interpolation.t = seenState_.interpolation.t = now.interpolation.t;
  }
  seenPlaying_ = state.interpolation.playing;
  if (sameEditor(now.editor, seenState_.editor) && sameInterpolation(now.interpolation, seenState_.interpolation)) {
    // At most the detections' codes changed: the editor writing its code back once re-meshed,
    // or new detections. Part of the current position, not an edit of its own.
    if (now.predictionCodes != seenState_.predictionCodes) states_[static_cast<size_t>(position_)].predictionCodes = now.predictionCodes;
    seenState_ = std::move(now);
    return;
  }
  std::string what = describeEdit(seenState_, now, state);
  states_.resize(static_cast<size_t>(position_) + 1);
  names_.resize(static_cast<size_t>(position_) + 1);
  states_.push_back(now);
  names_.push_back(std::move(what));
  ++position_;
  if (static_cast<int>(states_.size()) > kMaxEntries + 1) {
    states_.erase(states_.begin());
    names_.erase(names_.begin());
    names_[0] = "start";
    --position_;
  }
  seenState_ = std::move(now);
}

void EditHistory::restore(ViewerState& state, int position) {
  position_ = position;
  restoreEdits(state, states_[static_cast<size_t>(position)]);
  seenState_ = captureEdits(state);
}

bool EditHistory::undo(ViewerState& state) {
  if (!seen_ || position_ == 0) return false;
  restore(state, position_ - 1);
  return true;
}

bool EditHistory::redo(ViewerState& state) {
  if (!seen_ || redoDepth() <= 0) return false;
  restore(state, position_ + 1);
  return true;
}

bool EditHistory::jumpTo(ViewerState& state, int position) {
  if (!seen_ || position < 0 || position >= size() || position == position_) return false;
  restore(state, position);
  return true;
}

void EditHistory::forgetPredictions() {
  for (const EditSnapshot& s : states_)
    if (s.editor.prediction >= 0 || !s.predictionCodes.empty()) {
      clear();
      return;
    }
}

void EditHistory::clear() {
  states_.clear();
  names_.clear();
  position_ = 0;
  seen_ = false;
}

}  // namespace dtf::viewer

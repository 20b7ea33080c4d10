// Undo / redo of the shape edits: the code editor's code, template and object ("edit object K",
// a template, closed), the interpolation's endpoints, t and speed, and the detections' codes the
// editor wrote back. The history does not ask the panels to report edits: once per frame it
// compares what it saw last with the state and, when they differ and no widget is held (a slider
// drag is one entry, from press to release), keeps the new state as one entry named after what
// changed. Undo and redo put a kept state back. Bounded to kMaxEntries, the oldest dropped.
#pragma once
#include <string>
#include <vector>

#include "app/viewer/interpolation.h"
#include "core/common/category.h"

namespace dtf::viewer {

struct ViewerState;

// What one history position holds.
struct EditSnapshot {
  struct Editor {
    bool active = false;
    Category category = Category::Bottle, templateCategory = Category::Bottle;
    int prediction = -1;
    std::vector<float> start, code;
  } editor;
  struct Interpolation {
    bool ready = false;
    CodeEndpoint a, b;
    float t = 0.5f, speed = 0.4f;
  } interpolation;
  std::vector<std::vector<float>> predictionCodes;  // each detection's v, in table order
};

EditSnapshot captureEdits(const ViewerState& state);
// Puts `s` into the state: the editor re-opened on its object or template (or closed), the
// interpolation's endpoints and t, the detections' codes (their meshes re-made).
void restoreEdits(ViewerState& state, const EditSnapshot& s);
// What changed from `before` to `after`, in a few words ("PC 2 = 1.50", "template g: bowl",
// "edit object 1", "interpolation t = 0.30"); empty when nothing the history keeps changed.
std::string describeEdit(const EditSnapshot& before, const EditSnapshot& after, const ViewerState& state);

class EditHistory {
 public:
  static constexpr int kMaxEntries = 200;

  // Once per frame, after the UI: keeps a changed state as a new entry (dropping the redo tail)
  // unless `gestureActive` (a widget is held: the drag goes on). The first call only looks.
  void observe(ViewerState& state, bool gestureActive);
  bool undo(ViewerState& state);
  bool redo(ViewerState& state);
  // To position p: 0 is the start, entry i (1-based) the state after it.
  bool jumpTo(ViewerState& state, int position);
  // The detections were replaced (Detect, another frame): positions that name a detection by its
  // number would now point at another object, so the history starts again when any does.
  void forgetPredictions();
  void clear();

  int undoDepth() const { return position_; }
  int redoDepth() const { return states_.empty() ? 0 : static_cast<int>(states_.size()) - 1 - position_; }
  int position() const { return position_; }
  // Entries: names(0) is "start", names(i) what entry i changed.
  int size() const { return static_cast<int>(states_.size()); }
  const std::string& name(int position) const { return names_[static_cast<size_t>(position)]; }
  std::string undoName() const { return undoDepth() > 0 ? name(position_) : std::string(); }
  std::string redoName() const { return redoDepth() > 0 ? name(position_ + 1) : std::string(); }

 private:
  void restore(ViewerState& state, int position);
  std::vector<EditSnapshot> states_;
  std::vector<std::string> names_;
  int position_ = 0;
  bool seen_ = false;  // seenState_ holds what the last observe saw (or a restore left)
  EditSnapshot seenState_;
  bool seenPlaying_ = false;  // the interpolation was playing at the last observe
};

}  // namespace dtf::viewer

// `--state-out FILE`: the viewer's state as one JSON object, rewritten (atomically) after every
// frame in which it changed, so that a test driving the real window with X input events can see
// what the input did: the open frame, the view, the selection, the detections, the code editor,
// the cameras, the clicks seen. Every field is written by stateReportJson (one line each; add
// yours there). "frame" is the render loop's count when it was written.
#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// What the report holds (without "frame", which changes every frame). With the window's size (ImGui
// points) it also gives where each object's centre shows in the scene view.
nlohmann::json stateReportJson(const ViewerState& state, float viewWidth = 0, float viewHeight = 0);

class StateReporter {
 public:
  explicit StateReporter(std::filesystem::path file = {}) : file_(std::move(file)) {}
  bool enabled() const { return !file_.empty(); }
  // Writes the report when it differs from the last one written (or on the first call); throws
  // InputError naming the file when it cannot be written. Returns whether it wrote.
  bool write(const ViewerState& state, bool detecting);

 private:
  std::filesystem::path file_;
  std::string last_;
};

}  // namespace dtf::viewer

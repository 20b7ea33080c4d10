// Opening and stepping frames: the viewer's state changes that read files. Bad input never loses
// the scene on screen: the InputError's message goes to state.error (the UI shows it in a popup).
#pragma once
#include <string>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// Opens a frame prefix, a folder of frames or a data set root (frame_list.h) and shows its first
// (or named) frame; adds it to the recent files. Returns false, with state.error set, on failure.
bool openInput(ViewerState& state, const std::string& input);
// Opens the one frame of --color FILE --depth FILE (frame_list.h's captureFrameList). Returns
// false, with state.error set, on failure.
bool openCapture(ViewerState& state, const CaptureSpec& spec);
// Shows frame index + delta of the open folder (clamped). Returns false when nothing changed.
bool stepFrame(ViewerState& state, int delta);
// Selects ground-truth object k (-1: none; out of range: none).
void selectObject(ViewerState& state, int k);
// The orbit view that frames the scene: its objects (else its points) from above-left.
render::OrbitCamera cameraForScene(const FrameScene& scene);

}  // namespace dtf::viewer

// Keeping and sharing camera views: ctrl-C / ctrl-V through the clipboard, named views in the
// settings file (View > Save view as... / Views), the View menu's part for them.
#pragma once
#include <string>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// ctrl-C: the active view's camera as JSON text (camera_json.h) on the clipboard.
void copyCameraToClipboard(ViewerState& state);
// ctrl-V: restores the camera in `text`. Bad text changes nothing: the status line says what is
// wrong with it. Returns whether the camera was set.
bool pasteCamera(ViewerState& state, const char* text);

// Saves the active camera as `name` (replacing a view of that name), restores or deletes one;
// window mode writes the settings file. Return false when there is no such name (or it is blank).
bool saveNamedView(ViewerState& state, const std::string& name);
bool restoreNamedView(ViewerState& state, const std::string& name);
bool deleteNamedView(ViewerState& state, const std::string& name);

// Inside the View menu: copy / paste, "Save view as..." with a name field, and the saved views
// (click: restore; the x beside one: delete).
void drawCameraViewsMenu(ViewerState& state);

}  // namespace dtf::viewer

// The edit history in the UI (edit_history.h): the Edit menu's Undo / Redo, each naming its
// entry, and the History panel listing every entry (a click jumps there; the entries an undo
// left to redo are greyed until a new edit drops them).
#pragma once
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// Inside the main menu bar: the Edit menu.
void drawEditMenu(ViewerState& state);
// The History panel, when state.historyOpen.
void drawHistoryPanel(ViewerState& state);

}  // namespace dtf::viewer

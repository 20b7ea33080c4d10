#include "app/viewer/file_browser.h"

#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "app/viewer/frame_list.h"
#include "app/viewer/open_path.h"
#include "app/viewer/path_kinds.h"
#include "app/viewer/text_fit.h"
#include "app/viewer/ui_items.h"

namespace dtf::viewer {
namespace fs = std::filesystem;

namespace {

constexpr float kRowHeight = 38.f;   // a 48x36 thumbnail and its padding
constexpr float kIconWidth = 52.f;
constexpr float kPlacesWidth = 170.f;

// The glyph drawn where a frame shows its thumbnail, and its colour, by kind.
struct KindLook {
  const char* glyph;
  ImVec4 colour;
};
KindLook lookOf(PathKind kind) {
  switch (kind) {
    case PathKind::Folder: return {"[/]", ImVec4(0.90f, 0.80f, 0.45f, 1.f)};
    case PathKind::FrameFolder: return {"[#]", ImVec4(0.55f, 0.85f, 0.55f, 1.f)};
    case PathKind::DataSet: return {"[*]", ImVec4(0.50f, 0.80f, 0.95f, 1.f)};
    case PathKind::Frame: return {"[F]", ImVec4(0.80f, 0.80f, 0.80f, 1.f)};
    case PathKind::Capture: return {"[C]", ImVec4(0.80f, 0.80f, 0.80f, 1.f)};
    case PathKind::Mesh: return {"[^]", ImVec4(0.95f, 0.65f, 0.35f, 1.f)};
    default: return {"[?]", ImVec4(0.6f, 0.6f, 0.6f, 1.f)};
  }
}

bool isFolderKind(PathKind kind) { return kind == PathKind::Folder || kind == PathKind::FrameFolder || kind == PathKind::DataSet; }

float textWidth(const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; }

// Text in the current table cell, centred vertically in a row kRowHeight tall starting at rowY.
void cellText(float rowY, const std::string& text, bool disabled = false) {
  ImGui::SetCursorPosY(rowY + 0.5f * (kRowHeight - ImGui::GetTextLineHeight()));
  if (disabled) ImGui::TextDisabled("%s", text.c_str());
  else ImGui::TextUnformatted(text.c_str());
}

bool keyPressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), true); }

std::string plural(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace

void FileBrowserPanel::showFolder(const std::string& where) {
  std::error_code ec;
  fs::path path = fs::absolute(where.empty() ? fs::path(".") : fs::path(where), ec).lexically_normal();
  if (path.filename().empty() && path.has_parent_path() && path != path.root_path()) path = path.parent_path();
  std::string select;
  if (!fs::is_directory(path, ec)) {
    const ClassifiedPath c = classifyPath(path);
    if (c.kind != PathKind::Missing) select = fs::path(c.open).filename().string();  // a frame's prefix, a file
    path = path.parent_path();
    while (!path.empty() && path != path.root_path() && !fs::is_directory(path, ec)) path = path.parent_path();
    if (path.empty()) path = fs::current_path(ec);
  }
  folder_ = path;
  listing_ = listFolder(path);
  folderKind_ = classifyPath(path).kind;
  selected_ = -1;
  for (size_t i = 0; i < listing_.entries.size(); ++i)
    if (listing_.entries[i].name == select) selected_ = static_cast<int>(i);
  scrollToSelected_ = selected_ >= 0;
  thumbnails_.clear();
  pathInput = folder_.string();
}

bool FileBrowserPanel::activate(ViewerState& state, int k) {
  if (k < 0 || k >= static_cast<int>(listing_.entries.size())) return false;
  const BrowserEntry entry = listing_.entries[k];  // a copy: showFolder replaces the listing
  if (isFolderKind(entry.kind)) {
    showFolder(entry.open);
    return false;
  }
  const OpenOutcome outcome = openPath(state, entry.open);
  if (outcome == OpenOutcome::Browse) showFolder(entry.open);
  return outcome == OpenOutcome::Opened;
}

void FileBrowserPanel::drawPlaces(ViewerState& state) {
  auto place = [&](const char* label, const fs::path& path) {
    if (path.empty()) return;
    const bool here = path == folder_;
    if (ImGui::Selectable(label, here)) showFolder(path.string());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.string().c_str());
  };
  ImGui::TextDisabled("Places");
  std::error_code ec;
  if (const char* home = std::getenv("HOME"); home && *home) place("Home", home);
  place("Working folder", fs::current_path(ec));
  place("Demo frames", findDemoFolder());
  if (!state.framePrefix.empty()) place("Open frame's folder", fs::absolute(fs::path(state.framePrefix).parent_path(), ec));
  ImGui::Spacing();
  ImGui::TextDisabled("Recent");
  if (state.settings.recent.empty()) ImGui::TextDisabled("  (none yet)");
  const float width = ImGui::GetContentRegionAvail().x;
  for (size_t i = 0; i < state.settings.recent.size(); ++i) {
    const std::string r = state.settings.recent[i];  // a copy: showFolder may not, but be safe
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::Selectable(elidePathFront(r, width, textWidth).c_str())) showFolder(r);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.c_str());
    ImGui::PopID();
  }
}

void FileBrowserPanel::drawEntries(ViewerState& state, bool* open) {
  const int n = static_cast<int>(listing_.entries.size());
  if (!listing_.error.empty()) ImGui::TextWrapped("%s", listing_.error.c_str());
  else if (n == 0) ImGui::TextDisabled("No folders, frames or meshes here.");
  if (n == 0) return;
  // Keep the selected row in view when the keyboard moved it (rows are kRowHeight plus the
  // cell padding; the header row is one text line).
  const float pitch = kRowHeight + 2 * ImGui::GetStyle().CellPadding.y;
  if (scrollToSelected_ && selected_ >= 0) {
    const float header = ImGui::GetFrameHeight();
    const float top = header + selected_ * pitch, bottom = top + pitch, view = ImGui::GetWindowHeight();
    if (top < ImGui::GetScrollY()) ImGui::SetScrollY(top);
    else if (bottom > ImGui::GetScrollY() + view) ImGui::SetScrollY(bottom - view);
    scrollToSelected_ = false;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("entries", 5, flags)) return;
  ImGui::TableSetupColumn("##icon", ImGuiTableColumnFlags_WidthFixed, kIconWidth);
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("kind", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("frame folder").x);
  ImGui::TableSetupColumn("size", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("1023.9 MB").x);
  ImGui::TableSetupColumn("files", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("color depth mask coord meta gt").x);
  ImGui::TableHeadersRow();
  int activated = -1;
  ImGuiListClipper clipper;
  clipper.Begin(n, pitch);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const BrowserEntry& e = listing_.entries[i];
      ImGui::PushID(i);
      ImGui::TableNextRow(ImGuiTableRowFlags_None, kRowHeight);
      ImGui::TableNextColumn();
      const float rowY = ImGui::GetCursorPosY(), cellX = ImGui::GetCursorPosX();
      if (ImGui::Selectable("##row", selected_ == i, ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick,
                            ImVec2(0, kRowHeight))) {
        selected_ = i;
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) activated = i;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", e.open.c_str());
      noteItem(state.uiItems, "browser.entry." + e.name);
      // Over the row's selectable, without SameLine: a same-line item would add the selectable's
      // line height below its own top and make the row taller.
      ImGui::SetCursorPosX(cellX);
      const ImageTexture* thumbnail = e.colorFile.empty() ? nullptr : thumbnails_.get(e.colorFile, !state.timedFrames);
      if (thumbnail) {
        const float scale = std::min(48.f / thumbnail->width(), (kRowHeight - 2) / thumbnail->height());
        const ImVec2 size(thumbnail->width() * scale, thumbnail->height() * scale);
        ImGui::SetCursorPosY(rowY + 0.5f * (kRowHeight - size.y));
        ImGui::Image(thumbnail->imguiId(), size);
      } else {
        const KindLook look = lookOf(e.kind);
        ImGui::SetCursorPosY(rowY + 0.5f * (kRowHeight - ImGui::GetTextLineHeight()));
        ImGui::TextColored(look.colour, "%s", look.glyph);
      }
      ImGui::TableNextColumn();
      const KindLook look = lookOf(e.kind);
      ImGui::SetCursorPosY(rowY + 0.5f * (kRowHeight - ImGui::GetTextLineHeight()));
      if (isFolderKind(e.kind)) ImGui::TextColored(look.colour, "%s/", e.name.c_str());
      else ImGui::TextUnformatted(e.name.c_str());
      ImGui::TableNextColumn();
      cellText(rowY, pathKindName(e.kind), true);
      ImGui::TableNextColumn();
      if (!isFolderKind(e.kind)) {
        // Right-aligned, so that the units line up.
        const std::string size = formatBytes(e.bytes);
        ImGui::SetCursorPosX(ImGui::GetCursorPosX() + ImGui::GetContentRegionAvail().x - textWidth(size));
        cellText(rowY, size);
      }
      ImGui::TableNextColumn();
      cellText(rowY, e.parts, true);
      ImGui::PopID();
    }
  }
  ImGui::EndTable();
  if (activated >= 0 && activate(state, activated)) *open = false;
}

void FileBrowserPanel::draw(ViewerState& state, bool* open) {
  if (folder_.empty()) showFolder(state.framePrefix.empty() ? "." : state.framePrefix);
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const ImVec2 size(std::min(viewport->Size.x - 40.f, 900.f), std::min(viewport->Size.y - 60.f, 560.f));
  ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x + 0.5f * viewport->Size.x, viewport->Pos.y + 0.5f * viewport->Size.y + 10.f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(size, ImGuiCond_Appearing);
  if (!ImGui::Begin("Open", open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  // Breadcrumbs: Up, then the folder's components as buttons; the first ones give way to "..."
  // when the row is too narrow.
  const fs::path parent = folder_.parent_path();
  ImGui::BeginDisabled(parent.empty() || parent == folder_);
  if (ImGui::ArrowButton("##up", ImGuiDir_Up)) showFolder(parent.string());
  ImGui::EndDisabled();
  noteItem(state.uiItems, "browser.up");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Up (Backspace)");
  const auto crumbs = breadcrumbs(folder_);
  const ImGuiStyle& style = ImGui::GetStyle();
  float room = ImGui::GetContentRegionAvail().x - ImGui::GetFrameHeight() - 3 * style.ItemSpacing.x - textWidth("...");
  size_t first = crumbs.size();
  while (first > 0) {
    const float w = textWidth(crumbs[first - 1].first) + 2 * style.FramePadding.x + style.ItemSpacing.x;
    if (w > room && first < crumbs.size()) break;
    room -= w;
    --first;
  }
  if (first > 0) {
    ImGui::SameLine();
    ImGui::TextDisabled("...");
  }
  fs::path go;
  for (size_t i = first; i < crumbs.size(); ++i) {
    ImGui::SameLine();
    ImGui::PushID(static_cast<int>(i));
    const bool last = i + 1 == crumbs.size();
    if (last) ImGui::PushStyleColor(ImGuiCol_Button, style.Colors[ImGuiCol_ButtonActive]);
    if (ImGui::SmallButton(crumbs[i].first.c_str())) go = crumbs[i].second;
    if (last) ImGui::PopStyleColor();
    ImGui::PopID();
  }
  if (!go.empty()) showFolder(go.string());

  // The path field: typing a frame prefix, a folder or a mesh and Enter opens it, as the Frame
  // panel's field always did; a folder without frames is shown here instead.
  char buffer[1024];
  const size_t len = std::min(pathInput.size(), sizeof(buffer) - 1);
  std::copy_n(pathInput.c_str(), len, buffer);
  buffer[len] = 0;
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Open").x - 2 * style.FramePadding.x - style.ItemSpacing.x);
  const bool entered = ImGui::InputTextWithHint("##browser path", "a frame prefix, a folder or a mesh file; Enter opens it",
                                                buffer, sizeof(buffer), ImGuiInputTextFlags_EnterReturnsTrue);
  noteItem(state.uiItems, "browser.path");
  pathInput = buffer;
  ImGui::SameLine();
  if ((ImGui::Button("Open##typed") || entered) && !pathInput.empty()) {
    const std::string typed = pathInput;
    const OpenOutcome outcome = openPath(state, typed);
    if (outcome == OpenOutcome::Opened) *open = false;
    if (outcome == OpenOutcome::Browse) showFolder(typed);
  }

  const float footer = ImGui::GetFrameHeightWithSpacing() + style.ItemSpacing.y;
  ImGui::BeginChild("places", ImVec2(kPlacesWidth, -footer), true);
  drawPlaces(state);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("entries", ImVec2(0, -footer), true);
  const bool listFocused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
  drawEntries(state, open);
  ImGui::EndChild();

  // Keys act on the list whenever the dialog has focus and no text field takes them.
  const int n = static_cast<int>(listing_.entries.size());
  if ((listFocused || ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows)) && !ImGui::GetIO().WantTextInput && n > 0) {
    if (keyPressed(ImGuiKey_DownArrow)) selected_ = std::min(n - 1, selected_ + 1), scrollToSelected_ = true;
    if (keyPressed(ImGuiKey_UpArrow)) selected_ = std::max(0, selected_ - 1), scrollToSelected_ = true;
    if ((keyPressed(ImGuiKey_Enter) || keyPressed(ImGuiKey_KeyPadEnter)) && activate(state, selected_)) *open = false;
  }
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) && !ImGui::GetIO().WantTextInput &&
      keyPressed(ImGuiKey_Backspace) && !parent.empty() && parent != folder_)
    showFolder(parent.string());

  // Footer: what the folder holds, and the buttons.
  size_t folders = 0, frames = 0, meshes = 0;
  for (const BrowserEntry& e : listing_.entries)
    (isFolderKind(e.kind) ? folders : e.kind == PathKind::Mesh ? meshes : frames)++;
  std::string summary = plural(folders, "folder", "folders") + ", " + plural(frames, "frame", "frames") + ", " +
                        plural(meshes, "mesh", "meshes");
  if (listing_.otherFiles > 0) summary += "; " + plural(static_cast<size_t>(listing_.otherFiles), "other file", "other files");
  if (listing_.intrinsics) summary += "; camera: intrinsics.json";
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("%s", summary.c_str());
  const bool framesHere = folderKind_ == PathKind::FrameFolder || folderKind_ == PathKind::DataSet;
  const float buttons = textWidth("Open folder") + textWidth("Open") + textWidth("Cancel") + 6 * style.FramePadding.x + 2 * style.ItemSpacing.x;
  ImGui::SameLine(std::max(ImGui::GetCursorPosX(), ImGui::GetWindowContentRegionMax().x - buttons));
  ImGui::BeginDisabled(!framesHere);
  if (ImGui::Button("Open folder") && openPath(state, folder_.string()) == OpenOutcome::Opened) *open = false;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(selected_ < 0);
  if (ImGui::Button("Open") && activate(state, selected_)) *open = false;
  ImGui::EndDisabled();
  noteItem(state.uiItems, "browser.open");
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) *open = false;
  ImGui::End();
}

}  // namespace dtf::viewer

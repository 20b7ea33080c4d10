#include "app/viewer/user_mesh_panel.h"

#include <imgui.h>

#include <algorithm>

#include "app/viewer/panel_window.h"
#include "app/viewer/user_mesh.h"
#include "app/viewer/user_mesh_fit_job.h"

namespace dtf::viewer {

void UserMeshPanel::draw(ViewerState& state) {
  UserMesh& u = state.userMesh;
  if (u.file.empty()) {
    if (!ImGui::CollapsingHeader("Your own mesh")) return;
    ImGui::TextWrapped("A mesh file (.obj .ply .glb .gltf): the field's code is fitted to it, then edited like any code.");
    char buffer[1024];
    const size_t len = std::min(path.size(), sizeof(buffer) - 1);
    std::copy_n(path.c_str(), len, buffer);
    buffer[len] = 0;
    ImGui::SetNextItemWidth(-FLT_MIN);
    const bool enter = ImGui::InputText("##user-mesh-path", buffer, sizeof(buffer), ImGuiInputTextFlags_EnterReturnsTrue);
    path = buffer;
    if ((ImGui::Button("Open mesh") || enter) && !path.empty()) openUserMesh(state, path);
    ImGui::Separator();
    return;
  }
  const std::string name = std::filesystem::path(u.file).filename().string();
  ImGui::TextWrapped("Your mesh: %s (%zu triangles)", name.c_str(), u.mesh.triangles.size());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", u.file.c_str());
  int category = categoryIndex(u.category);
  std::string names;
  for (Category c : kCategories) names += categoryName(c) + '\0';
  ImGui::SetNextItemWidth(uiPx(120));
  if (ImGui::Combo("category", &category, names.c_str())) setUserMeshCategory(state, kCategories[static_cast<size_t>(category)]);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(u.categoryFromName ? "Taken from the file name; the fit deforms this category's template."
                                         : "The file name names no category: choose the one the shape is.");
  bool zUp = u.up == MeshUpAxis::Z;
  if (ImGui::Checkbox("the file is +z up", &zUp)) setUserMeshUpAxis(state, zUp ? MeshUpAxis::Z : MeshUpAxis::Y);
  int display = static_cast<int>(u.display);
  ImGui::TextUnformatted("draw it:");
  ImGui::SameLine();
  ImGui::RadioButton("edges", &display, static_cast<int>(UserMeshDisplay::Wireframe));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Its edges (a decimated copy) in grey over the fit's reconstruction.");
  ImGui::SameLine();
  ImGui::RadioButton("solid", &display, static_cast<int>(UserMeshDisplay::Solid));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Your mesh in grey instead of the reconstruction, to compare.");
  ImGui::SameLine();
  ImGui::RadioButton("no", &display, static_cast<int>(UserMeshDisplay::Hidden));
  u.display = static_cast<UserMeshDisplay>(display);
  if (u.fitting || u.fitRequested) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", u.fitStatus.c_str());
    ImGui::PopStyleColor();
  } else if (u.fitted) {
    ImGui::Text("Chamfer x1e3: %.2f", u.chamferX1e3);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Fitted code's reconstruction (%d^3) against your mesh, 1024 points a side, squared distances\n"
                        "summed both ways (the project's shape metric; two samplings of one surface give ~0.8).",
                        kUserMeshChamferResolution);
    ImGui::TextDisabled("fit: %d steps, %.1f s", u.fitSteps, u.fitMs / 1000);
    if (!editorOnUserMesh(state)) {
      if (ImGui::SmallButton("Edit the fit")) applyUserMeshFitToEditor(state);
      ImGui::SameLine();
    }
  } else {
    ImGui::TextDisabled("%s", u.fitStatus.c_str());
  }
  if (!u.fitting && !u.fitRequested && ImGui::SmallButton("Fit again")) u.fitRequested = true;
  ImGui::SameLine();
  if (ImGui::SmallButton("Close mesh")) closeUserMesh(state);
  ImGui::Separator();
}

}  // namespace dtf::viewer

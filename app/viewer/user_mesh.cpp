#include "app/viewer/user_mesh.h"

#include <algorithm>
#include <cctype>

#include "app/viewer/shape_actions.h"
#include "app/viewer/user_mesh_fit_job.h"
#include "app/viewer/viewer_state.h"
#include "core/common/error.h"
#include "core/field/shape_code.h"
#include "core/io/gltf_mesh_file.h"
#include "core/io/mesh_decimation.h"
#include "core/io/mesh_file.h"

namespace dtf::viewer {
namespace {

std::string lowerCase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The normalised mesh of the current file, category and axis; the fit of the last one is stale.
void renormalise(ViewerState& state) {
  UserMesh& u = state.userMesh;
  u.mesh = normaliseUserMesh(u.read, u.up, u.file);
  u.outline = decimateMesh(u.mesh, kUserMeshOutlineTriangles, u.file);
  ++u.version;
  u.fitted = false;
  u.code.clear();
  u.chamferX1e3 = -1;
  u.fitRequested = true;
  u.fitStatus = "waiting for the fit";
}

}  // namespace

bool isUserMeshFile(const std::filesystem::path& file) {
  const std::string ext = lowerCase(file.extension().string());
  return ext == ".obj" || ext == ".ply" || ext == ".glb" || ext == ".gltf";
}

TriangleMesh normaliseUserMesh(const TriangleMesh& mesh, MeshUpAxis up, const std::string& where) {
  if (mesh.triangles.empty()) throw InputError(where, "the mesh has no triangles (a point cloud? the fit needs a surface)");
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= static_cast<int>(mesh.vertices.size()))
        throw InputError(where, "a triangle index is out of range");
      used[static_cast<size_t>(t[k])] = 1;
    }
  // The tight box of the vertices the triangles use: stray unused vertices do not move it.
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!used[i]) continue;
    const Eigen::Vector3f& p = mesh.vertices[i];
    if (!p.allFinite()) throw InputError(where, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const float diagonal = (hi - lo).norm();
  if (!(diagonal > 0) || !std::isfinite(diagonal)) throw InputError(where, "the mesh has zero size");
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  TriangleMesh out;
  out.triangles = mesh.triangles;
  out.vertices.reserve(mesh.vertices.size());
  // +z up -> +y up: a quarter turn about x, (x, y, z) -> (x, z, -y).
  auto turn = [up](const Eigen::Vector3f& p) { return up == MeshUpAxis::Z ? Eigen::Vector3f(p.x(), p.z(), -p.y()) : p; };
  for (const Eigen::Vector3f& p : mesh.vertices) out.vertices.push_back(turn((p - centre) / diagonal));
  if (mesh.normals.size() == mesh.vertices.size())
    for (const Eigen::Vector3f& n : mesh.normals) out.normals.push_back(turn(n));
  return out;
}

std::optional<Category> categoryFromFileName(const std::filesystem::path& file) {
  // Whole words only: "scan" is not a can.
  const std::string name = lowerCase(file.stem().string());
  std::string word;
  for (size_t i = 0; i <= name.size(); ++i) {
    if (i < name.size() && std::isalpha(static_cast<unsigned char>(name[i]))) {
      word += name[i];
      continue;
    }
    for (Category c : kCategories)
      if (word == categoryName(c)) return c;
    word.clear();
  }
  return std::nullopt;
}

bool openUserMesh(ViewerState& state, const std::filesystem::path& file) {
  const std::string where = file.string();
  try {
    if (!isUserMeshFile(file))
      throw InputError(where, "not a mesh file the shape view opens (expected .obj, .ply, .glb or .gltf)");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(where, "no such file");
    const std::string ext = lowerCase(file.extension().string());
    TriangleMesh read = ext == ".glb" || ext == ".gltf" ? readGltfTriangleMesh(file) : readTriangleMesh(file);
    UserMesh u;
    u.up = state.userMesh.up;
    u.display = state.userMesh.display;
    u.version = state.userMesh.version;
    const std::optional<Category> named = categoryFromFileName(file);
    u.category = named.value_or(state.userMesh.category);
    u.categoryFromName = named.has_value();
    u.mesh = normaliseUserMesh(read, u.up, where);  // throws before anything is replaced
    u.file = where;
    u.read = std::move(read);
    state.userMesh = std::move(u);
    renormalise(state);
  } catch (const InputError& e) {
    state.error = e.what();
    return false;
  }
  // The template under the mesh until the fit arrives.
  if (editTemplate(state, state.userMesh.category)) state.viewMode = ViewMode::Shape;
  state.status = "opened " + where + " (" + std::to_string(state.userMesh.mesh.triangles.size()) + " triangles)";
  return true;
}

void setUserMeshCategory(ViewerState& state, Category category) {
  if (state.userMesh.file.empty() || state.userMesh.category == category) return;
  state.userMesh.category = category;
  renormalise(state);
  editTemplate(state, category);
}

void setUserMeshUpAxis(ViewerState& state, MeshUpAxis up) {
  if (state.userMesh.file.empty() || state.userMesh.up == up) return;
  state.userMesh.up = up;
  renormalise(state);
  editTemplate(state, state.userMesh.category);
}

bool applyUserMeshFit(ViewerState& state, const UserMeshFitOutcome& outcome) {
  UserMesh& u = state.userMesh;
  if (u.file.empty() || outcome.version != u.version) return false;
  u.fitting = false;
  if (!outcome.error.empty()) {
    u.fitStatus = "fit failed";
    state.error = outcome.error;
    return false;
  }
  u.code = outcome.code;
  u.fitted = true;
  u.chamferX1e3 = outcome.chamferX1e3;
  u.fitMs = outcome.fitMs;
  u.chamferMs = outcome.chamferMs;
  u.fitSteps = outcome.steps;
  char line[160];
  std::snprintf(line, sizeof line, "fitted in %d steps, %.1f s; Chamfer x1e3 %.2f", outcome.steps, outcome.fitMs / 1000,
                outcome.chamferX1e3);
  u.fitStatus = line;
  return applyUserMeshFitToEditor(state);
}

bool applyUserMeshFitToEditor(ViewerState& state) {
  const UserMesh& u = state.userMesh;
  if (!u.fitted || !state.field) return false;
  state.editor.begin(*state.field, u.category, u.code, -1);
  state.shapeSource = ShapeSource::Editor;
  state.viewMode = ViewMode::Shape;
  aimShapeCamera(state);
  return true;
}

std::optional<CodeEndpoint> userMeshEndpoint(const ViewerState& state) {
  const UserMesh& u = state.userMesh;
  if (!u.fitted || !state.field) return std::nullopt;
  return CodeEndpoint{"mesh", field::deformedTemplate(*state.field, u.category, u.code)};
}

bool editorOnUserMesh(const ViewerState& state) {
  const UserMesh& u = state.userMesh;
  const CodeEditor& e = state.editor;
  return !u.file.empty() && e.active() && e.prediction() < 0 && e.category() == u.category &&
         (!u.fitted || e.startCode() == u.code);
}

void closeUserMesh(ViewerState& state) {
  const UserMeshDisplay display = state.userMesh.display;
  const MeshUpAxis up = state.userMesh.up;
  const long version = state.userMesh.version + 1;
  state.userMesh = UserMesh{};
  state.userMesh.display = display;
  state.userMesh.up = up;
  state.userMesh.version = version;
}

}  // namespace dtf::viewer

// A mesh of the user's own in the shape view: read from OBJ / PLY / GLB / glTF, normalised into
// the canonical frame the project's shapes use (centred on its tight box, diagonal 1, +y up),
// then the field's deformation code is fitted to points on its surface (user_mesh_fit.h, on a
// worker) and handed to the code editor, so the user's shape is edited, interpolated and
// exported like any code, with the user's mesh drawn over the field's reconstruction.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/interpolation.h"
#include "core/common/category.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf::viewer {

struct ViewerState;
struct UserMeshFitOutcome;

// Which axis of the file is up: glTF, OBJ from most tools and the project's shapes are +y up;
// scans and CAD exports are often +z up (turned -90 degrees about x into +y up).
enum class MeshUpAxis { Y, Z };
// Every edge of a 40k-triangle scan drawn over the reconstruction hides it in grey; a
// decimated copy's edges show the shape and leave the colours visible.
constexpr int kUserMeshOutlineTriangles = 3000;
enum class UserMeshDisplay { Hidden, Wireframe, Solid };

struct UserMesh {
  std::string file;           // as opened; "" when no user mesh is open
  TriangleMesh read;          // as the file stores it
  TriangleMesh mesh;          // normalised (normaliseUserMesh), what is drawn and fitted
  TriangleMesh outline;       // `mesh` decimated to kUserMeshOutlineTriangles: its edges are drawn
  MeshUpAxis up = MeshUpAxis::Y;
  Category category = Category::Mug;
  bool categoryFromName = false;  // the file name names a category; else the user should check the combo

  // The fit: requested by openUserMesh or the panel, run by the app (UserMeshFitJob).
  bool fitRequested = false;
  bool fitting = false;
  bool fitted = false;           // `code` holds the fit of this mesh, category and axis
  std::vector<float> code;       // the fitted deformation code v
  double chamferX1e3 = -1;       // the reconstruction of `code` against the mesh (docs/PROTOCOL.md section 6)
  double fitMs = 0, chamferMs = 0;
  int fitSteps = 0;
  std::string fitStatus;         // progress while fitting, the outcome after

  // Drawn with the field's reconstruction in the shape view: its edges in grey over it, or solid
  // grey instead of it (to compare), or not at all.
  UserMeshDisplay display = UserMeshDisplay::Wireframe;
  long version = 0;  // bumped whenever `mesh` changes (GPU copies follow)
};

// Whether the file's extension is one openUserMesh reads (.obj .ply .glb .gltf, any case).
bool isUserMeshFile(const std::filesystem::path& file);

// Reads `file`, normalises it, guesses its category from the file name (keeps the last one
// otherwise), switches to the shape view and requests the fit. On failure state.error names the
// file and what is wrong, and the previous user mesh stays; returns false.
bool openUserMesh(ViewerState& state, const std::filesystem::path& file);

// Centred on its tight (axis-aligned) box, scaled to diagonal 1, turned so +y is up. Throws
// InputError(where, ...) for a mesh without triangles, with non-finite coordinates, or of zero size.
TriangleMesh normaliseUserMesh(const TriangleMesh& mesh, MeshUpAxis up, const std::string& where);

// The category whose name the file name contains ("my_mug.obj" -> mug), none when it names no one.
std::optional<Category> categoryFromFileName(const std::filesystem::path& file);

// The user changed the category or the up axis: re-normalise and fit again.
void setUserMeshCategory(ViewerState& state, Category category);
void setUserMeshUpAxis(ViewerState& state, MeshUpAxis up);

// A finished fit (user_mesh_fit_job.h): the code goes to the editor (a free shape on the
// category's template, its reset returning to the fit) and the shape view shows it. A stale
// outcome (another mesh, category or axis since) is dropped: returns false; an error goes to
// state.error.
bool applyUserMeshFit(ViewerState& state, const UserMeshFitOutcome& outcome);
// The fitted code into the editor again (after editing another shape); false when not fitted.
bool applyUserMeshFitToEditor(ViewerState& state);
// The fitted code as an interpolation endpoint, named "mesh" (--interp mesh,mug_0003); none
// before a fit.
std::optional<CodeEndpoint> userMeshEndpoint(const ViewerState& state);
// Whether the code editor holds the user mesh's fit (the shape view then draws the mesh too).
bool editorOnUserMesh(const ViewerState& state);

// Closes the user mesh (the editor keeps its code).
void closeUserMesh(ViewerState& state);

}  // namespace dtf::viewer

// The instance models of the NOCS data sets (obj_models) and the turning of one model into a
// project instance: its mesh in the canonical frame of docs/PROTOCOL.md section 2 (tight box
// centred, +y up, diagonal 1, then the per-category turn of docs/SHAPES.md) and SDF samples with a
// sign that holds for meshes that are not watertight (core/data/mesh_sdf_sampling.h).
//
// Layouts, as published:
//   CAMERA  obj_models/{train,val}/<synset>/<model_id>/model.obj (+ model.mtl, textures): ShapeNet
//           models, unit-ish scale, z pointing the other way from NOCS: (x, y, z) -> (x, y, -z).
//   REAL    obj_models/{real_train,real_test}/<name>.obj in metres, with <name>.txt beside it
//           holding the box extents in metres (3 numbers); category = the name's first word.
// Also meshes from elsewhere (scans: any up axis, any unit), through prepareScannedMeshInstance.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/prepared_instance.h"
#include "core/data/sdf_sampling.h"
#include "core/nocs/nocs_splits.h"

namespace dtf {

struct NocsModelRef {
  std::string name;                  // meta.txt name: REAL file stem, CAMERA model_id folder name
  Category category = Category::Bottle;
  NocsSource source = NocsSource::Camera;
  std::filesystem::path objFile;     // .../model.obj (CAMERA: obj_models/<split>/<synset>/<id>/model.obj), REAL: obj_models/real_x/<name>.obj
  std::optional<Eigen::Vector3d> metricSize;  // REAL: the <name>.txt box extents beside the .obj (metres), when present
};

// The category of a ShapeNet synset folder name ("02876657" -> bottle), nullopt for others.
std::optional<Category> categoryFromShapeNetSynset(const std::string& synset);
// The ShapeNet synset of a category ("03797390" for mug).
const std::string& shapeNetSynset(Category category);

// Every model of the split's model folder, sorted by name (listing only). Category from the
// ShapeNet synset folder (CAMERA) or the name's prefix (REAL: "bottle_...", "mug_..."). Folders
// and files of no evaluated category are skipped. A CAMERA model folder without model.obj is
// listed all the same (prepareMeshInstance then names the missing file, so that the caller reports
// and skips that one model); a REAL <name>.txt that is not 3 positive numbers leaves metricSize
// empty, and prepareMeshInstance throws naming it. Throws InputError when the model folder is missing.
std::vector<NocsModelRef> listNocsModels(const std::filesystem::path& root, const NocsSplit& split);

struct MeshInstanceOptions {
  SdfSampleOptions samples;
  uint64_t seed = 1;  // the model's sample seed is hashSeeds(seed, a hash of its name): models differ
  int threads = 1;    // for the SDF evaluations of one model (the samples do not depend on it)
};

// Reads, canonicalises and samples one model. Throws InputError naming the file (no faces, unreadable).
// Canonical frame: CAMERA flips z; then both sources are centred on the tight box, scaled to a
// box diagonal of 1 and given the category turn (categoryTurn). metricSize: REAL from the .txt (or,
// with a warning, the mesh's own metric extents when the .txt is missing); CAMERA has no metric
// scale in the model (the frames have it), so metricSize = canonicalExtents for the caller to
// replace. metricScale = |metricSize|. The canonical mesh's facets are turned outward
// (core/geometry/mesh_orientation.h) and given vertex normals. Mugs keep the tight-box centre (the project's convention; the
// literature's re-centring on the body, which moves the handle out of the box centre, is not done).
// Warnings (in the result): the reader's (missing textures or .mtl), a missing REAL .txt, a .txt
// whose diagonal differs from the mesh's own by more than 5 %.
PreparedInstance prepareMeshInstance(const NocsModelRef& model, const MeshInstanceOptions& options);

// The mesh with only the vertices some triangle uses, in their file order, colours kept when
// every vertex has one: ShapeNet files and scans carry stray vertices, which would widen the
// tight box.
TriangleMesh compactMesh(const TriangleMesh& in);

// The six axis directions a mesh file's "up" (and "front") can point along.
enum class MeshAxis { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };
// "+x", "-x", "+y", "-y", "+z", "-z" (also "x", "y", "z" for the plus ones); nullopt for others.
std::optional<MeshAxis> meshAxisFromName(const std::string& name);
const std::string& meshAxisName(MeshAxis axis);

// A mesh outside NOCS (a scan, a download: any up axis, any unit; docs/examples/real_scans.json):
// the caller says what it is.
struct ScannedModelRef {
  std::string name;
  Category category = Category::Bottle;
  std::filesystem::path objFile;
  MeshAxis up = MeshAxis::PlusZ;     // the file's direction that becomes +y
  // The file's direction that becomes the category's front: +x for a mug's handle, +z for a
  // camera's lens or a laptop's screen (docs/SHAPES.md); nullopt keeps the turn that up alone
  // gives (for the shapes symmetric about y it does not matter). Must be perpendicular to up.
  std::optional<MeshAxis> front;
  double unitsPerMetre = 1;          // 1 for metres, 1000 for millimetres
};
// The rotation from a scanned model's file axes to the canonical frame: up to +y and, when the
// front is given, the front to the category's (+x for a mug's handle, +z otherwise); the smallest
// turn to +y without a front. Axis to axis, so every entry is exactly 0 or +-1. Throws InputError
// when the front is parallel to up.
Eigen::Matrix3d scanRotation(const ScannedModelRef& model);
// Same steps and output as prepareMeshInstance (metricSize = the tight box in metres after the
// turn to y up). Throws InputError naming the file, or naming the model when front is parallel to up.
PreparedInstance prepareScannedMeshInstance(const ScannedModelRef& model, const MeshInstanceOptions& options);

// The rotation that maps the NOCS front direction of a category to the project's (docs/SHAPES.md,
// "NOCS models and the project's conventions"): a turn about y by a multiple of 90 degrees (so the
// tight box stays the same box), the identity where the conventions agree.
Eigen::Matrix3d categoryTurn(Category category);

}  // namespace dtf

// Real scanned objects as scene models: the folder `dtf prepare scans` writes (DIR/<name>.ply,
// binary, per-vertex colours baked from the scan's texture, metres; category scans in the
// canonical frame: y up, tight box centred, a mug's handle on +x; distractors y up and centred)
// and its DIR/index.json:
//   {"scans": [{"name": "mug_ycb", "category": "mug", "file": "mug_ycb.ply", "split": "train",
//               "diagonal_m": 0.14, "extents_m": [x, y, z], "source": "mug/textured.obj",
//               "faces": 5000, "textured": true}, ...]}
// "category" is a category name or "distractor"; "split" is "train" or "val" (held-out scans,
// only in the test split's scenes: scanSplitOf).
// Also the texture baking that makes those colours.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/scene_layout.h"
#include "core/io/obj_textured_mesh.h"

namespace dtf {

struct ScanIndexEntry {
  std::string name;
  Category category = Category::Distractor;
  std::string file;          // relative to the index's folder
  std::string split = "train";
  double diagonalM = 0;      // tight-box diagonal, metres
  Eigen::Vector3d extentsM = Eigen::Vector3d::Zero();
  std::string source;        // the scan it was made from, as the list named it
  int faces = 0;
  bool textured = false;     // false: colours from the materials' Kd
};

// Reads DIR/index.json. Throws InputError naming the file for a missing file, a missing or
// mistyped field, an unknown category or split, or a non-positive size.
std::vector<ScanIndexEntry> readScanIndex(const std::filesystem::path& dir);
// Atomic write of DIR/index.json in the format above.
void writeScanIndex(const std::filesystem::path& dir, const std::vector<ScanIndexEntry>& entries);

// One colour per vertex of obj.mesh (0..1 RGB): for every triangle corner, the texture of the
// triangle's material sampled (bilinear, repeating) at the corner's texture coordinate, or the
// material's Kd where the triangle has no texture or no coordinates; each vertex gets the mean of
// its corners. Vertices of no triangle get the OBJ's own vertex colour or mid grey.
std::vector<Eigen::Vector3f> bakeVertexColors(const TexturedObj& obj);

// The handle of a scanned mug in the canonical frame (handle on +x, unit diagonal): the body's
// axis is the vertical line through the middle of the z extent at the body's radius (half the z
// extent) from the -x side; points on the +x side farther from that axis than 1.1 radii are the
// handle (part 1), the rest the body (part 0). Scanned mugs have no parametric parts, so this is
// what handle_visible is decided with.
std::function<int(const Eigen::Vector3f&)> scannedMugPart(const TriangleMesh& canonicalMesh);

// A scene model from a scan's metric mesh (colours per vertex): scaled to unit diagonal about the
// tight-box centre, normals computed, colours moved to vertexAlbedo when the scan was textured
// (else left to the procedural appearance), real metric size; scanned = true for category scans;
// mugs get scannedMugPart.
SceneModel sceneModelFromScan(const ScanIndexEntry& entry, const TriangleMesh& metricMesh);

struct ScannedModels {
  std::vector<SceneModel> instances;    // category scans of the split
  std::vector<SceneModel> distractors;  // every distractor scan
};

// The scan split a data split's scenes take: "val" (held-out scans) for the test split, whose
// procedural instances are unseen ones too; "train" for train and val, whose scenes share the
// training instances (and whose instances/train folder the field is trained from, so a held-out
// scan must never be written there).
std::string scanSplitOf(const std::string& dataSplit);

// The scans of DIR for a data split (scanSplitOf); distractor scans go to every split. Throws
// InputError naming the file for an unreadable index or PLY, or a PLY without vertex colours.
ScannedModels loadScannedModels(const std::filesystem::path& dir, const std::string& split);

}  // namespace dtf

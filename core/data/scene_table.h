// The static set of every scene, in world coordinates (y up, table top at y = 0): a table top
// (a finely gridded square, so its grain and the objects' soft contact shadows can be per-vertex
// colours), its edge, and a floor below. None of it is an instance: id 0, background in the mask.
#pragma once
#include <vector>

#include "core/data/scene_layout.h"

namespace dtf {

// Top [-h, h]^2 at y = 0 with `cells` grid cells a side, plus a 4 cm skirt (h = tableHalfSizeM).
TriangleMesh makeTableMesh(double halfSizeM, int cells);
// A 12 m square at y = -heightM.
TriangleMesh makeFloorMesh(double heightM);

// Per-vertex albedo of the table mesh: wood-like or plain top, darkened under and beside each
// object in the direction away from the light (a soft, blurred contact shadow); when the light
// casts shadows (SceneLight::castShadows) only the contact darkening under each object.
std::vector<Eigen::Vector3f> tableAlbedo(const TriangleMesh& table, const SceneLayout& layout, const SceneCatalog& catalog);
std::vector<Eigen::Vector3f> floorAlbedo(const TriangleMesh& floor, const SceneLayout& layout);

}  // namespace dtf

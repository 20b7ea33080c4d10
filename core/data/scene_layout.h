// A scene like CAMERA25's: objects standing upright on a table top, each turned by a random yaw,
// not intersecting (their footprint circles on the table are disjoint), plus a few distractors.
// World frame: the table top is the plane y = 0, +y up (the table normal), metres. An object's
// canonical y axis is the world's +y; it stands on the table with its lowest point at y = 0.
// Occlusion between objects is allowed: only the camera decides it.
#pragma once
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/random.h"
#include "core/data/scene_appearance.h"
#include "core/data/scene_room.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// A shape the layout can place: its canonical mesh (NOCS frame, diagonal 1) and metric scale.
struct SceneModel {
  std::string name;                 // "mug_0007", "distractor_box_03"
  Category category = Category::Distractor;
  TriangleMesh mesh;                // canonical, with normals
  double scaleM = 0.1;              // metric length of the tight-box diagonal
  Eigen::Vector3d sizeM = Eigen::Vector3d::Constant(0.1 / std::sqrt(3.0));  // metric box extents
  nlohmann::json params = nlohmann::json::object();  // shape parameters, copied to gt.json
  // Canonical radius of the footprint (max sqrt(x^2 + z^2) over the vertices) and lowest y.
  double footprintRadius = 0.5, bottomY = -0.5;
  // Which named part a canonical point belongs to (ShapeInstance::part), and the index of the
  // "handle" part; empty / -1 for shapes without a handle. handle_visible is decided with them.
  std::function<int(const Eigen::Vector3f&)> part;
  int handlePart = -1;
  // Colours of a real object's surface (a scan's texture baked per vertex, 0..1), one per mesh
  // vertex; empty for procedural shapes, whose colour comes from their ObjectAppearance.
  std::vector<Eigen::Vector3f> vertexAlbedo;
  // A scanned instance (core/data/scanned_models.h), chosen for a category slot with probability
  // SceneLayoutOptions::scanShare instead of a procedural one; never drawn as a procedural one.
  bool scanned = false;
};

// Fills footprintRadius and bottomY from the mesh.
void measureSceneModel(SceneModel& model);

struct SceneCatalog {
  std::vector<SceneModel> instances;    // category objects of one split
  std::vector<SceneModel> distractors;  // category 0
};

struct SceneObject {
  int instanceId = 1;          // value in the mask and meta.txt, 1..n
  bool distractor = false;     // model is catalog.distractors[modelIndex], else instances
  int modelIndex = 0;
  double yawRad = 0.0;         // rotation about world +y
  Eigen::Vector3d positionM = Eigen::Vector3d::Zero();  // world position of the canonical origin
  ObjectAppearance appearance;
};

struct TableAppearance {
  Eigen::Vector3f colorA{0.55f, 0.4f, 0.25f}, colorB{0.4f, 0.28f, 0.16f};  // grain colours
  float grainFrequency = 10.0f;  // grain lines per metre across the boards
  float grainAngle = 0.0f;       // direction of the grain on the table (radians)
  Eigen::Vector3f floorColor{0.3f, 0.3f, 0.32f};
  std::uint64_t seed = 0;
};

// A directional light beside the main one (a window, a lamp, a fill): it lights and makes
// highlights but casts no shadow.
struct DirectionalLight {
  Eigen::Vector3d towardsLight = Eigen::Vector3d::UnitY();  // world, unit
  double intensity = 0.3;
  Eigen::Vector3f color = Eigen::Vector3f::Ones();
};

// The main light is the strongest. At the defaults of color, ambientColor, extraLights and
// castShadows (white, no extra light, no shadows) a scene is shaded as the plain generator does.
struct SceneLight {
  Eigen::Vector3d towardsLight = Eigen::Vector3d(0.3, 1.0, 0.2).normalized();  // world, unit
  double ambient = 0.35, diffuse = 0.75;
  Eigen::Vector3f color = Eigen::Vector3f::Ones();         // the main light's colour
  Eigen::Vector3f ambientColor = Eigen::Vector3f::Ones();  // the ambient's colour
  std::vector<DirectionalLight> extraLights;
  // Hard shadows of the objects for the main light, on the table and on each other
  // (core/data/scene_shadows.h).
  bool castShadows = false;
  // Angular radius of the main light (radians): 0 a point-like sun with hard shadow edges, more
  // a window or lamp whose shadows on the table blur with the distance from the object.
  double lightRadiusRad = 0.0;
};

struct SceneLayout {
  std::vector<SceneObject> objects;
  TableAppearance table;
  SceneLight light;
  double tableHalfSizeM = 0.9;  // the table top is [-h, h]^2 in world x, z
  double tableHeightM = 0.75;   // the floor is at y = -tableHeightM
  SceneRoom room;               // walls, furniture, floor kinds; default: none (the plain floor)
};

struct SceneLayoutOptions {
  int minObjects = 1, maxObjects = 6;          // category objects
  int minDistractors = 0, maxDistractors = 2;
  double gapM = 0.005;  // minimum gap between footprint circles
  // Objects are placed, largest footprint first, uniformly in a disc around the table centre
  // whose area is the footprints' total area / packingDensity (at least minPlacementRadiusM in
  // radius), retried up to 300 times each (the disc widening by 1% a try after the 100th) and
  // dropped when no free spot is found.
  double packingDensity = 0.3, minPlacementRadiusM = 0.1;
  // Probability that a category slot takes one of the catalog's scanned instances of that
  // category (SceneModel::scanned) instead of the procedural one drawn for it; the choice comes
  // from the scan stream passed to sampleSceneLayout, so the layout stream draws as without scans.
  double scanShare = 0.0;
};

// Deterministic for a given catalog, options and RNG state. Throws InputError when the catalog
// has no instances but objects are requested.
// `scanRng` (the scene's own scan stream) decides the scanned instances; without it, or with
// scanShare 0, no scanned instance is placed.
SceneLayout sampleSceneLayout(const SceneCatalog& catalog, const SceneLayoutOptions& options, Rng& rng,
                              Rng* scanRng = nullptr);

// The model behind an object.
const SceneModel& sceneModel(const SceneCatalog& catalog, const SceneObject& object);

// Object -> world rotation (yaw about +y) and the metric transform p_world = R (s p) + position.
Eigen::Matrix3d objectToWorldRotation(const SceneObject& object);

// Radius (m) of the smallest disc around the table centre containing every footprint.
double layoutRadiusM(const SceneCatalog& catalog, const SceneLayout& layout);

}  // namespace dtf

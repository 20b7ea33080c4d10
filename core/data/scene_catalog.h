// The models a split's scenes are built from: its category instances (from the shape generator)
// and a pool of distractors, each made ready for rendering (edges refined to about 1/50 of the
// diagonal so per-vertex colour patterns and lighting resolve).
#pragma once
#include <cstdint>
#include <vector>

#include "core/data/scanned_models.h"
#include "core/data/scene_layout.h"
#include "core/data/shape_instance.h"

namespace dtf {

// Canonical edges longer than this are split before colouring (1/50 of the diagonal: 2-8 mm on
// objects of 10-40 cm).
constexpr float kSceneMaxEdge = 0.02f;

SceneModel sceneModelFromShape(const ShapeInstance& shape);

// Every instance plus `distractorCount` random distractors drawn from `seed`; with
// `clutterCount` > 0, that many clutter objects (sampleClutterDistractor: boards, papers, books,
// keyboards, cartons, their print in SceneModel::vertexAlbedo) follow them, drawn from their
// own stream so the first distractors are the same as without.
SceneCatalog makeSceneCatalog(const std::vector<ShapeInstance>& instances, int distractorCount, std::uint64_t seed,
                              int clutterCount = 0);

// Appends the scans (their category instances after the procedural ones, their distractors after
// the procedural distractors), so the procedural models keep their indices.
void addScannedModels(SceneCatalog& catalog, ScannedModels scans);

}  // namespace dtf

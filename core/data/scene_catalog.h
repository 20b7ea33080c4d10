// The models a split's scenes are built from: its category instances (from the shape generator)
// and a pool of distractors, each made ready for rendering (edges refined to about 1/50 of the
// diagonal so per-vertex colour patterns and lighting resolve).
#pragma once
#include <cstdint>
#include <vector>

#include "core/data/scene_layout.h"
#include "core/data/shape_instance.h"

namespace dtf {

// Canonical edges longer than this are split before colouring (1/50 of the diagonal: 2-8 mm on
// objects of 10-40 cm).
constexpr float kSceneMaxEdge = 0.02f;

SceneModel sceneModelFromShape(const ShapeInstance& shape);

// Every instance plus `distractorCount` random distractors drawn from `seed`.
SceneCatalog makeSceneCatalog(const std::vector<ShapeInstance>& instances, int distractorCount, std::uint64_t seed);

}  // namespace dtf

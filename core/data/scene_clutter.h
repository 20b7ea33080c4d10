// Clutter (SceneRandomization::clutter): extra distractors of no category spread among and
// around a layout's objects, as real tables are: marker boards, papers, books, keyboards,
// cartons (the catalog's clutter pool) and whatever else catalog.distractors holds. They may
// touch the objects and each other (footprint gap 0) and occlude them, but never intersect
// them: their footprint circles are disjoint from every other footprint, as in sampleSceneLayout.
#pragma once
#include "core/data/random.h"
#include "core/data/scene_layout.h"

namespace dtf {

struct SceneClutterOptions {
  int minExtra = 2, maxExtra = 8;  // extra distractors tried per scene (dropped when none fits)
  double gapM = 0.0;               // minimum gap between footprint circles
  // Positions are uniform in a disc around the table centre of radius layoutRadiusM + marginM
  // (at least minRadiusM), 100 tries each.
  double marginM = 0.15, minRadiusM = 0.3;
};

// How many clutter models makeSceneCatalog adds to a split's pool when clutter is on.
constexpr int kClutterPoolSize = 24;

// Appends the extra distractors to layout.objects with the next instance ids (after the
// existing ones), drawing only from `rng` (the scene's own clutter stream). Does nothing when
// the catalog has no distractors.
void addSceneClutter(const SceneCatalog& catalog, const SceneClutterOptions& options, SceneLayout& layout, Rng& rng);

}  // namespace dtf

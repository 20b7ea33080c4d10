// The appearance part of the sim-to-real randomisation (SceneRandomization::appearance): richer
// materials and prints on every object (printed labels with text-like rows and logos, glazes,
// brushed metal, glossy and matte plastic, caps, rims and handles in a third colour) and richer
// light (one to three lights of 2700-6500 K, from a low sun through a window to overhead, an
// ambient of varied colour, hard cast shadows of the strongest light). Everything is drawn from
// the scene's own stream, hashSeeds(sceneSeed, kAppearanceRandomizationTag), so it moves no draw
// of the layout, the view or the other parts.
#pragma once
#include <cstdint>

#include "core/data/scene_layout.h"

namespace dtf {

constexpr std::uint64_t kAppearanceRandomizationTag = 0xA99EA2A5CEull;

// A random material and print for an object of `category` (Distractor: anything).
ObjectAppearance sampleRandomizedAppearance(Category category, Rng& rng);
// A random lighting set-up (castShadows on).
SceneLight sampleRandomizedLight(Rng& rng);

// Replaces every object's appearance and the light of `layout` (positions, models, the table
// and everything the ground truth reads are left as they are). Deterministic per sceneSeed.
void randomizeAppearance(SceneLayout& layout, const SceneCatalog& catalog, std::uint64_t sceneSeed);

}  // namespace dtf

// How a scene object looks: an albedo that varies over the object's canonical (NOCS) coordinate,
// so that colour carries information about the part of the object a pixel shows (stripes around
// the axis, bands along it, a 3D checker, smooth blotches, a label band). The pattern is a
// function of the canonical point, so it moves with the object and survives any view.
#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "core/common/category.h"
#include "core/data/random.h"

namespace dtf {

enum class SurfacePattern { Plain, Bands, Stripes, Checker, Blotches, Label };

struct ObjectAppearance {
  Eigen::Vector3f baseColor{0.6f, 0.6f, 0.6f};    // linear-ish RGB in 0..1
  Eigen::Vector3f accentColor{0.2f, 0.2f, 0.2f};  // the pattern's second colour
  SurfacePattern pattern = SurfacePattern::Plain;
  float frequency = 4.0f;   // pattern repeats per canonical unit (or per turn for Stripes)
  float phase = 0.0f;       // 0..1, shifts the pattern
  float bandLow = -0.1f, bandHigh = 0.2f;  // Label: canonical y range of the band
  float specular = 0.2f;    // Blinn-Phong weight (glossy mugs vs matte cardboard)
  std::uint64_t noiseSeed = 0;  // lattice of the value noise (Blotches and the fine grain)
};

// A random appearance with category-dependent palettes (laptops and cameras mostly dark or grey,
// cans and mugs colourful), every pattern possible for every category.
ObjectAppearance sampleObjectAppearance(Category category, Rng& rng);

// Albedo (RGB 0..1) at canonical point p (NOCS frame, |p_i| <= 0.5).
Eigen::Vector3f albedoAt(const ObjectAppearance& appearance, const Eigen::Vector3f& p);

// Smooth 3D value noise in [0, 1] with unit lattice spacing (trilinear, smoothstep-weighted),
// deterministic from the seed. Also used for the table's grain.
float valueNoise3(const Eigen::Vector3f& p, std::uint64_t seed);

// HSV (h in turns, s, v in 0..1) to RGB.
Eigen::Vector3f hsvToRgb(float h, float s, float v);

}  // namespace dtf

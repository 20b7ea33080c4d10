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

  // The randomised materials and prints (core/data/scene_appearance_randomizer.h). At these
  // defaults albedoAt and the shading are the plain generator's.
  float shininess = 40.0f;   // Blinn-Phong exponent: 10 matte, 40 plastic, 100-400 glaze and metal
  bool metallic = false;     // highlights take the albedo's colour
  // Brushed metal: 0..1 stretches the highlight along the object's up axis, and fine streaks
  // (around the axis) darken and lighten the albedo by up to this much.
  float anisotropy = 0.0f;
  // A third colour for a zone: the canonical y above capFrom (caps, lids, rims) and, with
  // handleColored, the handle part.
  Eigen::Vector3f thirdColor{0.5f, 0.5f, 0.5f};
  float capFrom = 1.0f;  // above every canonical point: no cap
  bool handleColored = false;
  // A printed label: a paper band (around the y axis, or a flat patch seen along +z) with rows
  // of text-like glyph blocks broken into words, and a logo (disc, ellipse or stripe group).
  enum class LabelShape { None, Wrapped, Patch };
  enum class LogoShape { None, Disc, Ellipse, Stripes };
  LabelShape label = LabelShape::None;
  float labelLow = -0.2f, labelHigh = 0.2f;   // canonical y range
  float labelCentre = 0.0f, labelHalf = 0.5f; // Wrapped: turns around y; Patch: canonical x
  Eigen::Vector3f paperColor{0.92f, 0.9f, 0.85f}, inkColor{0.1f, 0.1f, 0.12f}, logoColor{0.8f, 0.1f, 0.1f};
  float glyphSize = 0.04f;   // canonical height of a text row's glyphs
  LogoShape logo = LogoShape::None;
  float logoU = 0.0f, logoV = 0.0f, logoSize = 0.08f;  // label coordinates (canonical units)
  // Multiplies a scanned model's own vertex colours (SceneModel::vertexAlbedo).
  Eigen::Vector3f tint = Eigen::Vector3f::Ones();
};

// A random appearance with category-dependent palettes (laptops and cameras mostly dark or grey,
// cans and mugs colourful), every pattern possible for every category.
ObjectAppearance sampleObjectAppearance(Category category, Rng& rng);

// Albedo (RGB 0..1) at canonical point p (NOCS frame, |p_i| <= 0.5): the pattern, then the
// cap zone, the label and the metal streaks when they are on.
Eigen::Vector3f albedoAt(const ObjectAppearance& appearance, const Eigen::Vector3f& p);

// Smooth 3D value noise in [0, 1] with unit lattice spacing (trilinear, smoothstep-weighted),
// deterministic from the seed. Also used for the table's grain.
float valueNoise3(const Eigen::Vector3f& p, std::uint64_t seed);

// HSV (h in turns, s, v in 0..1) to RGB.
Eigen::Vector3f hsvToRgb(float h, float s, float v);

}  // namespace dtf

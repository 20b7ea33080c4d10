#include "core/data/scene_appearance_randomizer.h"

#include <algorithm>
#include <cmath>

#include "core/data/scene_shading.h"

namespace dtf {
namespace {

float uni(Rng& rng, double lo, double hi) { return static_cast<float>(rng.uniform(lo, hi)); }

Eigen::Vector3f anyColor(Rng& rng) { return hsvToRgb(uni(rng, 0, 1), uni(rng, 0.2, 0.95), uni(rng, 0.2, 0.95)); }
Eigen::Vector3f greyColor(Rng& rng, double lo, double hi) {
  return hsvToRgb(uni(rng, 0, 1), uni(rng, 0.0, 0.08), uni(rng, lo, hi));
}

enum class Material { Matte, GlossyPlastic, Glaze, BrushedMetal };

// Category-typical materials: glazed or matte ceramic mugs and bowls, metal or printed cans,
// plastic bottles, metal or plastic laptops and cameras.
Material sampleMaterial(Category category, Rng& rng) {
  const double r = rng.uniform();
  switch (category) {
    case Category::Mug:
    case Category::Bowl: return r < 0.6 ? Material::Glaze : r < 0.85 ? Material::Matte : Material::GlossyPlastic;
    case Category::Can: return r < 0.55 ? Material::BrushedMetal : r < 0.85 ? Material::GlossyPlastic : Material::Matte;
    case Category::Bottle: return r < 0.55 ? Material::GlossyPlastic : r < 0.75 ? Material::Glaze : r < 0.9 ? Material::Matte : Material::BrushedMetal;
    case Category::Laptop:
    case Category::Camera: return r < 0.4 ? Material::BrushedMetal : r < 0.8 ? Material::Matte : Material::GlossyPlastic;
    default: return static_cast<Material>(rng.below(4));
  }
}

}  // namespace

ObjectAppearance sampleRandomizedAppearance(Category category, Rng& rng) {
  ObjectAppearance a;
  const Material material = sampleMaterial(category, rng);
  const bool dark = category == Category::Laptop || category == Category::Camera;
  // Colours: metal is grey (sometimes anodised), laptops and cameras mostly black, grey or silver.
  if (material == Material::BrushedMetal) {
    a.baseColor = rng.uniform() < 0.75 ? greyColor(rng, 0.45, 0.85) : hsvToRgb(uni(rng, 0, 1), uni(rng, 0.2, 0.6), uni(rng, 0.4, 0.8));
  } else if (dark && rng.uniform() < 0.7) {
    a.baseColor = greyColor(rng, 0.05, 0.5);
  } else {
    a.baseColor = anyColor(rng);
  }
  a.accentColor = anyColor(rng);
  if ((a.baseColor - a.accentColor).norm() < 0.25f) a.accentColor = Eigen::Vector3f::Ones() - a.baseColor;
  a.thirdColor = rng.uniform() < 0.5 ? greyColor(rng, 0.05, 0.95) : anyColor(rng);
  // A plain body more often than the plain generator: the print and the zones carry the detail.
  a.pattern = rng.uniform() < 0.45 ? SurfacePattern::Plain : static_cast<SurfacePattern>(rng.below(6));
  a.frequency = uni(rng, 2.0, 7.0);
  if (a.pattern == SurfacePattern::Stripes) a.frequency = static_cast<float>(2 + rng.below(7));
  a.phase = uni(rng, 0, 1);
  const double centre = rng.uniform(-0.2, 0.2), half = rng.uniform(0.06, 0.18);
  a.bandLow = static_cast<float>(centre - half);
  a.bandHigh = static_cast<float>(centre + half);
  a.noiseSeed = rng.nextU64();

  switch (material) {
    case Material::Matte: a.specular = uni(rng, 0.0, 0.12); a.shininess = uni(rng, 6, 20); break;
    case Material::GlossyPlastic: a.specular = uni(rng, 0.3, 0.6); a.shininess = uni(rng, 30, 90); break;
    case Material::Glaze: a.specular = uni(rng, 0.55, 1.0); a.shininess = uni(rng, 120, 400); break;
    case Material::BrushedMetal:
      a.specular = uni(rng, 0.6, 1.0);
      a.shininess = uni(rng, 60, 200);
      a.metallic = true;
      a.anisotropy = uni(rng, 0.5, 0.95);
      if (rng.uniform() < 0.7) a.pattern = SurfacePattern::Plain;
      break;
  }

  // Caps, lids and rims in the third colour (metal lids on cans), handles in it on mugs.
  if ((category == Category::Bottle && rng.uniform() < 0.7) || (category == Category::Can && rng.uniform() < 0.5) ||
      rng.uniform() < 0.15) {
    a.capFrom = uni(rng, 0.3, 0.45);
    if (category == Category::Can) a.thirdColor = greyColor(rng, 0.5, 0.85);
  }
  a.handleColored = rng.uniform() < 0.3;

  // Printed labels: wrapped round cans, bottles and mugs, a patch (sticker, logo plate) on the
  // rest.
  const bool round = category == Category::Mug || category == Category::Can || category == Category::Bottle ||
                     category == Category::Bowl;
  // Laptops and cameras get small stickers and plates: a large patch would cover a laptop's
  // base or a camera's front as a white sheet.
  const bool small = category == Category::Laptop || category == Category::Camera;
  const double labelOdds = category == Category::Can || category == Category::Bottle ? 0.75
                           : category == Category::Bowl                            ? 0.2
                           : small                                                 ? 0.3
                                                                                   : 0.45;
  if (rng.uniform() < labelOdds) {
    const bool wrapped = round && rng.uniform() < 0.85;
    a.label = wrapped ? ObjectAppearance::LabelShape::Wrapped : ObjectAppearance::LabelShape::Patch;
    const double height = category == Category::Can ? rng.uniform(0.3, 0.7) : small ? rng.uniform(0.08, 0.18) : rng.uniform(0.16, 0.45);
    const double mid = rng.uniform(-0.3 + height / 2, 0.3 - height / 2 + 1e-6);
    a.labelLow = static_cast<float>(mid - height / 2);
    a.labelHigh = static_cast<float>(mid + height / 2);
    a.labelCentre = wrapped ? uni(rng, 0, 1) : uni(rng, -0.15, 0.15);
    a.labelHalf = wrapped ? (rng.uniform() < 0.5 ? 0.5f : uni(rng, 0.15, 0.45)) : small ? uni(rng, 0.05, 0.12) : uni(rng, 0.1, 0.3);
    // Light paper with dark ink mostly, sometimes a dark or coloured label with light ink.
    if (rng.uniform() < 0.7) {
      a.paperColor = hsvToRgb(uni(rng, 0, 1), uni(rng, 0.0, 0.25), uni(rng, 0.75, 0.98));
      a.inkColor = rng.uniform() < 0.6 ? greyColor(rng, 0.02, 0.2) : hsvToRgb(uni(rng, 0, 1), uni(rng, 0.5, 1), uni(rng, 0.2, 0.6));
    } else {
      a.paperColor = anyColor(rng);
      a.inkColor = Eigen::Vector3f::Constant(a.paperColor.maxCoeff() > 0.6f ? 0.05f : 0.92f);
    }
    a.glyphSize = uni(rng, 0.03, 0.06);
    a.logo = static_cast<ObjectAppearance::LogoShape>(rng.below(4));
    a.logoColor = anyColor(rng);
    a.logoSize = uni(rng, 0.04, std::min(0.12, 0.45 * height));
    const float halfWidth = wrapped ? a.labelHalf * 2.0f * float(M_PI) * 0.35f : a.labelHalf;
    a.logoU = uni(rng, -0.6, 0.6) * halfWidth;
    a.logoV = static_cast<float>(mid + rng.uniform(-0.25, 0.25) * height);
  }
  // A mild tint for scanned models' own colours (white balance of the scan, a different print).
  a.tint = Eigen::Vector3f(uni(rng, 0.88, 1.12), uni(rng, 0.88, 1.12), uni(rng, 0.88, 1.12));
  return a;
}

SceneLight sampleRandomizedLight(Rng& rng) {
  SceneLight light;
  // The main light: a low sun through a window, a lamp at mid height, or an overhead light.
  const double kind = rng.uniform();
  const double elevDeg = kind < 0.3 ? rng.uniform(12.0, 35.0) : kind < 0.6 ? rng.uniform(35.0, 60.0) : rng.uniform(60.0, 88.0);
  const double elev = elevDeg * M_PI / 180.0, azim = rng.uniform(0.0, 2.0 * M_PI);
  light.towardsLight = {std::cos(elev) * std::cos(azim), std::sin(elev), std::cos(elev) * std::sin(azim)};
  light.diffuse = rng.uniform(0.5, 1.05);
  light.color = colorTemperatureRgb(rng.uniform(2700.0, 6500.0));
  light.ambient = rng.uniform(0.15, 0.45);
  light.ambientColor = hsvToRgb(uni(rng, 0, 1), uni(rng, 0.0, 0.25), 1.0f);
  light.castShadows = true;
  // A low sun has hard edges; windows, lamps and ceiling panels blur them more or less.
  light.lightRadiusRad = kind < 0.3 ? rng.uniform(0.0, 0.01) : rng.uniform(0.0, 0.12);
  const int extra = static_cast<int>(rng.below(3));
  for (int i = 0; i < extra; ++i) {
    DirectionalLight e;
    const double el = rng.uniform(20.0, 85.0) * M_PI / 180.0, az = rng.uniform(0.0, 2.0 * M_PI);
    e.towardsLight = {std::cos(el) * std::cos(az), std::sin(el), std::cos(el) * std::sin(az)};
    e.intensity = rng.uniform(0.1, 0.6) * light.diffuse;  // weaker than the main light
    e.color = colorTemperatureRgb(rng.uniform(2700.0, 6500.0));
    light.extraLights.push_back(e);
  }
  // Exposure: the lights together about as bright as the plain generator's (0.8-1.3 in total
  // on a face towards all of them), so that light tables and white labels do not burn out.
  double total = light.ambient + light.diffuse;
  for (const auto& e : light.extraLights) total += e.intensity;
  const double target = rng.uniform(0.85, 1.35);
  if (total > target) {
    const double k = target / total;
    light.ambient *= k;
    light.diffuse *= k;
    for (auto& e : light.extraLights) e.intensity *= k;
  }
  return light;
}

void randomizeAppearance(SceneLayout& layout, const SceneCatalog& catalog, std::uint64_t sceneSeed) {
  Rng rng(hashSeeds(sceneSeed, kAppearanceRandomizationTag));
  for (SceneObject& o : layout.objects) o.appearance = sampleRandomizedAppearance(sceneModel(catalog, o).category, rng);
  layout.light = sampleRandomizedLight(rng);
}

}  // namespace dtf

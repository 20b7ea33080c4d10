#include "core/data/scene_appearance.h"

#include <algorithm>
#include <cmath>

namespace dtf {
namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A square wave with soft edges, so per-vertex interpolation does not alias it badly.
float softSquare(float x) { return smoothstep(-0.35f, 0.35f, std::sin(2.0f * float(M_PI) * x)); }

float latticeValue(int x, int y, int z, std::uint64_t seed) {
  std::uint64_t h = hashSeeds(seed, (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) * 73856093u) ^
                                      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) * 19349663u << 20) ^
                                      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(z)) * 83492791u << 40));
  return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

Eigen::Vector3f randomColor(Category category, Rng& rng) {
  const float h = static_cast<float>(rng.uniform());
  switch (category) {
    case Category::Laptop:
    case Category::Camera:
      // Mostly black, graphite or silver; sometimes a coloured shell.
      if (rng.uniform() < 0.75) {
        const float v = static_cast<float>(rng.uniform(0.08, 0.75));
        return hsvToRgb(h, static_cast<float>(rng.uniform(0.0, 0.12)), v);
      }
      return hsvToRgb(h, static_cast<float>(rng.uniform(0.3, 0.8)), static_cast<float>(rng.uniform(0.3, 0.8)));
    default:
      return hsvToRgb(h, static_cast<float>(rng.uniform(0.25, 0.95)), static_cast<float>(rng.uniform(0.25, 0.95)));
  }
}

// Where p falls on the label, in label coordinates (canonical units: u across, v = y); false
// off the label. A wrapped label's u is the arc length on a surface of radius 0.35.
bool labelCoordinates(const ObjectAppearance& a, const Eigen::Vector3f& p, float& u, float& v) {
  if (a.label == ObjectAppearance::LabelShape::None || p.y() < a.labelLow || p.y() > a.labelHigh) return false;
  float d;
  if (a.label == ObjectAppearance::LabelShape::Wrapped) {
    d = std::atan2(p.z(), p.x()) / (2.0f * float(M_PI)) - a.labelCentre;
    d -= std::floor(d + 0.5f);  // -0.5..0.5 turns
    if (std::fabs(d) > a.labelHalf) return false;
    d *= 2.0f * float(M_PI) * 0.35f;
  } else {
    if (p.z() < 0.0f) return false;
    d = p.x() - a.labelCentre;
    if (std::fabs(d) > a.labelHalf) return false;
  }
  u = d;
  v = p.y();
  return true;
}

float hashUnit(std::uint64_t seed, std::int64_t i, std::int64_t j) {
  return static_cast<float>(hashSeeds(seed, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j)) >> 40) *
         (1.0f / 16777216.0f);
}

// Paper with rows of dark glyph blocks, gaps between words, ragged row ends, and the logo.
Eigen::Vector3f printedLabelColor(const ObjectAppearance& a, float u, float v) {
  const float s = a.logoSize, du = u - a.logoU, dv = v - a.logoV;
  bool inLogo = false;
  switch (a.logo) {
    case ObjectAppearance::LogoShape::None: break;
    case ObjectAppearance::LogoShape::Disc: inLogo = du * du + dv * dv < s * s; break;
    case ObjectAppearance::LogoShape::Ellipse: inLogo = std::pow(du / (1.6f * s), 2.0f) + std::pow(dv / (0.7f * s), 2.0f) < 1.0f; break;
    case ObjectAppearance::LogoShape::Stripes:
      inLogo = std::fabs(du) < 1.5f * s && std::fabs(dv) < s && dv / (0.5f * s) - std::floor(dv / (0.5f * s)) < 0.55f;
      break;
  }
  if (inLogo) return a.logoColor;
  const bool nearLogo = a.logo != ObjectAppearance::LogoShape::None && std::fabs(du) < 1.8f * s + a.glyphSize &&
                        std::fabs(dv) < 1.2f * s + a.glyphSize;
  const float g = a.glyphSize, margin = 0.6f * g, pitch = 1.7f * g;
  const float fromTop = (a.labelHigh - margin - v) / pitch;
  if (nearLogo || fromTop < 0.0f || v < a.labelLow + margin) return a.paperColor;
  const auto row = static_cast<std::int64_t>(std::floor(fromTop));
  if (fromTop - row > 0.62f || hashUnit(a.noiseSeed, row, -1) < 0.15f) return a.paperColor;  // between rows, blank rows
  const float colPitch = 0.8f * g;
  const float across = u / colPitch;
  const auto col = static_cast<std::int64_t>(std::floor(across));
  // Rows end raggedly: each row stops at its own distance from the label's right edge.
  const float rowEnd = 1.0f - 0.5f * hashUnit(a.noiseSeed, row, -2);
  const float halfWidth = a.label == ObjectAppearance::LabelShape::Wrapped ? a.labelHalf * 2.0f * float(M_PI) * 0.35f : a.labelHalf;
  if (u > (2.0f * rowEnd - 1.0f) * halfWidth - margin || u < -halfWidth + margin) return a.paperColor;
  if (across - col > 0.72f || hashUnit(a.noiseSeed, row, col) < 0.2f) return a.paperColor;  // between glyphs, word gaps
  return a.inkColor;
}

}  // namespace

Eigen::Vector3f hsvToRgb(float h, float s, float v) {
  h = h - std::floor(h);
  const float c = v * s;
  const float hp = h * 6.0f;
  const float x = c * (1.0f - std::fabs(std::fmod(hp, 2.0f) - 1.0f));
  Eigen::Vector3f rgb;
  switch (static_cast<int>(hp) % 6) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  return rgb + Eigen::Vector3f::Constant(v - c);
}

float valueNoise3(const Eigen::Vector3f& p, std::uint64_t seed) {
  const int x0 = static_cast<int>(std::floor(p.x())), y0 = static_cast<int>(std::floor(p.y())),
            z0 = static_cast<int>(std::floor(p.z()));
  const float fx = smoothstep(0, 1, p.x() - x0), fy = smoothstep(0, 1, p.y() - y0), fz = smoothstep(0, 1, p.z() - z0);
  float c[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = latticeValue(x0 + i, y0 + j, z0 + k, seed);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float x00 = lerp(c[0][0][0], c[1][0][0], fx), x10 = lerp(c[0][1][0], c[1][1][0], fx);
  const float x01 = lerp(c[0][0][1], c[1][0][1], fx), x11 = lerp(c[0][1][1], c[1][1][1], fx);
  return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz);
}

ObjectAppearance sampleObjectAppearance(Category category, Rng& rng) {
  ObjectAppearance a;
  a.baseColor = randomColor(category, rng);
  a.accentColor = randomColor(category == Category::Distractor ? Category::Mug : category, rng);
  // Keep the two colours apart so the pattern is visible.
  if ((a.baseColor - a.accentColor).norm() < 0.25f) a.accentColor = Eigen::Vector3f::Ones() - a.baseColor;
  const int kind = static_cast<int>(rng.below(6));
  a.pattern = static_cast<SurfacePattern>(kind);
  a.frequency = static_cast<float>(rng.uniform(2.0, 7.0));
  if (a.pattern == SurfacePattern::Stripes) a.frequency = static_cast<float>(2 + static_cast<int>(rng.below(7)));  // whole turns
  a.phase = static_cast<float>(rng.uniform());
  const double centre = rng.uniform(-0.2, 0.2), half = rng.uniform(0.06, 0.18);
  a.bandLow = static_cast<float>(centre - half);
  a.bandHigh = static_cast<float>(centre + half);
  a.specular = static_cast<float>(rng.uniform(0.05, 0.5));
  a.noiseSeed = rng.nextU64();
  return a;
}

Eigen::Vector3f albedoAt(const ObjectAppearance& a, const Eigen::Vector3f& p) {
  float w = 0.0f;  // weight of the accent colour
  switch (a.pattern) {
    case SurfacePattern::Plain: break;
    case SurfacePattern::Bands: w = softSquare(a.frequency * p.y() + a.phase); break;
    case SurfacePattern::Stripes: {
      const float turn = std::atan2(p.z(), p.x()) / (2.0f * float(M_PI));
      w = softSquare(a.frequency * turn + a.phase);
      break;
    }
    case SurfacePattern::Checker: {
      const Eigen::Vector3f q = a.frequency * p + Eigen::Vector3f::Constant(a.phase);
      const float s = std::sin(float(M_PI) * q.x()) * std::sin(float(M_PI) * q.y()) * std::sin(float(M_PI) * q.z());
      w = smoothstep(-0.15f, 0.15f, s);
      break;
    }
    case SurfacePattern::Blotches:
      w = smoothstep(0.42f, 0.58f, valueNoise3(a.frequency * p, a.noiseSeed));
      break;
    case SurfacePattern::Label:
      w = smoothstep(a.bandLow - 0.01f, a.bandLow + 0.01f, p.y()) * (1.0f - smoothstep(a.bandHigh - 0.01f, a.bandHigh + 0.01f, p.y()));
      break;
  }
  // A fine grain on every surface so that no region is perfectly flat in colour.
  const float grain = 0.9f + 0.2f * valueNoise3(24.0f * p, a.noiseSeed ^ 0x5bd1e995ull);
  if (p.y() <= a.capFrom && a.label == ObjectAppearance::LabelShape::None && a.anisotropy <= 0.0f)
    return ((1.0f - w) * a.baseColor + w * a.accentColor) * grain;
  Eigen::Vector3f c = (1.0f - w) * a.baseColor + w * a.accentColor;
  if (p.y() > a.capFrom) c = a.thirdColor;
  float u = 0.0f, v = 0.0f;
  if (labelCoordinates(a, p, u, v)) c = printedLabelColor(a, u, v);
  if (a.anisotropy > 0.0f) {
    // Brushing marks run around the axis: fast along y, slow around it.
    const float streak = valueNoise3(Eigen::Vector3f(2.0f * p.x(), 22.0f * p.y(), 2.0f * p.z()), a.noiseSeed ^ 0xb5ull);
    c *= 1.0f + a.anisotropy * 0.6f * (streak - 0.5f);
  }
  return c * grain;
}

}  // namespace dtf

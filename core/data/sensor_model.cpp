#include "core/data/sensor_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/data/random.h"

namespace dtf {
namespace {

constexpr double kHalfPi = M_PI / 2.0;

// A step between neighbours larger than this is a depth discontinuity (mixed pixels, shadows).
bool isStep(float za, float zb) {
  if ((za > 0) != (zb > 0)) return true;
  return za > 0 && std::fabs(za - zb) > 0.01f + 0.03f * std::min(za, zb);
}

// Incidence angle (between the surface normal and the viewing ray) from the depth image by
// central differences of back-projected neighbours, one-sided across a discontinuity; nearly 90
// degrees where no neighbour on a side is usable.
cv::Mat incidenceAngles(const cv::Mat& z, const CameraIntrinsics& k) {
  cv::Mat theta(z.size(), CV_32F, cv::Scalar(0));
  const int h = z.rows, w = z.cols;
  auto point = [&](int u, int v) { return k.backProject(u, v, z.at<float>(v, u)); };
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v)
      for (int u = 0; u < w; ++u) {
        const float zc = z.at<float>(v, u);
        if (zc <= 0) continue;
        // Two-pixel differences (the rendered surfaces are facets a few pixels wide, and a
        // one-pixel difference tilts the normal visibly), one pixel where a step is within two.
        auto side = [&](int du, int dv, Eigen::Vector3d& d) {
          const Eigen::Vector3d c = point(u, v);
          for (int stride = 2; stride >= 1; --stride) {
            auto usable = [&](int uu, int vv) {
              return uu >= 0 && uu < w && vv >= 0 && vv < h && !isStep(zc, z.at<float>(vv, uu)) &&
                     !isStep(zc, z.at<float>(v + (vv - v) / 2, u + (uu - u) / 2));
            };
            const int u1 = u + stride * du, v1 = v + stride * dv, u0 = u - stride * du, v0 = v - stride * dv;
            const bool okF = usable(u1, v1), okB = usable(u0, v0);
            if (okF && okB) d = point(u1, v1) - point(u0, v0);
            else if (okF) d = point(u1, v1) - c;
            else if (okB) d = c - point(u0, v0);
            else continue;
            return true;
          }
          return false;
        };
        Eigen::Vector3d du, dv;
        // No usable neighbour on either side: a surface so steep that depth jumps between
        // neighbours (or a one-pixel sliver), which the sensor sees at a grazing angle.
        if (!side(1, 0, du) || !side(0, 1, dv)) {
          theta.at<float>(v, u) = static_cast<float>(kHalfPi - 0.01);
          continue;
        }
        const Eigen::Vector3d n = du.cross(dv), ray = point(u, v);
        const double c = std::fabs(n.dot(ray)) / std::max(1e-12, n.norm() * ray.norm());
        theta.at<float>(v, u) = static_cast<float>(std::acos(std::min(1.0, c)));
      }
  });
  return theta;
}

// Projector shadow: right of a near-to-far step, the pixels the projector cannot see.
cv::Mat projectorShadow(const cv::Mat& z, const CameraIntrinsics& k, double baselineM) {
  cv::Mat shadow(z.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < z.rows; ++v) {
    const float* row = z.ptr<float>(v);
    for (int u = 0; u + 1 < z.cols; ++u) {
      const float zn = row[u], zf = row[u + 1];
      if (zn <= 0 || zf <= 0 || zf < zn + 0.01f + 0.03f * zn) continue;
      const int width = std::min(40, static_cast<int>(std::lround(k.fx * baselineM * (1.0 / zn - 1.0 / zf))));
      for (int s = 1; s <= width && u + s < z.cols; ++s)
        if (row[u + s] > zn) shadow.at<std::uint8_t>(v, u + s) = 1;
    }
  }
  return shadow;
}

// Dropout blobs: ragged ellipses (solid core, frayed rim).
cv::Mat dropoutBlobs(cv::Size size, Rng& rng, int maxBlobs) {
  cv::Mat blobs(size, CV_8U, cv::Scalar(0));
  const int count = static_cast<int>(rng.below(static_cast<std::uint64_t>(std::max(0, maxBlobs)) + 1));
  for (int b = 0; b < count; ++b) {
    const double cu = rng.uniform(0, size.width), cv0 = rng.uniform(0, size.height);
    const double ra = rng.uniform(4, 25), rb = rng.uniform(4, 25), angle = rng.uniform(0, M_PI);
    const double ca = std::cos(angle), sa = std::sin(angle);
    const int reach = static_cast<int>(std::ceil(std::max(ra, rb)));
    for (int v = std::max(0, int(cv0) - reach); v <= std::min(size.height - 1, int(cv0) + reach); ++v)
      for (int u = std::max(0, int(cu) - reach); u <= std::min(size.width - 1, int(cu) + reach); ++u) {
        const double x = (u - cu) * ca + (v - cv0) * sa, y = -(u - cu) * sa + (v - cv0) * ca;
        const double r = std::sqrt(x * x / (ra * ra) + y * y / (rb * rb));
        if (r < 0.7 || (r < 1.0 && rng.uniform() < 0.6)) blobs.at<std::uint8_t>(v, u) = 1;
      }
  }
  return blobs;
}

// The chance (0..1) that a pixel reads nothing because of its material: on glossy objects, around
// the highlights (pixels clearly brighter than the object's median, weighted by the glossiness),
// spread and softened into blobs; 1 on the interior (2 px in from the rim) of transparent objects.
// Empty when no instance is glossy or transparent.
cv::Mat materialLoss(const cv::Mat& instanceId, const cv::Mat& luminance, const RealSensorOptions& o) {
  bool any = false;
  for (int i = 0; i < 256; ++i) any = any || o.glossiness[i] > 0 || o.transparent[i];
  if (!any || instanceId.empty()) return {};
  std::array<std::vector<int>, 256> lum;
  for (int v = 0; v < instanceId.rows; ++v)
    for (int u = 0; u < instanceId.cols; ++u) {
      const int id = instanceId.at<std::uint8_t>(v, u);
      if (o.glossiness[id] > 0) lum[id].push_back(luminance.at<std::uint8_t>(v, u));
    }
  std::array<double, 256> median{};
  for (int i = 0; i < 256; ++i)
    if (!lum[i].empty()) {
      std::nth_element(lum[i].begin(), lum[i].begin() + lum[i].size() / 2, lum[i].end());
      median[i] = lum[i][lum[i].size() / 2] / 255.0;
    }
  cv::Mat highlight(instanceId.size(), CV_32F, cv::Scalar(0));
  for (int v = 0; v < instanceId.rows; ++v)
    for (int u = 0; u < instanceId.cols; ++u) {
      const int id = instanceId.at<std::uint8_t>(v, u);
      if (o.glossiness[id] <= 0) continue;
      const double l = luminance.at<std::uint8_t>(v, u) / 255.0, threshold = std::max(0.45, median[id] + 0.15);
      highlight.at<float>(v, u) = static_cast<float>(o.glossiness[id] * std::clamp((l - threshold) / 0.15, 0.0, 1.0));
    }
  cv::Mat chance;
  cv::GaussianBlur(highlight, chance, cv::Size(0, 0), 3.0);
  chance = cv::min(chance * 3.0, 1.0);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5));
  for (int i = 0; i < 255; ++i) {
    if (!o.transparent[i]) continue;
    cv::Mat inside = instanceId == i;
    cv::erode(inside, inside, kernel);
    chance.setTo(1.0, inside);
  }
  return chance;
}

// The depth of the neighbour across a step from (u, v) (the 4-neighbour differing most), 0 when
// none has a reading.
float acrossStep(const cv::Mat& z, int u, int v) {
  const float zc = z.at<float>(v, u);
  float best = 0, bestGap = 0;
  const int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
  for (int i = 0; i < 4; ++i) {
    const int uu = u + du[i], vv = v + dv[i];
    if (uu < 0 || vv < 0 || uu >= z.cols || vv >= z.rows) continue;
    const float zn = z.at<float>(vv, uu);
    if (zn > 0 && std::fabs(zn - zc) > bestGap) best = zn, bestGap = std::fabs(zn - zc);
  }
  return best;
}

}  // namespace

const char* sensorStyleName(SensorStyle style) { return style == SensorStyle::Clean ? "clean" : "real"; }

SensorStyle parseSensorStyle(const std::string& name, const std::string& where) {
  if (name == "clean") return SensorStyle::Clean;
  if (name == "real") return SensorStyle::Real;
  throw InputError(where, "unknown sensor style '" + name + "' (expected clean or real)");
}

double axialNoiseSigmaM(double z, double theta) {
  theta = std::min(theta, kHalfPi - 0.05);  // the angle term diverges at 90 degrees
  const double t = theta / (kHalfPi - theta);
  return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4) + 0.0001 / std::sqrt(std::max(z, 1e-3)) * t * t;
}

SensorImages applyCleanSensor(const SceneFrameImages& frame) {
  SensorImages out;
  out.colorBgr = frame.colorBgr.clone();
  out.depthMm = cv::Mat(frame.depthM.size(), CV_16U, cv::Scalar(0));
  for (int v = 0; v < frame.depthM.rows; ++v)
    for (int u = 0; u < frame.depthM.cols; ++u) {
      const float z = frame.depthM.at<float>(v, u);
      if (z > 0) out.depthMm.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::min(65535L, std::lround(z * 1000.0)));
    }
  return out;
}

SensorImages applyRealSensor(const SceneFrameImages& frame, const CameraIntrinsics& k, std::uint64_t seed,
                             const RealSensorOptions& o) {
  const cv::Mat& z = frame.depthM;
  const int h = z.rows, w = z.cols;
  Rng rng(hashSeeds(seed, 0));
  const cv::Mat theta = incidenceAngles(z, k);
  const cv::Mat shadow = o.projectorShadows ? projectorShadow(z, k, o.baselineM) : cv::Mat(z.size(), CV_8U, cv::Scalar(0));
  const cv::Mat blobs = dropoutBlobs(z.size(), rng, o.maxDropoutBlobs);
  cv::Mat luminance;
  cv::cvtColor(frame.colorBgr, luminance, cv::COLOR_BGR2GRAY);
  const cv::Mat material = materialLoss(frame.instanceId, luminance, o);
  cv::Mat edge(z.size(), CV_8U, cv::Scalar(0));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const float zc = z.at<float>(v, u);
      const bool step = (u + 1 < w && isStep(zc, z.at<float>(v, u + 1))) || (u > 0 && isStep(zc, z.at<float>(v, u - 1))) ||
                        (v + 1 < h && isStep(zc, z.at<float>(v + 1, u))) || (v > 0 && isStep(zc, z.at<float>(v - 1, u)));
      edge.at<std::uint8_t>(v, u) = step;
    }

  SensorImages out;
  out.depthMm = cv::Mat(z.size(), CV_16U, cv::Scalar(0));
  const double fb = k.fx * o.baselineM;  // disparity (px) x depth (m)
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      Rng r(hashSeeds(seed, 16 + static_cast<std::uint64_t>(v)));
      // The draws of the options that are off by default come from a stream of their own, so
      // that the default style's draws stay as they were.
      Rng extra(hashSeeds(seed, 0x200000 + static_cast<std::uint64_t>(v)));
      for (int u = 0; u < w; ++u) {
        const double t0 = theta.at<float>(v, u);
        const double sigmaL = o.noiseScale * (0.8 + 0.035 * t0 / (kHalfPi - std::min(t0, kHalfPi - 0.05)));
        const int su = std::clamp(u + static_cast<int>(std::lround(r.normal() * sigmaL)), 0, w - 1);
        const int sv = std::clamp(v + static_cast<int>(std::lround(r.normal() * sigmaL)), 0, h - 1);
        const double noise = r.normal(), chanceEdge = r.uniform(), chanceAngle = r.uniform(), chanceDark = r.uniform();
        const double zs = z.at<float>(sv, su);
        if (zs < o.minRangeM || zs > o.maxRangeM) continue;
        if (shadow.at<std::uint8_t>(sv, su) || blobs.at<std::uint8_t>(v, u)) continue;
        if (!material.empty() && extra.uniform() < material.at<float>(sv, su)) continue;
        double zr = zs;  // the depth read: a mix of both sides' for a flying pixel
        if (edge.at<std::uint8_t>(sv, su) && chanceEdge < o.edgeLossChance) {
          if (o.flyingPixelChance <= 0 || extra.uniform() >= o.flyingPixelChance) continue;
          const float other = acrossStep(z, su, sv);
          if (other <= 0) continue;
          zr = zs + extra.uniform(0.15, 0.85) * (other - zs);
        }
        const double deg = theta.at<float>(sv, su) * 180.0 / M_PI;
        if (o.grazingLoss && (deg > 84.0 || (deg > 72.0 && chanceAngle < (deg - 72.0) / 12.0))) continue;
        const double lum = luminance.at<std::uint8_t>(sv, su) / 255.0;
        if (o.darkLoss && chanceDark < std::clamp((0.14 - lum) / 0.10, 0.0, 1.0)) continue;
        double zn = zr + o.noiseScale * axialNoiseSigmaM(zr, theta.at<float>(sv, su)) * noise;
        if (zn <= 0) continue;
        if (o.quantize) {
          const double disparity = std::max(o.disparityStepPx, std::round(fb / zn / o.disparityStepPx) * o.disparityStepPx);
          zn = fb / disparity;
        }
        out.depthMm.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(std::min(65535L, std::lround(zn * 1000.0)));
      }
    }
  });

  // Colour: white balance and exposure, blur, then noise growing with brightness (shot noise).
  cv::Mat color;
  frame.colorBgr.convertTo(color, CV_32FC3);
  const double exposure = std::exp(rng.normal(0.0, 0.08));
  const cv::Scalar gain(exposure * std::exp(rng.normal(0.0, 0.04)), exposure * std::exp(rng.normal(0.0, 0.04)),
                        exposure * std::exp(rng.normal(0.0, 0.04)));
  cv::multiply(color, gain, color);
  cv::GaussianBlur(color, color, cv::Size(0, 0), o.colorBlurSigmaPx);
  out.colorBgr = cv::Mat(z.size(), CV_8UC3);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      Rng r(hashSeeds(seed, 0x100000 + static_cast<std::uint64_t>(v)));
      for (int u = 0; u < w; ++u) {
        const cv::Vec3f c = color.at<cv::Vec3f>(v, u);
        cv::Vec3b& d = out.colorBgr.at<cv::Vec3b>(v, u);
        for (int ch = 0; ch < 3; ++ch) {
          const double sigma = 2.0 + 2.0 * std::clamp(c[ch] / 255.0, 0.0, 1.0);
          d[ch] = cv::saturate_cast<std::uint8_t>(std::lround(c[ch] + sigma * r.normal()));
        }
      }
    }
  });
  return out;
}

}  // namespace dtf

#include "core/data/camera_effects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dtf {
namespace {

// A normalised line kernel: the blur of a camera moving by lengthPx during the exposure.
cv::Mat motionKernel(double lengthPx, double angleRad) {
  const int size = 2 * static_cast<int>(std::ceil(lengthPx / 2.0)) + 1;
  cv::Mat k(size, size, CV_32F, cv::Scalar(0));
  const double c = (size - 1) / 2.0, dx = std::cos(angleRad), dy = std::sin(angleRad);
  const int samples = std::max(2, static_cast<int>(std::ceil(lengthPx * 4)));
  for (int i = 0; i < samples; ++i) {
    const double t = (i / (samples - 1.0) - 0.5) * lengthPx;
    const double x = c + t * dx, y = c + t * dy;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto add = [&](int xx, int yy, double w) {
      if (xx >= 0 && xx < size && yy >= 0 && yy < size) k.at<float>(yy, xx) += static_cast<float>(w);
    };
    add(x0, y0, (1 - fx) * (1 - fy));
    add(x0 + 1, y0, fx * (1 - fy));
    add(x0, y0 + 1, (1 - fx) * fy);
    add(x0 + 1, y0 + 1, fx * fy);
  }
  return k / cv::sum(k)[0];
}

// Lateral chromatic aberration: red magnified, blue shrunk about the image centre, so that the
// channels part by up to shiftPx at the corners.
void chromaticShift(cv::Mat& image, double shiftPx) {
  std::vector<cv::Mat> ch;
  cv::split(image, ch);
  const double cx = (image.cols - 1) / 2.0, cy = (image.rows - 1) / 2.0, rCorner = std::hypot(cx, cy);
  for (int c : {0, 2}) {
    const double scale = 1.0 + (c == 2 ? -1.0 : 1.0) * shiftPx / rCorner;  // sample nearer the centre = magnify
    cv::Mat mapX(image.size(), CV_32F), mapY(image.size(), CV_32F);
    for (int v = 0; v < image.rows; ++v)
      for (int u = 0; u < image.cols; ++u) {
        mapX.at<float>(v, u) = static_cast<float>(cx + (u - cx) * scale);
        mapY.at<float>(v, u) = static_cast<float>(cy + (v - cy) * scale);
      }
    cv::Mat moved;
    cv::remap(ch[c], moved, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    ch[c] = moved;
  }
  cv::merge(ch, image);
}

}  // namespace

bool CameraEffects::isIdentity() const {
  return autoExposureMean <= 0 && exposureGain == 1.0 && gamma == 1.0 && whiteBalance == std::array<double, 3>{1, 1, 1} && defocusSigmaPx <= 0 &&
         motionLengthPx <= 0 && chromaticShiftPx == 0 && vignetting == 0 && shotNoise <= 0 && readNoise <= 0 &&
         jpegQuality == 0;
}

CameraEffects sampleCameraEffects(Rng& rng) {
  CameraEffects e;
  e.exposureGain = std::exp(rng.uniform(std::log(0.6), std::log(1.6)));
  e.gamma = rng.uniform(0.8, 1.25);
  // Colour temperature moves red and blue against each other; the tint moves green.
  const double temperature = rng.normal(0.0, 0.12), tint = rng.normal(0.0, 0.04);
  e.whiteBalance = {std::exp(-temperature), std::exp(tint), std::exp(temperature)};
  if (rng.uniform() < 0.5) e.defocusSigmaPx = rng.uniform(0.3, 1.6);
  if (rng.uniform() < 0.25) {
    e.motionLengthPx = rng.uniform(2.0, 8.0);
    e.motionAngleRad = rng.uniform(0.0, M_PI);
  }
  if (rng.uniform() < 0.33) e.chromaticShiftPx = rng.uniform(0.3, 1.2);
  e.vignetting = rng.uniform(0.0, 0.45);
  e.readNoise = rng.uniform(0.5, 4.0);
  e.shotNoise = rng.uniform(0.0, 0.5);
  if (rng.uniform() < 0.6) e.jpegQuality = static_cast<int>(35 + rng.below(61));
  e.autoExposureMean = rng.uniform(85.0, 145.0);
  return e;
}

cv::Mat applyCameraEffects(const cv::Mat& colorBgr, const CameraEffects& e, std::uint64_t seed) {
  if (colorBgr.type() != CV_8UC3) throw std::invalid_argument("applyCameraEffects: the image is not CV_8UC3");
  if (e.jpegQuality < 0 || e.jpegQuality > 100)
    throw std::invalid_argument("applyCameraEffects: JPEG quality " + std::to_string(e.jpegQuality) + " is not in 0..100");
  if (e.isIdentity() || colorBgr.empty()) return colorBgr.clone();
  const int h = colorBgr.rows, w = colorBgr.cols;
  cv::Mat f;
  colorBgr.convertTo(f, CV_32FC3);
  // Optics first (they act on the light), then the sensor's gains and noise, then the tone curve.
  if (e.chromaticShiftPx != 0) chromaticShift(f, e.chromaticShiftPx);
  if (e.defocusSigmaPx > 0) cv::GaussianBlur(f, f, cv::Size(0, 0), e.defocusSigmaPx, 0, cv::BORDER_REFLECT);
  if (e.motionLengthPx > 0) cv::filter2D(f, f, -1, motionKernel(e.motionLengthPx, e.motionAngleRad), cv::Point(-1, -1), 0,
                                         cv::BORDER_REFLECT);
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0, r2Corner = std::max(1e-9, cx * cx + cy * cy);
  const bool noisy = e.shotNoise > 0 || e.readNoise > 0;
  const double invGamma = 1.0 / e.gamma;
  double gain = e.exposureGain;
  if (e.autoExposureMean > 0) {
    const cv::Scalar mean = cv::mean(f);
    const double grey = (mean[0] + mean[1] + mean[2]) / 3.0;
    // A black frame stays black; no camera amplifies beyond 8x or dims below 1/8.
    if (grey > 0.5) gain *= std::clamp(e.autoExposureMean / grey, 0.125, 8.0);
  }
  cv::Mat out(h, w, CV_8UC3);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      Rng r(hashSeeds(seed, static_cast<std::uint64_t>(v)));
      for (int u = 0; u < w; ++u) {
        const double fall = 1.0 - e.vignetting * ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / r2Corner;
        const cv::Vec3f c = f.at<cv::Vec3f>(v, u);
        cv::Vec3b& d = out.at<cv::Vec3b>(v, u);
        for (int ch = 0; ch < 3; ++ch) {
          double x = c[ch] * gain * e.whiteBalance[ch] * fall;
          if (noisy) x += std::sqrt(e.readNoise * e.readNoise + e.shotNoise * std::max(0.0, x)) * r.normal();
          x = std::clamp(x, 0.0, 255.0);
          if (e.gamma != 1.0) x = 255.0 * std::pow(x / 255.0, invGamma);
          d[ch] = cv::saturate_cast<std::uint8_t>(std::lround(x));
        }
      }
    }
  });
  if (e.jpegQuality > 0) {
    std::vector<std::uint8_t> bytes;
    cv::imencode(".jpg", out, bytes, {cv::IMWRITE_JPEG_QUALITY, e.jpegQuality});
    out = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  return out;
}

}  // namespace dtf

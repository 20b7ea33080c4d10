// What the camera of a real capture does to the picture on top of the sensor style: exposure and
// a tone curve, white balance, defocus and motion blur, a slight lateral chromatic shift, lens
// vignetting, shot + read noise and JPEG compression. Generated frames drawn with random effects
// span captures from dim to over-exposed, sharp to blurred, clean to noisy, so that a detector
// trained on them does not rely on the renderer's perfect pictures.
#pragma once
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>

#include "core/data/random.h"

namespace dtf {

// Every member at its default leaves the picture exactly as it is.
struct CameraEffects {
  // > 0: the picture is first scaled so that its mean grey (0..255) is this, as a camera's auto
  // exposure meters a scene (a renderer's lights give pictures from dark to bright that no camera
  // would keep); exposureGain is then the error of that metering.
  double autoExposureMean = 0.0;
  double exposureGain = 1.0;                       // multiplies the intensity (before the tone curve)
  double gamma = 1.0;                              // out = 255 (in / 255)^(1 / gamma); > 1 brightens mid-tones
  std::array<double, 3> whiteBalance{1, 1, 1};     // per-channel gains, B G R
  double defocusSigmaPx = 0.0;                     // Gaussian blur
  double motionLengthPx = 0.0, motionAngleRad = 0.0;  // a line kernel of that length and direction
  double chromaticShiftPx = 0.0;                   // red scaled outward, blue inward, by this at the corners
  double vignetting = 0.0;                         // brightness 1 - vignetting (r / r_corner)^2
  double shotNoise = 0.0;                          // noise variance per grey level of signal (Poisson-like)
  double readNoise = 0.0;                          // noise sigma in grey levels, independent of the signal
  int jpegQuality = 0;                             // 1..100: encode and decode as JPEG; 0: no JPEG

  bool isIdentity() const;
};

// Random effects in the ranges of ordinary RGB-D captures: auto exposure to a mean grey of 85-145
// with a metering error of 0.6x to 1.6x (log-uniform),
// gamma 0.8-1.25, white balance of a colour temperature shift plus a small tint, defocus in half
// the frames (sigma 0.3-1.6 px), motion blur in a quarter (2-8 px), chromatic shift in a third
// (0.3-1.2 px), vignetting 0-0.45, read noise 0.5-4 grey levels, shot noise 0-0.5, JPEG at
// quality 35-95 in 60% of the frames.
CameraEffects sampleCameraEffects(Rng& rng);

// The picture through the effects (CV_8UC3 in, CV_8UC3 out). Deterministic for a given seed: the
// noise is drawn per row from its own stream, so the result does not depend on the thread count.
// Throws std::invalid_argument for an image that is not CV_8UC3 or a JPEG quality above 100.
cv::Mat applyCameraEffects(const cv::Mat& colorBgr, const CameraEffects& effects, std::uint64_t seed);

}  // namespace dtf

// The two sensor styles of the generated data.
//
// clean (like CAMERA25): the rendered colour and the exact depth, rounded to millimetres.
//
// real (like REAL275, which was captured with a PrimeSense-type structured-light sensor): the
// depth follows the Kinect v1 noise model of Nguyen, Izadi and Lovell (3DIMPVT 2012), which
// measured how the error grows with distance and with the angle between the surface normal and
// the ray, and which is the usual choice for simulating these sensors:
//   axial   sigma_z(z, theta) = 1.2 mm + 1.9 mm/m^2 (z - 0.4 m)^2 + 0.1 mm sqrt(m/z) theta^2 / (pi/2 - theta)^2
//   lateral sigma_L(theta)    = 0.8 px + 0.035 px theta / (pi/2 - theta)   (each pixel reads the
//                               depth of a neighbour offset by that much, which frays the edges)
// then, as a structured-light sensor does, depth is lost:
//   - in the projector's shadow: right of every near-to-far step, a strip as wide as the
//     disparity difference (focal x 7.5 cm baseline x (1/z_near - 1/z_far) pixels), and at
//     mixed pixels on either side of a step;
//   - at grazing angles (no reading beyond 84 degrees, a rising chance from 72 degrees);
//   - on dark surfaces (the projected pattern is not seen: chance rising as luminance drops
//     below 0.14);
//   - in random dropout blobs (0-3 ragged ellipses of 4-25 px radius, for specular spots and
//     IR interference), and outside the 0.25-4 m range;
// and what remains is quantised in disparity (1/8 px steps, as the sensor reports it) and then
// in millimetres. RealSensorOptions can switch each of these off, and add what the defaults leave
// out: flying pixels at steps, depth lost on glossy highlights and transparent objects (the
// generator turns these on, with the noise parameters drawn per frame, when it randomises the
// camera: core/data/sensor_randomization.h). Colour gets a small white-balance / exposure change, a slight Gaussian blur
// (sigma 0.8 px) and per-pixel noise (sigma 2-4 grey levels, growing with brightness).
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "core/data/scene_frame.h"
#include "core/geometry/camera_intrinsics.h"

namespace dtf {

enum class SensorStyle { Clean, Real };

// "clean" / "real"; parse throws InputError naming the option for anything else.
const char* sensorStyleName(SensorStyle style);
SensorStyle parseSensorStyle(const std::string& name, const std::string& where);

struct RealSensorOptions {
  double baselineM = 0.075;          // projector-camera baseline (shadow width, disparity steps)
  double disparityStepPx = 0.125;    // disparity quantisation
  double minRangeM = 0.25, maxRangeM = 4.0;
  double noiseScale = 1.0;           // multiplies both noise sigmas
  double colorBlurSigmaPx = 0.8;
  // Switches of the losses and of the quantisation; the defaults are the style as it always was,
  // and with noiseScale 0, every loss off and quantize false the depth is the clean style's.
  bool quantize = true;              // disparity steps (off: rounded to millimetres only)
  bool projectorShadows = true;
  double edgeLossChance = 0.7;       // chance that a pixel at a depth step reads nothing
  bool grazingLoss = true, darkLoss = true;
  int maxDropoutBlobs = 3;           // 0..maxDropoutBlobs random blobs a frame
  // Of the step pixels that would read nothing, the fraction that reads a mix of the two sides'
  // depths instead (flying pixels: the sensor's correlation window straddles the step).
  double flyingPixelChance = 0.0;
  // Per instance id (the mask's values): how glossy the surface is (0..1: depth is lost in
  // ragged blobs around its bright highlights, as the projected pattern is washed out there) and
  // whether it is transparent-like (no depth on its interior, the rim kept).
  std::array<float, 256> glossiness{};
  std::array<bool, 256> transparent{};
};

// The clean style: exact depth rounded to mm (0 stays 0), colour unchanged.
SensorImages applyCleanSensor(const SceneFrameImages& frame);

// The real style. Deterministic for a given seed; rows are processed in parallel, each with its
// own random stream, so the result does not depend on the number of threads.
SensorImages applyRealSensor(const SceneFrameImages& frame, const CameraIntrinsics& camera, std::uint64_t seed,
                             const RealSensorOptions& options = {});

// The sigma of the axial noise (metres) at depth z (metres) and incidence angle theta (radians).
double axialNoiseSigmaM(double zM, double thetaRad);

}  // namespace dtf

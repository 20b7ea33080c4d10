// Rotation and translation errors as the NOCS protocol measures them (docs/PROTOCOL.md section 3).
#pragma once
#include <Eigen/Core>

namespace dtf {

// Angle in degrees between two rotations. Either argument may carry a positive scale (an sR
// block): it is divided out as R / cbrt(det R). symmetric (isAxisSymmetric of the truth): only the
// angle between the two y axes counts. Otherwise arccos((trace(R1 R2^T) - 1) / 2). The cosine is
// clamped to [-1, 1] so that rounding cannot turn a perfect rotation into NaN.
double rotationErrorDeg(const Eigen::Matrix3d& r1, const Eigen::Matrix3d& r2, bool symmetric);

// |t1 - t2| with t in metres, returned in centimetres.
double translationErrorCm(const Eigen::Vector3d& t1, const Eigen::Vector3d& t2);

}  // namespace dtf

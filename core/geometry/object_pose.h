// The pose of one object: object-to-camera rotation and translation and the metric size of its
// tight box. The object frame is the NOCS canonical frame (centred on the box, +y up, diagonal 1),
// so a canonical point maps to the camera as p_cam = R * (|size| * p_obj) + t.
#pragma once
#include <Eigen/Core>

namespace dtf {

struct ObjectPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // object -> camera rotation
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // box centre in the camera frame, metres
  Eigen::Vector3d size = Eigen::Vector3d::Ones();   // full box extents along the object x, y, z, metres

  // The canonical-to-metric scale: the box diagonal, as NOCS scales its canonical frame to diagonal 1.
  double scale() const { return size.norm(); }
};

// The 4x4 similarity [s R | t; 0 0 0 1] with s = pose.scale(): maps canonical (diagonal-1)
// coordinates to the camera frame. This is the "sRT" the NOCS evaluation works with.
Eigen::Matrix4d similarityTransform(const ObjectPose& pose);

// Inverse of similarityTransform for a given canonical extent: takes an sRT (any positive scale)
// and the canonical box extents (diagonal 1 or not) and returns R, t and metric size = s * extents.
ObjectPose poseFromSimilarity(const Eigen::Matrix4d& sRT, const Eigen::Vector3d& canonicalExtents);

// Rotation by angleRad about the y axis (the symmetry axis of the NOCS categories).
Eigen::Matrix3d rotationAboutY(double angleRad);

}  // namespace dtf

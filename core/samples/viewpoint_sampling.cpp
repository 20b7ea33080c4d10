#include "core/samples/viewpoint_sampling.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/geometry/depth_back_projection.h"

namespace dtf {

Eigen::Matrix4d lookAtCameraToWorld(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d up(0, 1, 0);
  Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-6) x = Eigen::Vector3d(1, 0, 0);  // looking straight down
  x.normalize();
  Eigen::Vector3d y = z.cross(x);  // points down in the image
  Eigen::Matrix4d c = Eigen::Matrix4d::Identity();
  c.block<3, 1>(0, 0) = x;
  c.block<3, 1>(0, 1) = y;
  c.block<3, 1>(0, 2) = z;
  c.block<3, 1>(0, 3) = eye;
  return c;
}

ObjectPose poseInCamera(const Eigen::Matrix4d& cameraToWorld, const Eigen::Matrix3d& objectRotationWorld,
                        const Eigen::Vector3d& objectCentreWorld, const Eigen::Vector3d& size) {
  Eigen::Matrix3d Rc = cameraToWorld.block<3, 3>(0, 0);
  Eigen::Vector3d tc = cameraToWorld.block<3, 1>(0, 3);
  ObjectPose p;
  p.R = Rc.transpose() * objectRotationWorld;
  p.t = Rc.transpose() * (objectCentreWorld - tc);
  p.size = size;
  return p;
}

std::vector<PoseTrainingSample> sampleViewpoints(const std::vector<ViewInstance>& instances, int views,
                                                 const DepthRenderer& render, const CameraIntrinsics& camera,
                                                 int minPoints, uint64_t seed, const HemisphereOptions& o) {
  std::vector<PoseTrainingSample> out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double deg = M_PI / 180.0;
  for (const ViewInstance& inst : instances) {
    // Upright on the table: the object's box bottom at y = 0, turned about y at random.
    const Eigen::Matrix3d Rw = Eigen::AngleAxisd(2 * M_PI * unit(rng), Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d centre(0, inst.size.y() / 2, 0);
    for (int v = 0; v < views; ++v) {
      // Uniform on the band of the sphere between the two elevations (uniform in sin(elevation)).
      const double sinLo = std::sin(o.minElevationDeg * deg), sinHi = std::sin(o.maxElevationDeg * deg);
      const double elevation = std::asin(sinLo + (sinHi - sinLo) * unit(rng));
      const double azimuth = 2 * M_PI * unit(rng);
      const double radius = o.minRadius + (o.maxRadius - o.minRadius) * unit(rng);
      Eigen::Vector3d eye = centre + radius * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                                                             std::cos(elevation) * std::sin(azimuth));
      Eigen::Vector3d target = centre + o.maxTargetOffset * Eigen::Vector3d(2 * unit(rng) - 1, 2 * unit(rng) - 1, 2 * unit(rng) - 1);
      const Eigen::Matrix4d C = lookAtCameraToWorld(eye, target);
      PoseTrainingSample s;
      s.category = inst.category;
      s.instance = inst.name;
      s.pose = poseInCamera(C, Rw, centre, inst.size);
      s.symmetric = isAxisSymmetric(inst.category, true);
      s.fromViewpointSampling = true;
      Eigen::Matrix4d modelToCamera = Eigen::Matrix4d::Identity();
      modelToCamera.block<3, 3>(0, 0) = s.pose.R * s.pose.scale();
      modelToCamera.block<3, 1>(0, 3) = s.pose.t;
      cv::Mat depth = render(inst.canonicalMesh, modelToCamera, camera);
      s.points = backProjectDepth(depth, camera);
      if (static_cast<int>(s.points.size()) < minPoints) continue;
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace dtf

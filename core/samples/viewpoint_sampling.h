// Viewpoint sampling (paper 3.4): partial point clouds of each training instance seen from
// cameras on a hemisphere around it. The object stands upright on a table (world frame: +y up,
// the object's canonical frame at the origin, turned about y); camera C_i sits on the hemisphere
// looking at it. The paper derives every view's pose from one known view, P_i = C_i^-1 C_0 P_0;
// here C_0 P_0 is the object's world pose W, so P_i = C_i^-1 W.
// The depth images come from a caller-supplied renderer (the CLI uses render's OffscreenRenderer;
// dtf_nets does not link OpenGL).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "core/geometry/camera_intrinsics.h"
#include "core/geometry/object_pose.h"
#include "core/geometry/triangle_mesh.h"
#include "core/samples/pose_sample.h"

namespace dtf {

// Renders the camera-z depth (CV_32F metres, 0 = background) of `canonicalMesh` placed by the 4x4
// modelToCamera (scale R | t) through `camera`.
using DepthRenderer =
    std::function<cv::Mat(const TriangleMesh& canonicalMesh, const Eigen::Matrix4d& modelToCamera, const CameraIntrinsics& camera)>;

struct HemisphereOptions {
  double minRadius = 0.5, maxRadius = 1.1;               // metres from the object centre
  double minElevationDeg = 15, maxElevationDeg = 75;     // above the table plane
  double maxTargetOffset = 0.08;  // the camera aims near, not exactly at, the centre (metres)
};

// Camera-to-world transform of a camera at `eye` looking at `target` (OpenCV axes: +z forward,
// +y down in the image, world up = +y).
Eigen::Matrix4d lookAtCameraToWorld(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

// P_i = C_i^-1 W as an ObjectPose of the given metric size.
ObjectPose poseInCamera(const Eigen::Matrix4d& cameraToWorld, const Eigen::Matrix3d& objectRotationWorld,
                        const Eigen::Vector3d& objectCentreWorld, const Eigen::Vector3d& size);

struct ViewInstance {
  Category category = Category::Bottle;
  std::string name;
  TriangleMesh canonicalMesh;  // diagonal 1
  Eigen::Vector3d size;        // metric box extents
};

// `views` samples per instance; views that see fewer than minPoints points are skipped.
std::vector<PoseTrainingSample> sampleViewpoints(const std::vector<ViewInstance>& instances, int views,
                                                 const DepthRenderer& render, const CameraIntrinsics& camera,
                                                 int minPoints, uint64_t seed, const HemisphereOptions& options = {});

}  // namespace dtf

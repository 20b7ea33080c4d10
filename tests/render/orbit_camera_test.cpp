#include "render/orbit_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace dtf::render {
namespace {

TEST(OrbitCamera, SensorViewIsTheIdentity) {
  OrbitCamera camera;
  camera.yawRadians = 1.f;
  camera.snapToSensor(1.5f);
  EXPECT_TRUE(camera.worldToCamera().isApprox(Eigen::Matrix4f::Identity(), 1e-6f));
}

TEST(OrbitCamera, TargetStaysAheadOnTheAxisAtTheDistance) {
  OrbitCamera camera;
  camera.target = {0.2f, -0.1f, 1.3f};
  camera.distance = 2.f;
  for (float yaw : {-2.f, 0.f, 0.7f, 3.f})
    for (float pitch : {-1.f, 0.f, 0.45f, 1.4f}) {
      camera.yawRadians = yaw;
      camera.pitchRadians = pitch;
      Eigen::Matrix4f view = camera.worldToCamera();
      Eigen::Vector3f t = (view * camera.target.homogeneous()).head<3>();
      EXPECT_TRUE(t.isApprox(Eigen::Vector3f(0, 0, 2.f), 1e-5f)) << t.transpose();
      Eigen::Matrix3f R = view.topLeftCorner<3, 3>();
      EXPECT_TRUE((R * R.transpose()).isIdentity(1e-5f));
      EXPECT_NEAR(R.determinant(), 1.f, 1e-5f);
      // The camera's right axis stays horizontal (no roll): world up is -y.
      EXPECT_NEAR(R(0, 1), 0.f, 1e-6f);
    }
}

TEST(OrbitCamera, PositivePitchLooksDownAndDragsKeepTheDistance) {
  OrbitCamera camera;
  camera.pitchRadians = 0.5f;
  EXPECT_LT(camera.position().y(), camera.target.y());  // above: smaller y in the OpenCV frame
  camera.rotate(300.f, -2000.f);
  EXPECT_NEAR((camera.position() - camera.target).norm(), camera.distance, 1e-5f);
  EXPECT_GT(camera.pitchRadians, -1.56f);  // clamped short of straight up
  float before = camera.distance;
  camera.zoom(2.f);
  EXPECT_NEAR(camera.distance, before * 0.81f, 1e-5f);
  Eigen::Vector3f target = camera.target;
  camera.pan(10.f, 0.f, 100.f);  // 10 px at f = 100 px and 0.81 m: 8.1 cm
  EXPECT_NEAR((camera.target - target).norm(), 0.081f, 1e-5f);
}

}  // namespace
}  // namespace dtf::render

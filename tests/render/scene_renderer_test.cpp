// The scene renderer's images: table depth where the ray meets the plane y = 0, ids and NOCS
// values only on instances, and mug handle visibility decided by what the camera sees.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/data/scene_catalog.h"
#include "core/data/scene_ground_truth.h"
#include "core/geometry/object_pose.h"
#include "gl_test_context.h"
#include "render/scene_renderer.h"
#include "scene_test_instances.h"

namespace dtf::render {
namespace {

const SceneCatalog& catalog() {
  static const SceneCatalog c = makeSceneCatalog(test::sceneTestInstances(), 2, 3);
  return c;
}

int instanceIndex(Category category) {
  for (int i = 0; i < static_cast<int>(catalog().instances.size()); ++i)
    if (catalog().instances[i].category == category) return i;
  return -1;
}

SceneLayout singleObject(Category category, double yaw) {
  SceneLayout layout;
  SceneObject o;
  o.modelIndex = instanceIndex(category);
  o.yawRad = yaw;
  const SceneModel& m = catalog().instances[o.modelIndex];
  o.positionM = {0, -m.bottomY * m.scaleM, 0};
  layout.objects.push_back(o);
  return layout;
}

TEST(SceneRenderer, TableDepthIsTheRayPlaneIntersection) {
  DTF_REQUIRE_GL();
  SceneRenderer renderer(catalog(), CameraIntrinsics::camera25());
  renderer.setLayout(SceneLayout{});
  const SceneView view = lookAtView({0.1, 0.6, 0.7}, {0, 0, 0}, CameraIntrinsics::camera25());
  const SceneFrameImages images = renderer.render(view);
  const Eigen::Vector3d eye = view.cameraCentreWorld();
  for (const auto& [u, v] : std::vector<std::pair<int, int>>{{319, 239}, {100, 400}, {600, 300}}) {
    const Eigen::Vector3d ray = view.worldToCameraR.transpose() * view.intrinsics.backProject(u, v, 1.0);
    const double zExpected = -eye.y() / ray.y();  // camera z of the hit, since ray has camera z = 1
    EXPECT_NEAR(images.depthM.at<float>(v, u), zExpected, 1e-4) << u << "," << v;
    EXPECT_EQ(images.instanceId.at<std::uint8_t>(v, u), 255);
    EXPECT_TRUE(std::isnan(images.coord.at<cv::Vec3f>(v, u)[0]));
  }
}

TEST(SceneRenderer, NocsValuesOnlyOnInstancesAndWithinTheCube) {
  DTF_REQUIRE_GL();
  SceneRenderer renderer(catalog(), CameraIntrinsics::camera25());
  SceneLayout layout = singleObject(Category::Laptop, 0.4);
  renderer.setLayout(layout);
  const SceneFrameImages images = renderer.render(lookAtView({0.0, 0.35, 0.45}, {0, 0.05, 0}, CameraIntrinsics::camera25()));
  int onObject = 0;
  for (int v = 0; v < images.instanceId.rows; ++v)
    for (int u = 0; u < images.instanceId.cols; ++u) {
      const cv::Vec3f c = images.coord.at<cv::Vec3f>(v, u);
      if (images.instanceId.at<std::uint8_t>(v, u) == 1) {
        ++onObject;
        ASSERT_TRUE(std::isfinite(c[0]));
        for (int k = 0; k < 3; ++k) EXPECT_LE(std::fabs(c[k]), 0.5f + 1e-4f);
      } else {
        ASSERT_TRUE(std::isnan(c[0]));
      }
    }
  EXPECT_GT(onObject, 2000);
}

TEST(SceneRenderer, MugHandleVisibilityFollowsTheView) {
  DTF_REQUIRE_GL();
  SceneRenderer renderer(catalog(), CameraIntrinsics::camera25());
  // A low camera on +z: the handle (canonical +x) turned towards it is seen, turned away is hidden
  // behind the body.
  const Eigen::Vector3d eye(0, 0.12, 0.5);
  const SceneView view = lookAtView(eye, {0, 0.05, 0}, CameraIntrinsics::camera25());
  for (const bool towards : {true, false}) {
    double yaw = 0;
    for (double candidate = 0; candidate < 2 * M_PI; candidate += M_PI / 2) {
      const double facing = (rotationAboutY(candidate) * Eigen::Vector3d::UnitX()).z();
      if ((towards && facing > 0.5) || (!towards && facing < -0.5)) yaw = candidate;
    }
    const SceneLayout layout = singleObject(Category::Mug, yaw);
    renderer.setLayout(layout);
    const SceneFrameImages images = renderer.render(view);
    const SceneGroundTruth gt = sceneGroundTruth(catalog(), layout, view, images);
    ASSERT_EQ(gt.objects.size(), 1u);
    EXPECT_EQ(gt.objects[0].handleVisible, towards);
  }
}

TEST(SceneRenderer, SolidsWithoutThroughHolesShowNoSlits) {
  DTF_REQUIRE_GL();
  // Bowls, cans and bottles have no hole through them, so no table pixel may lie between two of
  // their pixels on a row (meshes too coarse for a thin wall leave such slits).
  SceneRenderer renderer(catalog(), CameraIntrinsics::camera25());
  for (Category c : {Category::Bowl, Category::Can, Category::Bottle}) {
    renderer.setLayout(singleObject(c, 0.3));
    for (const Eigen::Vector3d& eye : {Eigen::Vector3d(0.05, 0.45, 0.1), Eigen::Vector3d(0.0, 0.25, 0.35)}) {
      const SceneFrameImages images = renderer.render(lookAtView(eye, {0, 0.03, 0}, CameraIntrinsics::camera25()));
      int slits = 0;
      for (int v = 0; v < images.instanceId.rows; ++v) {
        const std::uint8_t* row = images.instanceId.ptr<std::uint8_t>(v);
        int first = -1, last = -1;
        for (int u = 0; u < images.instanceId.cols; ++u)
          if (row[u] == 1) last = u, first = first < 0 ? u : first;
        for (int u = first + 1; first >= 0 && u < last; ++u) slits += row[u] != 1;
      }
      EXPECT_EQ(slits, 0) << categoryName(c);
    }
  }
}

}  // namespace
}  // namespace dtf::render

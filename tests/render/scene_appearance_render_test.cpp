// The randomised appearance as rendered: the look changes (colours, a cast shadow on the table)
// while the ground truth the frames carry (depth, instance ids, NOCS coordinates) stays exactly
// the plain layout's.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/scene_appearance_randomizer.h"
#include "core/data/scene_catalog.h"
#include "gl_test_context.h"
#include "render/scene_renderer.h"
#include "scene_test_instances.h"

namespace dtf::render {
namespace {

const SceneCatalog& catalog() {
  static const SceneCatalog c = makeSceneCatalog(test::sceneTestInstances(), 2, 3);
  return c;
}

// A bottle at the table centre, lit from the side (+x): its shadow falls towards -x.
SceneLayout bottleLayout() {
  SceneLayout layout;
  SceneObject o;
  for (int i = 0; i < static_cast<int>(catalog().instances.size()); ++i)
    if (catalog().instances[i].category == Category::Bottle) o.modelIndex = i;
  const SceneModel& m = catalog().instances[o.modelIndex];
  o.positionM = {0, -m.bottomY * m.scaleM, 0};
  layout.objects.push_back(o);
  layout.light.towardsLight = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  return layout;
}

double meanLuminance(const cv::Mat& bgr, int u0, int v0, int u1, int v1) {
  double sum = 0;
  int n = 0;
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u, ++n) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(v, u);
      sum += 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
    }
  return sum / n;
}

TEST(SceneAppearanceRender, CastShadowDarkensTheTableAndGroundTruthIsUnchanged) {
  DTF_REQUIRE_GL();
  SceneRenderer renderer(catalog(), CameraIntrinsics::camera25());
  const SceneView view = lookAtView({0.0, 0.9, 0.35}, {0, 0, 0}, CameraIntrinsics::camera25());
  const SceneModel& m = catalog().instances[bottleLayout().objects[0].modelIndex];
  // A table point in the bottle's shadow: half its height away from it along -x.
  const double h = m.sizeM.y();
  const Eigen::Vector3d shadowPoint(-0.5 * h, 0.0, 0.0);
  const Eigen::Vector3d c = view.worldToCameraR * shadowPoint + view.worldToCameraT;
  const Eigen::Vector2d uv = view.intrinsics.project(c);
  const int u = static_cast<int>(uv.x()), v = static_cast<int>(uv.y());
  ASSERT_GT(u, 10);
  ASSERT_GT(v, 10);

  SceneLayout plain = bottleLayout();
  renderer.setLayout(plain);
  const SceneFrameImages a = renderer.render(view);
  SceneLayout shadowed = plain;
  shadowed.light.castShadows = true;
  renderer.setLayout(shadowed);
  const SceneFrameImages b = renderer.render(view);
  ASSERT_EQ(a.instanceId.at<std::uint8_t>(v, u), 255);  // table, not the bottle
  EXPECT_LT(meanLuminance(b.colorBgr, u - 3, v - 3, u + 4, v + 4), 0.8 * meanLuminance(a.colorBgr, u - 3, v - 3, u + 4, v + 4));

  // Everything randomised: a different picture, the same depth, ids and coordinates.
  SceneLayout randomized = plain;
  randomizeAppearance(randomized, catalog(), 42);
  renderer.setLayout(randomized);
  const SceneFrameImages r = renderer.render(view);
  EXPECT_GT(cv::norm(r.colorBgr, a.colorBgr, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(r.depthM, a.depthM, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(r.instanceId, a.instanceId, cv::NORM_INF), 0.0);
  cv::Mat rc = r.coord.clone(), ac = a.coord.clone();
  cv::patchNaNs(rc, -1);
  cv::patchNaNs(ac, -1);
  EXPECT_EQ(cv::norm(rc, ac, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace dtf::render

// The id and attribute targets the data generator reads (instance masks and NOCS maps), the lazy
// GPU upload, and the box edges.
#include <gtest/gtest.h>

#include "gl_test_context.h"
#include "render/box_edges.h"
#include "render/offscreen_renderer.h"
#include "test_scenes.h"

namespace dtf::render {
namespace {

using test::icosphere;
using test::pose;

TEST(OffscreenRenderer, WritesIdsAndTheUnlitAttributeOfEachMesh) {
  DTF_REQUIRE_GL();
  CameraIntrinsics camera{120, 120, 59.5, 44.5, 120, 90};
  OffscreenRenderer renderer(camera.width, camera.height);
  renderer.setCamera(camera, 0.05f, 5.f);
  renderer.clear();
  TriangleMesh sphere = icosphere(3);
  GpuMesh mesh(sphere);
  // The attribute is the canonical (object-frame) coordinate + 0.5, as in a NOCS map.
  std::vector<Eigen::Vector3f> nocs;
  for (const auto& v : sphere.vertices) nocs.push_back(v * 0.5f + Eigen::Vector3f::Constant(0.5f));
  mesh.setAttributes(nocs);
  const Eigen::Matrix4f left = pose({0.3f, 0.5f, 0.f}, {-0.12f, 0.f, 0.6f}, 0.1f);
  const Eigen::Matrix4f right = pose({0.f, -0.7f, 0.2f}, {0.12f, 0.02f, 0.7f}, 0.1f);
  renderer.drawMesh(mesh, left, 3);
  renderer.drawMesh(mesh, right, 7);
  cv::Mat ids = renderer.readIds(), depth = renderer.readDepthMetres(), attribute = renderer.readAttribute();

  int counts[2] = {0, 0};
  double worst = 0;
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u) {
      int id = ids.at<int>(v, u);
      if (id < 0) {
        EXPECT_EQ(depth.at<float>(v, u), 0.f);
        continue;
      }
      ASSERT_TRUE(id == 3 || id == 7) << id;
      ++counts[id == 7];
      // Back-project the pixel with its depth, map to the object frame: the attribute must be the
      // NOCS value of that surface point (the sphere is faceted, so it lies inside the unit ball).
      Eigen::Vector3d p = camera.backProject(u, v, depth.at<float>(v, u));
      Eigen::Matrix4d toObject = (id == 3 ? left : right).cast<double>().inverse();
      Eigen::Vector3d object = (toObject * p.homogeneous()).head<3>();
      cv::Vec3f a = attribute.at<cv::Vec3f>(v, u);
      Eigen::Vector3d expected = object * 0.5 + Eigen::Vector3d::Constant(0.5);
      worst = std::max(worst, (Eigen::Vector3d(a[0], a[1], a[2]) - expected).norm());
    }
  EXPECT_GT(counts[0], 400);
  EXPECT_GT(counts[1], 400);
  // A faceted sphere and depth of one pixel centre: a few thousandths of the unit object.
  EXPECT_LT(worst, 5e-3);
}

TEST(GpuMesh, ReuploadsOnlyWhatChanged) {
  DTF_REQUIRE_GL();
  OffscreenRenderer renderer(64, 48);
  renderer.setCamera({60, 60, 31.5, 23.5, 64, 48}, 0.05f, 5.f);
  TriangleMesh sphere = icosphere(1);
  GpuMesh mesh(sphere);
  auto centroidColumn = [&] {
    renderer.clear();
    renderer.drawMesh(mesh, pose({0, 0, 0}, {0, 0, 1}, 0.2f), 1);
    cv::Mat ids = renderer.readIds();
    double sum = 0, n = 0;
    for (int v = 0; v < ids.rows; ++v)
      for (int u = 0; u < ids.cols; ++u)
        if (ids.at<int>(v, u) == 1) sum += u, ++n;
    return n > 0 ? sum / n : -1.0;
  };
  double before = centroidColumn();
  EXPECT_NEAR(before, 31.5, 0.5);
  for (auto& v : sphere.vertices) v.x() += 1.f;  // 0.2 m to the right at 1 m: 12 pixels
  mesh.update(sphere, GpuMesh::kPositions);
  // An off-axis sphere images as an ellipse whose centroid sits a little outward: 1 pixel.
  EXPECT_NEAR(centroidColumn() - before, 12.0, 1.0);
}

TEST(BoxEdges, TwelveEdgesOfLengthAlongOneAxis) {
  auto e = boxEdges({1.f, 2.f, 3.f});
  ASSERT_EQ(e.size(), 24u);
  int perAxis[3] = {0, 0, 0};
  for (size_t i = 0; i < e.size(); i += 2) {
    Eigen::Vector3f d = (e[i + 1] - e[i]).cwiseAbs();
    int axis;
    d.maxCoeff(&axis);
    EXPECT_FLOAT_EQ(d[axis], axis + 1.f);
    EXPECT_FLOAT_EQ(d.sum(), d[axis]);
    ++perAxis[axis];
  }
  EXPECT_EQ(perAxis[0], 4);
  EXPECT_EQ(perAxis[1], 4);
  EXPECT_EQ(perAxis[2], 4);
}

TEST(OffscreenRenderer, BoxCornersLandOnTheirProjectedPixels) {
  DTF_REQUIRE_GL();
  CameraIntrinsics camera{100, 100, 49.5, 39.5, 100, 80};
  OffscreenRenderer renderer(camera.width, camera.height);
  renderer.setCamera(camera, 0.05f, 5.f);
  renderer.clear();
  Eigen::Matrix4f boxToCamera = pose({0.2f, 0.6f, 0.1f}, {0.f, 0.f, 1.f});
  Eigen::Vector3f size(0.4f, 0.3f, 0.5f);
  renderer.drawBoxLines(boxToCamera, size, {1.f, 0.f, 0.f}, 3.f, 9);
  cv::Mat ids = renderer.readIds();
  for (const auto& corner : boxEdges(size)) {
    Eigen::Vector3d c = (boxToCamera * corner.homogeneous()).head<3>().cast<double>();
    Eigen::Vector2d uv = camera.project(c);
    EXPECT_EQ(ids.at<int>(std::lround(uv.y()), std::lround(uv.x())), 9) << uv.transpose();
  }
  EXPECT_EQ(ids.at<int>(0, 0), -1);
}

}  // namespace
}  // namespace dtf::render

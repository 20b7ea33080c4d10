// The renderer's camera must agree with OpenCV's projection u = fx x/z + cx, v = fy y/z + cy
// (pixel centres at integer coordinates) to within half a pixel, and its depth read-back must be
// the camera z of the surface.
#include <gtest/gtest.h>

#include <random>

#include "gl_test_context.h"
#include "render/offscreen_renderer.h"
#include "render/pinhole_projection.h"
#include "test_scenes.h"

namespace dtf::render {
namespace {

// An odd principal point and unequal focal lengths, so that no symmetry hides an error.
CameraIntrinsics oddCamera() { return {83.3, 91.7, 37.2, 26.9, 80, 60}; }

TEST(PinholeProjection, MapsCameraPointsToOpenCvPixelCentres) {
  CameraIntrinsics camera = oddCamera();
  Eigen::Matrix4f p = pinholeProjection(camera, 0.1f, 10.f);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> xy(-0.4f, 0.4f), z(0.2f, 5.f);
  for (int i = 0; i < 100; ++i) {
    Eigen::Vector3f q(xy(rng), xy(rng), z(rng));
    Eigen::Vector4f clip = p * q.homogeneous();
    Eigen::Vector3f ndc = clip.head<3>() / clip.w();
    // GL window coordinates: x right from the left edge, y up from the bottom edge.
    double xWindow = (ndc.x() + 1) / 2 * camera.width, yWindow = (ndc.y() + 1) / 2 * camera.height;
    Eigen::Vector2d uv = camera.project(q.cast<double>());
    EXPECT_NEAR(xWindow, uv.x() + 0.5, 1e-4);
    EXPECT_NEAR(yWindow, camera.height - (uv.y() + 0.5), 1e-4);
    EXPECT_GT(ndc.z(), -1.f);
    EXPECT_LT(ndc.z(), 1.f);
  }
  // Near and far planes land on the ends of the depth range.
  Eigen::Vector4f nearClip = p * Eigen::Vector4f(0, 0, 0.1f, 1), farClip = p * Eigen::Vector4f(0, 0, 10.f, 1);
  EXPECT_NEAR(nearClip.z() / nearClip.w(), -1.f, 1e-5);
  EXPECT_NEAR(farClip.z() / farClip.w(), 1.f, 1e-5);
}

TEST(OffscreenRenderer, PointLandsOnTheOpenCvPixel) {
  DTF_REQUIRE_GL();
  CameraIntrinsics camera = oddCamera();
  OffscreenRenderer renderer(camera.width, camera.height);
  renderer.setCamera(camera, 0.1f, 10.f);
  renderer.clear();
  // A grid of points, 8 pixels apart, each with its own sub-pixel offset and its own id.
  std::vector<Eigen::Vector2d> expected;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> frac(-0.45, 0.45), depth(0.3, 4.0);
  std::vector<std::unique_ptr<GpuPointCloud>> clouds;
  for (int v = 4; v < camera.height - 4; v += 8)
    for (int u = 4; u < camera.width - 4; u += 8) {
      Eigen::Vector2d uv(u + frac(rng), v + frac(rng));
      Eigen::Vector3d q = camera.backProject(uv.x(), uv.y(), depth(rng));
      PointCloud cloud;
      cloud.points = {q.cast<float>()};
      clouds.push_back(std::make_unique<GpuPointCloud>(cloud));
      renderer.drawPoints(*clouds.back(), Eigen::Matrix4f::Identity(), 1.f, static_cast<int>(expected.size()));
      expected.push_back(uv);
    }
  cv::Mat ids = renderer.readIds();
  std::vector<int> hits(expected.size(), 0);
  double worst = 0;
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u) {
      int id = ids.at<int>(v, u);
      if (id < 0) continue;
      ASSERT_LT(id, static_cast<int>(expected.size()));
      ++hits[id];
      worst = std::max({worst, std::abs(u - expected[id].x()), std::abs(v - expected[id].y())});
    }
  for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i], 1) << "point " << i;
  EXPECT_LE(worst, 0.5) << "largest |pixel - OpenCV projection| over " << expected.size() << " points";
  RecordProperty("worst_pixel_error", std::to_string(worst));
}

TEST(OffscreenRenderer, DepthIsCameraZOfTheSurface) {
  DTF_REQUIRE_GL();
  CameraIntrinsics camera = oddCamera();
  OffscreenRenderer renderer(camera.width, camera.height);
  renderer.setCamera(camera, 0.1f, 10.f);
  renderer.clear();
  // A tilted plane n . p = d covering the view.
  const Eigen::Vector3f n = Eigen::Vector3f(0.3f, -0.2f, 1.f).normalized();
  const float d = 1.5f;
  Eigen::Vector3f a = n.unitOrthogonal(), b = n.cross(a);
  TriangleMesh quad;
  for (auto [s, t] : {std::pair{-5.f, -5.f}, {5.f, -5.f}, {5.f, 5.f}, {-5.f, 5.f}})
    quad.vertices.push_back(n * d + s * a + t * b);
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  GpuMesh mesh(quad);
  renderer.drawMesh(mesh, Eigen::Matrix4f::Identity(), 5);
  cv::Mat depth = renderer.readDepthMetres(), ids = renderer.readIds();
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      ASSERT_EQ(ids.at<int>(v, u), 5);
      // The ray through pixel centre (u, v) meets the plane at z = d / (n . ray(z = 1)).
      Eigen::Vector3d ray = camera.backProject(u, v, 1.0);
      double z = d / n.cast<double>().dot(ray);
      ASSERT_NEAR(depth.at<float>(v, u), z, 1e-4 * z) << "pixel " << u << "," << v;
    }
}

TEST(OffscreenRenderer, BackgroundHasNoIdNoDepthAndTheBackgroundColour) {
  DTF_REQUIRE_GL();
  OffscreenRenderer renderer(16, 12);
  renderer.setBackground({1.f, 0.5f, 0.f});
  renderer.clear();
  cv::Mat color = renderer.readColor(), depth = renderer.readDepthMetres(), ids = renderer.readIds();
  cv::Mat attribute = renderer.readAttribute();
  EXPECT_EQ(color.at<cv::Vec3b>(3, 4), cv::Vec3b(0, 128, 255));  // BGR of (1, 0.5, 0)
  EXPECT_EQ(cv::countNonZero(depth), 0);
  EXPECT_EQ(cv::countNonZero(ids != -1), 0);
  EXPECT_EQ(cv::countNonZero(attribute.reshape(1)), 0);
}

}  // namespace
}  // namespace dtf::render

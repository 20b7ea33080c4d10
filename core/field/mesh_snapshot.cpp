#include "core/field/mesh_snapshot.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace dtf {

cv::Mat snapshotMesh(const TriangleMesh& mesh, int size, const Eigen::Vector3f& colorBgr) {
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  if (mesh.empty()) return img;
  // View: 35 degrees azimuth, 25 degrees elevation; image x right, y down (world y up).
  Eigen::Matrix3f r = (Eigen::AngleAxisf(0.44f, Eigen::Vector3f::UnitX()) *
                       Eigen::AngleAxisf(-0.61f, Eigen::Vector3f::UnitY())).toRotationMatrix();
  const float scale = size / 1.25f;
  std::vector<Eigen::Vector3f> v(mesh.vertices.size());
  for (size_t i = 0; i < v.size(); ++i) {
    Eigen::Vector3f q = r * mesh.vertices[i];
    v[i] = {size / 2.f + scale * q.x(), size / 2.f - scale * q.y(), q.z()};  // z: towards the viewer
  }
  std::vector<float> depth(static_cast<size_t>(size) * size, -std::numeric_limits<float>::infinity());
  const Eigen::Vector3f light = Eigen::Vector3f(0.3f, 0.5f, 1.f).normalized();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    Eigen::Vector3f n = (r * (mesh.vertices[t[1]] - mesh.vertices[t[0]])).cross(r * (mesh.vertices[t[2]] - mesh.vertices[t[0]]));
    if (n.norm() == 0) continue;
    n.normalize();
    float shade = 0.25f + 0.75f * std::abs(n.dot(light));
    cv::Vec3b col(static_cast<uchar>(255 * colorBgr[0] * shade), static_cast<uchar>(255 * colorBgr[1] * shade),
                  static_cast<uchar>(255 * colorBgr[2] * shade));
    int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    int x1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    int y1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    float area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(area) < 1e-12f) continue;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        float px = x + 0.5f, py = y + 0.5f;
        float w0 = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area;
        float w1 = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area;
        float w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        float z = w0 * a.z() + w1 * b.z() + w2 * c.z();
        float& d = depth[static_cast<size_t>(y) * size + x];
        if (z <= d) continue;
        d = z;
        img.at<cv::Vec3b>(y, x) = col;
      }
  }
  return img;
}

}  // namespace dtf

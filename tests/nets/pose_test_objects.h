// Small synthetic pose samples for the pose tests: boxes of a few aspect ratios under random
// poses, observed as the points of their faces that look towards the camera (no data set needed).
#pragma once
#include <Eigen/Geometry>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/samples/pose_sample.h"

namespace dtf::test {

// Points on the surface of the box [-e/2, e/2] (e scaled to diagonal 1), with their normals.
inline void boxSurface(const Eigen::Vector3d& extents, int count, std::mt19937& rng, std::vector<Eigen::Vector3f>& points,
                       std::vector<Eigen::Vector3f>* normals = nullptr) {
  const Eigen::Vector3d e = extents / extents.norm();
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::uniform_int_distribution<int> face(0, 5);
  for (int i = 0; i < count; ++i) {
    int f = face(rng), axis = f / 2;
    Eigen::Vector3d p(u(rng) * e.x(), u(rng) * e.y(), u(rng) * e.z());
    p[axis] = (f % 2 ? 0.5 : -0.5) * e[axis];
    points.push_back(p.cast<float>());
    if (normals) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = f % 2 ? 1.f : -1.f;
      normals->push_back(n);
    }
  }
}

struct PoseToyData {
  std::vector<PoseTrainingSample> samples;
  std::map<std::string, std::vector<Eigen::Vector3f>> modelPoints;
};

// `count` samples of three box "instances" (categories camera, laptop, mug: not symmetric).
inline PoseToyData makePoseToyData(int count, uint32_t seed) {
  std::mt19937 rng(seed);
  PoseToyData d;
  const std::vector<std::pair<std::string, Eigen::Vector3d>> shapes = {
      {"camera_0000", {0.12, 0.08, 0.06}}, {"laptop_0000", {0.30, 0.22, 0.25}}, {"mug_0000", {0.12, 0.10, 0.09}}};
  const Category cats[3] = {Category::Camera, Category::Laptop, Category::Mug};
  for (int k = 0; k < 3; ++k) boxSurface(shapes[k].second, 256, rng, d.modelPoints[shapes[k].first]);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const int k = i % 3;
    PoseTrainingSample s;
    s.category = cats[k];
    s.instance = shapes[k].first;
    s.pose.R = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    s.pose.t = Eigen::Vector3d(0.2 * u(rng), 0.1 * u(rng), 0.8 + 0.2 * u(rng));
    s.pose.size = shapes[k].second;
    std::vector<Eigen::Vector3f> pts, normals;
    boxSurface(shapes[k].second, 600, rng, pts, &normals);
    const double scale = s.pose.size.norm();
    for (size_t j = 0; j < pts.size(); ++j) {
      Eigen::Vector3d p = s.pose.R * (scale * pts[j].cast<double>()) + s.pose.t;
      Eigen::Vector3d n = s.pose.R * normals[j].cast<double>();
      if (n.dot(p) < 0) s.points.push_back(p.cast<float>());  // faces turned towards the camera
    }
    d.samples.push_back(std::move(s));
  }
  return d;
}

}  // namespace dtf::test

#include "core/data/scene_shadows.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace dtf {
namespace {

// Offset of a ray's origin along the light: keeps a point that lies on a touching neighbour's
// surface (an object standing on the table) from shadowing itself through rounding.
constexpr float kRayStartM = 1e-4f;

bool rayHitsBox(const Eigen::Vector3f& o, const Eigen::Vector3f& inv, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  float t0 = 0.0f, t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    float n = (lo[a] - o[a]) * inv[a], f = (hi[a] - o[a]) * inv[a];
    if (n > f) std::swap(n, f);
    // NaN (0 * inf, a ray in the box's plane) compares false and leaves the interval as it is.
    if (n > t0) t0 = n;
    if (f < t1) t1 = f;
    if (t0 > t1) return false;
  }
  return true;
}

// Moller-Trumbore, any hit in front of the origin.
bool rayHitsTriangle(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                     const Eigen::Vector3f& c) {
  const Eigen::Vector3f e1 = b - a, e2 = c - a;
  const Eigen::Vector3f pv = d.cross(e2);
  const float det = e1.dot(pv);
  if (std::fabs(det) < 1e-12f) return false;
  const float inv = 1.0f / det;
  const Eigen::Vector3f tv = o - a;
  const float u = tv.dot(pv) * inv;
  if (u < 0.0f || u > 1.0f) return false;
  const Eigen::Vector3f qv = tv.cross(e1);
  const float v = d.dot(qv) * inv;
  if (v < 0.0f || u + v > 1.0f) return false;
  return e2.dot(qv) * inv > 0.0f;
}

}  // namespace

SceneShadowCaster::SceneShadowCaster(const SceneCatalog& catalog, const SceneLayout& layout)
    : catalog_(catalog), layout_(layout), towardsLight_(layout.light.towardsLight.normalized().cast<float>()) {
  // Two unit directions across the light and the offset towards the disc's points at 45 degrees.
  discU_ = (std::fabs(towardsLight_.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY()).cross(towardsLight_).normalized();
  discV_ = towardsLight_.cross(discU_);
  lightSpread_ = static_cast<float>(std::tan(std::max(0.0, layout.light.lightRadiusRad)) / std::sqrt(2.0));
  for (int k = 0; k < static_cast<int>(layout.objects.size()); ++k) {
    const SceneObject& o = layout.objects[k];
    const SceneModel& m = sceneModel(catalog, o);
    const Eigen::Matrix3d R = objectToWorldRotation(o);
    const int base = static_cast<int>(soup_.vertices.size());
    for (const auto& v : m.mesh.vertices)
      soup_.vertices.push_back((R * (m.scaleM * v.cast<double>()) + o.positionM).cast<float>());
    for (const auto& t : m.mesh.triangles) {
      soup_.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
      owner_.push_back(k);
    }
  }
  bvh_ = std::make_unique<TriangleBvh>(soup_);
}

bool SceneShadowCaster::occluded(const Eigen::Vector3d& p, int skipObject, const Eigen::Vector3f* direction) const {
  const auto& nodes = bvh_->nodes();
  if (nodes.empty()) return false;
  const Eigen::Vector3f& d = direction ? *direction : towardsLight_;
  const Eigen::Vector3f o = p.cast<float>() + kRayStartM * d;
  const Eigen::Vector3f inv = d.cwiseInverse();
  const auto& order = bvh_->order();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const TriangleBvh::Node& node = nodes[stack[--top]];
    if (!rayHitsBox(o, inv, node.lo, node.hi)) continue;
    if (node.leaf()) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int tri = order[k];
        if (owner_[tri] == skipObject) continue;
        const auto& t = soup_.triangles[tri];
        if (rayHitsTriangle(o, d, soup_.vertices[t[0]], soup_.vertices[t[1]], soup_.vertices[t[2]])) return true;
      }
    } else if (top + 2 <= 128) {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return false;
}

std::vector<float> SceneShadowCaster::objectLit(int k) const {
  const SceneObject& o = layout_.objects.at(k);
  const SceneModel& m = sceneModel(catalog_, o);
  const Eigen::Matrix3d R = objectToWorldRotation(o);
  const Eigen::Vector3d l = towardsLight_.cast<double>();
  std::vector<float> lit(m.mesh.vertices.size(), 1.0f);
  for (size_t i = 0; i < lit.size(); ++i) {
    if ((R * m.mesh.normals[i].cast<double>()).dot(l) <= 0.0) continue;
    const Eigen::Vector3d p = R * (m.scaleM * m.mesh.vertices[i].cast<double>()) + o.positionM;
    if (occluded(p, k)) lit[i] = 0.0f;
  }
  return lit;
}

std::vector<float> SceneShadowCaster::worldMeshLit(const TriangleMesh& mesh, float spacingM) const {
  std::vector<float> lit(mesh.vertices.size(), 1.0f);
  for (size_t i = 0; i < lit.size(); ++i) {
    const Eigen::Vector3f& n = mesh.normals[i];
    if (n.dot(towardsLight_) <= 0.0f) continue;
    const Eigen::Vector3d p = mesh.vertices[i].cast<double>();
    if (spacingM <= 0.0f) {
      if (occluded(p)) lit[i] = 0.0f;
      continue;
    }
    const Eigen::Vector3f a = (std::fabs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY()).cross(n).normalized();
    const Eigen::Vector3d da = (0.5f * spacingM * a).cast<double>(), db = (0.5f * spacingM * n.cross(a)).cast<double>();
    int blocked = 0;
    for (int s = 0; s < 4; ++s) {
      // The disc's points pair with the opposite corners, so that no ray of the four repeats
      // another's offset in both position and direction.
      const Eigen::Vector3f dir =
          (towardsLight_ + lightSpread_ * ((s & 1 ? -1.0f : 1.0f) * discU_ + (s & 2 ? -1.0f : 1.0f) * discV_)).normalized();
      blocked += occluded(p + (s & 1 ? da : -da) + (s & 2 ? db : -db), -1, &dir);
    }
    lit[i] = 1.0f - 0.25f * static_cast<float>(blocked);
  }
  return lit;
}

SceneShadowMaps castSceneShadows(const SceneCatalog& catalog, const SceneLayout& layout, const TriangleMesh& table,
                                 float tableSpacingM) {
  SceneShadowMaps maps;
  if (!layout.light.castShadows) return maps;
  const SceneShadowCaster caster(catalog, layout);
  for (int k = 0; k < static_cast<int>(layout.objects.size()); ++k) maps.objects.push_back(caster.objectLit(k));
  maps.table = caster.worldMeshLit(table, tableSpacingM);
  return maps;
}

}  // namespace dtf

#include "core/data/scene_table.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/data/grid_triangles.h"
namespace dtf {
namespace {

void addGrid(TriangleMesh& m, const Eigen::Vector3f& origin, const Eigen::Vector3f& du, const Eigen::Vector3f& dv,
             int nu, int nv, const Eigen::Vector3f& normal) {
  const int base = static_cast<int>(m.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      m.vertices.push_back(origin + du * (float(i) / nu) + dv * (float(j) / nv));
      m.normals.push_back(normal);
    }
  const bool flip = du.cross(dv).dot(normal) < 0;
  appendGridTriangles(m, base, nu, nv, flip);
}

}  // namespace

TriangleMesh makeTableMesh(double halfSizeM, int cells) {
  TriangleMesh m;
  const float h = static_cast<float>(halfSizeM), t = 0.04f;
  addGrid(m, {-h, 0, -h}, {2 * h, 0, 0}, {0, 0, 2 * h}, cells, cells, {0, 1, 0});
  addGrid(m, {-h, -t, h}, {2 * h, 0, 0}, {0, t, 0}, 8, 1, {0, 0, 1});
  addGrid(m, {-h, -t, -h}, {2 * h, 0, 0}, {0, t, 0}, 8, 1, {0, 0, -1});
  addGrid(m, {h, -t, -h}, {0, 0, 2 * h}, {0, t, 0}, 8, 1, {1, 0, 0});
  addGrid(m, {-h, -t, -h}, {0, 0, 2 * h}, {0, t, 0}, 8, 1, {-1, 0, 0});
  return m;
}

TriangleMesh makeFloorMesh(double heightM) {
  TriangleMesh m;
  addGrid(m, {-6, static_cast<float>(-heightM), -6}, {12, 0, 0}, {0, 0, 12}, 24, 24, {0, 1, 0});
  return m;
}

std::vector<Eigen::Vector3f> tableAlbedo(const TriangleMesh& table, const SceneLayout& layout, const SceneCatalog& catalog) {
  const TableAppearance& a = layout.table;
  const float ca = std::cos(a.grainAngle), sa = std::sin(a.grainAngle);
  // Shadow discs: pushed away from the light by half the object's height, widened likewise.
  struct Shadow {
    Eigen::Vector2d centre;
    double radius;
  };
  std::vector<Shadow> shadows;
  const Eigen::Vector3d& l = layout.light.towardsLight;
  const Eigen::Vector2d away = -Eigen::Vector2d(l.x(), l.z()) / std::max(0.2, l.y());
  for (const auto& o : layout.objects) {
    const SceneModel& m = sceneModel(catalog, o);
    const double height = m.sizeM.y();
    if (layout.light.castShadows)  // the light's own shadow is cast (scene_shadows.h): keep the contact darkening only
      shadows.push_back({Eigen::Vector2d(o.positionM.x(), o.positionM.z()), 1.1 * m.footprintRadius * m.scaleM});
    else
      shadows.push_back({Eigen::Vector2d(o.positionM.x(), o.positionM.z()) + 0.5 * height * away,
                         m.footprintRadius * m.scaleM + 0.3 * height * away.norm()});
  }
  std::vector<Eigen::Vector3f> albedo(table.vertices.size());
  for (size_t i = 0; i < albedo.size(); ++i) {
    const Eigen::Vector3f& p = table.vertices[i];
    const float s = p.x() * ca + p.z() * sa, t = -p.x() * sa + p.z() * ca;
    // Grain: fine lines across the boards (t), gently bent by noise along them (s), with fibres.
    const float warp = 1.6f * valueNoise3(Eigen::Vector3f(1.5f * s, 4.0f * t, 0.0f), a.seed);
    const float grain = 0.5f + 0.5f * std::sin(2.0f * float(M_PI) * a.grainFrequency * t + 2.5f * warp);
    const float fibre = 0.92f + 0.16f * valueNoise3(Eigen::Vector3f(2.0f * s, 30.0f * t, 1.0f), a.seed ^ 0x9e37ull);
    const float w = grain * grain * grain;
    Eigen::Vector3f c = ((1.0f - w) * a.colorA + w * a.colorB) * fibre;
    if (p.y() > -1e-6f) {
      double shade = 1.0;
      for (const auto& sh : shadows) {
        const double d = (Eigen::Vector2d(p.x(), p.z()) - sh.centre).norm() / sh.radius;
        shade *= 1.0 - 0.45 * std::exp(-d * d * 1.3);
      }
      c *= static_cast<float>(shade);
    }
    albedo[i] = c;
  }
  return albedo;
}

std::vector<Eigen::Vector3f> floorAlbedo(const TriangleMesh& floor, const SceneLayout& layout) {
  std::vector<Eigen::Vector3f> albedo(floor.vertices.size());
  for (size_t i = 0; i < albedo.size(); ++i)
    albedo[i] = layout.table.floorColor * (0.85f + 0.3f * valueNoise3(floor.vertices[i], layout.table.seed ^ 0xf100ull));
  return albedo;
}

}  // namespace dtf

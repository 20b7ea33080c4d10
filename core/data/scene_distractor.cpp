#include "core/data/scene_distractor.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace dtf {
namespace {

constexpr float kPi = static_cast<float>(M_PI);

// Appends a quad (a, b, c, d counter-clockwise from outside) with one flat normal.
void addQuad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
             const Eigen::Vector3f& d, const Eigen::Vector3f& n) {
  const int i = static_cast<int>(m.vertices.size());
  for (const auto& p : {a, b, c, d}) {
    m.vertices.push_back(p);
    m.normals.push_back(n);
  }
  m.triangles.emplace_back(i, i + 1, i + 2);
  m.triangles.emplace_back(i, i + 2, i + 3);
}

// A flat disc at height y facing +y (up) or -y, as a fan around its centre.
void addDisc(TriangleMesh& m, float radius, float y, bool up, int slices) {
  const int centre = static_cast<int>(m.vertices.size());
  const Eigen::Vector3f n(0, up ? 1.0f : -1.0f, 0);
  m.vertices.emplace_back(0, y, 0);
  m.normals.push_back(n);
  for (int s = 0; s < slices; ++s) {
    const float a = 2 * kPi * s / slices;
    m.vertices.emplace_back(radius * std::cos(a), y, radius * std::sin(a));
    m.normals.push_back(n);
  }
  for (int s = 0; s < slices; ++s) {
    const int a = centre + 1 + s, b = centre + 1 + (s + 1) % slices;
    // Angle grows from +x towards +z; seen from above (+y) that is clockwise, so reverse for up.
    if (up) m.triangles.emplace_back(centre, b, a);
    else m.triangles.emplace_back(centre, a, b);
  }
}

}  // namespace

const char* distractorKindName(DistractorKind kind) {
  switch (kind) {
    case DistractorKind::Box: return "box";
    case DistractorKind::Sphere: return "sphere";
    case DistractorKind::Cylinder: return "cylinder";
    case DistractorKind::Torus: return "torus";
    case DistractorKind::Cone: return "cone";
  }
  return "unknown";
}

TriangleMesh makeBoxMesh(const Eigen::Vector3f& h) {
  TriangleMesh m;
  const float x = h.x(), y = h.y(), z = h.z();
  addQuad(m, {x, -y, -z}, {x, y, -z}, {x, y, z}, {x, -y, z}, {1, 0, 0});
  addQuad(m, {-x, -y, z}, {-x, y, z}, {-x, y, -z}, {-x, -y, -z}, {-1, 0, 0});
  addQuad(m, {-x, y, -z}, {-x, y, z}, {x, y, z}, {x, y, -z}, {0, 1, 0});
  addQuad(m, {-x, -y, z}, {-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {0, -1, 0});
  addQuad(m, {-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}, {0, 0, 1});
  addQuad(m, {x, -y, -z}, {-x, -y, -z}, {-x, y, -z}, {x, y, -z}, {0, 0, -1});
  return m;
}

TriangleMesh makeSphereMesh(float r, int slices, int stacks) {
  TriangleMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const float theta = kPi * i / stacks;  // from +y (top) down
    for (int s = 0; s <= slices; ++s) {
      const float phi = 2 * kPi * s / slices;
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      m.vertices.push_back(r * n);
      m.normals.push_back(n);
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i)
    for (int s = 0; s < slices; ++s) {
      const int a = i * row + s, b = a + 1, c = a + row, d = c + 1;
      // phi grows towards +z: (a, b, d) is counter-clockwise seen from outside.
      if (i > 0) m.triangles.emplace_back(a, b, c);
      if (i < stacks - 1) m.triangles.emplace_back(b, d, c);
    }
  // The seam and poles duplicate positions; weld them so the mesh is watertight.
  std::vector<int> remap(m.vertices.size());
  for (int i = 0; i <= stacks; ++i)
    for (int s = 0; s <= slices; ++s) {
      int target = i * row + (s == slices ? 0 : s);
      if (i == 0) target = 0;
      if (i == stacks) target = stacks * row;
      remap[i * row + s] = target;
    }
  for (auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) t[k] = remap[t[k]];
  return m;
}

TriangleMesh makeCylinderMesh(float r, float height, int slices) {
  TriangleMesh m;
  const float h = 0.5f * height;
  const int base = 0;
  for (int s = 0; s < slices; ++s) {
    const float a = 2 * kPi * s / slices;
    const Eigen::Vector3f n(std::cos(a), 0, std::sin(a));
    m.vertices.push_back(Eigen::Vector3f(r * n.x(), -h, r * n.z()));
    m.normals.push_back(n);
    m.vertices.push_back(Eigen::Vector3f(r * n.x(), h, r * n.z()));
    m.normals.push_back(n);
  }
  for (int s = 0; s < slices; ++s) {
    const int a = base + 2 * s, b = base + 2 * ((s + 1) % slices);
    m.triangles.emplace_back(a, a + 1, b + 1);
    m.triangles.emplace_back(a, b + 1, b);
  }
  addDisc(m, r, h, true, slices);
  addDisc(m, r, -h, false, slices);
  return m;
}

TriangleMesh makeConeMesh(float r, float height, int slices) {
  TriangleMesh m;
  const float h = 0.5f * height;
  const float slope = r / height;  // normal tilt
  for (int s = 0; s < slices; ++s) {
    const float a0 = 2 * kPi * s / slices, a1 = 2 * kPi * (s + 1) / slices, am = 0.5f * (a0 + a1);
    auto normal = [&](float a) { return Eigen::Vector3f(std::cos(a), slope, std::sin(a)).normalized(); };
    const int i = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(r * std::cos(a0), -h, r * std::sin(a0));
    m.normals.push_back(normal(a0));
    m.vertices.emplace_back(0, h, 0);
    m.normals.push_back(normal(am));
    m.vertices.emplace_back(r * std::cos(a1), -h, r * std::sin(a1));
    m.normals.push_back(normal(a1));
    m.triangles.emplace_back(i, i + 1, i + 2);
  }
  addDisc(m, r, -h, false, slices);
  return m;
}

TriangleMesh makeTorusMesh(float R, float r, int slices, int sides) {
  TriangleMesh m;
  for (int i = 0; i < slices; ++i) {
    const float a = 2 * kPi * i / slices;
    const Eigen::Vector3f radial(std::cos(a), 0, std::sin(a));
    for (int j = 0; j < sides; ++j) {
      const float b = 2 * kPi * j / sides;
      const Eigen::Vector3f n = std::cos(b) * radial + std::sin(b) * Eigen::Vector3f::UnitY();
      m.vertices.push_back(R * radial + r * n);
      m.normals.push_back(n);
    }
  }
  for (int i = 0; i < slices; ++i)
    for (int j = 0; j < sides; ++j) {
      const int a = i * sides + j, b = ((i + 1) % slices) * sides + j;
      const int c = i * sides + (j + 1) % sides, d = ((i + 1) % slices) * sides + (j + 1) % sides;
      m.triangles.emplace_back(a, c, d);
      m.triangles.emplace_back(a, d, b);
    }
  return m;
}

void normalizeToUnitDiagonal(TriangleMesh& mesh) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  const float diagonal = (hi - lo).norm();
  for (auto& v : mesh.vertices) v = (v - centre) / diagonal;
}

DistractorShape sampleDistractor(Rng& rng, int index) {
  DistractorShape d;
  // No plain cylinders: one with a can's proportions would be a can labelled as clutter.
  constexpr DistractorKind kKinds[] = {DistractorKind::Box, DistractorKind::Sphere, DistractorKind::Torus,
                                       DistractorKind::Cone};
  d.kind = kKinds[rng.below(4)];
  switch (d.kind) {
    case DistractorKind::Box:
      d.mesh = makeBoxMesh(Eigen::Vector3f(rng.uniform(0.2, 1.0), rng.uniform(0.1, 1.0), rng.uniform(0.2, 1.0)));
      break;
    case DistractorKind::Sphere: d.mesh = makeSphereMesh(1.0f, 40, 20); break;
    case DistractorKind::Cylinder:
      d.mesh = makeCylinderMesh(1.0f, static_cast<float>(rng.uniform(0.3, 4.0)), 48);
      break;
    case DistractorKind::Torus:
      d.mesh = makeTorusMesh(1.0f, static_cast<float>(rng.uniform(0.2, 0.5)), 48, 20);
      break;
    case DistractorKind::Cone:
      d.mesh = makeConeMesh(1.0f, static_cast<float>(rng.uniform(0.8, 3.0)), 48);
      break;
  }
  normalizeToUnitDiagonal(d.mesh);
  d.scaleM = rng.uniform(0.06, 0.22);
  char name[64];
  std::snprintf(name, sizeof(name), "distractor_%s_%02d", distractorKindName(d.kind), index);
  d.name = name;
  return d;
}

}  // namespace dtf

#include "core/data/scene_distractor.h"

#include <Eigen/Geometry>
#include <array>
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

// A flat-coloured quad: addQuad plus one colour at its four vertices.
void addColoredQuad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                    const Eigen::Vector3f& d, const Eigen::Vector3f& n, const Eigen::Vector3f& color) {
  addQuad(m, a, b, c, d, n);
  for (int k = 0; k < 4; ++k) m.colors.push_back(color);
}

// The six faces of the box [lo, hi], coloured by face (+x, -x, +y, -y, +z, -z); a face whose
// colour has a negative red channel is left out (the caller draws it as a raster instead).
void addColoredBox(TriangleMesh& m, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi,
                   const std::array<Eigen::Vector3f, 6>& faceColor) {
  const float x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  auto face = [&](int f, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                  const Eigen::Vector3f& d, const Eigen::Vector3f& n) {
    if (faceColor[f].x() >= 0) addColoredQuad(m, a, b, c, d, n, faceColor[f]);
  };
  face(0, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0});
  face(1, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {x0, y0, z0}, {-1, 0, 0});
  face(2, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {0, 1, 0});
  face(3, {x0, y0, z1}, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {0, -1, 0});
  face(4, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});
  face(5, {x1, y0, z0}, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {0, 0, -1});
}

// A printed top face at height y over [x0, x1] x [z0, z1]: cell (i, j) of the raster (i along x,
// j along z) gets colour color(i, j), each cell its own vertices so the print stays sharp.
template <typename ColorFn>
void addRasterTop(TriangleMesh& m, float x0, float x1, float z0, float z1, float y, int nx, int nz, ColorFn color) {
  const float dx = (x1 - x0) / nx, dz = (z1 - z0) / nz;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) {
      const float a = x0 + i * dx, b = a + dx, c = z0 + j * dz, d = c + dz;
      addColoredQuad(m, {a, y, c}, {a, y, d}, {b, y, d}, {b, y, c}, {0, 1, 0}, color(i, j));
    }
}

const Eigen::Vector3f kSkip(-1, -1, -1);

std::array<Eigen::Vector3f, 6> uniformFaces(const Eigen::Vector3f& c) { return {c, c, c, c, c, c}; }

Eigen::Vector3f grey(double v) { return Eigen::Vector3f::Constant(static_cast<float>(v)); }

Eigen::Vector3f randomColor(Rng& rng, double minSat, double maxSat, double minVal, double maxVal) {
  // HSV to RGB, kept local so the distractor meshes need nothing of the appearance code.
  const float h = static_cast<float>(rng.uniform()) * 6.0f, s = static_cast<float>(rng.uniform(minSat, maxSat)),
              v = static_cast<float>(rng.uniform(minVal, maxVal));
  const int k = static_cast<int>(h) % 6;
  const float f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (k) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

// A marker board: a thin white board printed with a chessboard, a grid of ArUco-like markers
// (black border, random 4 x 4 bits) or one large marker, with a white margin.
TriangleMesh makeBoardMesh(Rng& rng) {
  const float w = static_cast<float>(rng.uniform(0.18, 0.45)), d = w * static_cast<float>(rng.uniform(0.6, 1.0)),
              t = static_cast<float>(rng.uniform(0.003, 0.008));
  const Eigen::Vector3f white = grey(rng.uniform(0.8, 0.95)), black = grey(rng.uniform(0.03, 0.09));
  std::vector<std::vector<bool>> dark;  // [i][j], i along x
  const int style = static_cast<int>(rng.below(3));
  if (style == 0) {  // chessboard with a one-square margin
    const int nx = 5 + static_cast<int>(rng.below(5)), nz = std::max(3, static_cast<int>(std::lround(nx * d / w)));
    dark.assign(nx + 2, std::vector<bool>(nz + 2, false));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < nz; ++j) dark[i + 1][j + 1] = (i + j) % 2 == 0;
  } else {
    const int mx = style == 1 ? 2 + static_cast<int>(rng.below(3)) : 1;
    const int mz = style == 1 ? std::max(1, static_cast<int>(std::lround(mx * d / w))) : 1;
    // Each marker is 6 x 6 cells (border + 4 x 4 bits), markers one cell apart, one cell margin.
    dark.assign(mx * 7 + 1, std::vector<bool>(mz * 7 + 1, false));
    for (int a = 0; a < mx; ++a)
      for (int b = 0; b < mz; ++b)
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) {
            const bool border = i == 0 || j == 0 || i == 5 || j == 5;
            dark[1 + 7 * a + i][1 + 7 * b + j] = border || rng.below(2) == 0;
          }
  }
  TriangleMesh m;
  const Eigen::Vector3f edge = white * 0.85f;
  addColoredBox(m, {-w / 2, 0, -d / 2}, {w / 2, t, d / 2}, {edge, edge, kSkip, edge, edge, edge});
  addRasterTop(m, -w / 2, w / 2, -d / 2, d / 2, t, static_cast<int>(dark.size()), static_cast<int>(dark[0].size()),
               [&](int i, int j) { return dark[i][j] ? black : white; });
  return m;
}

// A sheet of paper (or a card, a sticky note) with lines of "words": runs of grey cells.
TriangleMesh makePaperMesh(Rng& rng) {
  const bool a4 = rng.uniform() < 0.6;
  const float w = a4 ? 0.21f : static_cast<float>(rng.uniform(0.08, 0.2));
  const float d = a4 ? 0.297f : w * static_cast<float>(rng.uniform(0.7, 1.5));
  const float t = static_cast<float>(rng.uniform(0.0008, 0.002));
  const Eigen::Vector3f paper = rng.uniform() < 0.75 ? Eigen::Vector3f(grey(rng.uniform(0.82, 0.95)))
                                                     : randomColor(rng, 0.2, 0.5, 0.75, 0.95);
  const Eigen::Vector3f ink = rng.uniform() < 0.8 ? grey(rng.uniform(0.15, 0.35)) : randomColor(rng, 0.5, 0.9, 0.2, 0.5);
  // Cells about 6 mm wide (along x, the reading direction) and 4 mm high; lines every other row.
  const int nx = std::max(6, static_cast<int>(w / 0.006f)), nz = std::max(6, static_cast<int>(d / 0.004f));
  std::vector<std::vector<bool>> dark(nx, std::vector<bool>(nz, false));
  const int margin = std::max(1, nx / 10);
  for (int j = 2; j + 2 < nz; j += 2) {
    if (rng.uniform() < 0.12) continue;  // paragraph break
    const int end = rng.uniform() < 0.2 ? margin + static_cast<int>(rng.below(std::max(1, nx - 2 * margin)))
                                        : nx - margin;
    for (int i = margin; i < end;) {
      const int word = 1 + static_cast<int>(rng.below(4));
      for (int k = 0; k < word && i < end; ++k, ++i) dark[i][j] = true;
      ++i;  // the space
    }
  }
  TriangleMesh m;
  addColoredBox(m, {-w / 2, 0, -d / 2}, {w / 2, t, d / 2}, {paper, paper, kSkip, paper, paper, paper});
  addRasterTop(m, -w / 2, w / 2, -d / 2, d / 2, t, nx, nz, [&](int i, int j) {
    return dark[i][j] ? Eigen::Vector3f(0.35f * paper + 0.65f * ink) : paper;
  });
  return m;
}

// A book: a cover-coloured box (top, bottom and spine) with cream page edges on the other three
// sides and a title band across the cover; lying flat, or standing on its bottom edge.
TriangleMesh makeBookMesh(Rng& rng) {
  const float w = static_cast<float>(rng.uniform(0.12, 0.24)), d = static_cast<float>(rng.uniform(0.17, 0.3)),
              t = static_cast<float>(rng.uniform(0.012, 0.05));
  const Eigen::Vector3f cover = randomColor(rng, 0.2, 0.9, 0.15, 0.85);
  const Eigen::Vector3f band = rng.uniform() < 0.5 ? randomColor(rng, 0.0, 0.9, 0.3, 0.95) : Eigen::Vector3f(0.9f * cover);
  const Eigen::Vector3f pages = Eigen::Vector3f(0.92f, 0.89f, 0.8f) * static_cast<float>(rng.uniform(0.85, 1.0));
  TriangleMesh m;
  addColoredBox(m, {-w / 2, 0, -d / 2}, {w / 2, t, d / 2}, {pages, cover, kSkip, cover, pages, pages});
  const int bandStart = 2 + static_cast<int>(rng.below(5));
  addRasterTop(m, -w / 2, w / 2, -d / 2, d / 2, t, 1, 10,
               [&](int, int j) { return j >= bandStart && j < bandStart + 2 ? band : cover; });
  if (rng.uniform() < 0.35) {  // standing: turn +z up (x, y, z) -> (x, -z, y)
    for (auto* list : {&m.vertices, &m.normals})
      for (auto& v : *list) v = Eigen::Vector3f(v.x(), -v.z(), v.y());
  }
  return m;
}

// A keyboard: a low slab with rows of key caps (small boxes) and a space bar.
TriangleMesh makeKeyboardMesh(Rng& rng) {
  const int cols = 12 + static_cast<int>(rng.below(4)), rows = 5 + static_cast<int>(rng.below(2));
  const float pitch = static_cast<float>(rng.uniform(0.017, 0.02)), margin = static_cast<float>(rng.uniform(0.008, 0.02));
  const float w = cols * pitch + 2 * margin, d = rows * pitch + 2 * margin;
  const float base = static_cast<float>(rng.uniform(0.01, 0.02)), keyHeight = static_cast<float>(rng.uniform(0.004, 0.008));
  const bool darkBody = rng.uniform() < 0.6;
  const Eigen::Vector3f body = grey(darkBody ? rng.uniform(0.05, 0.2) : rng.uniform(0.6, 0.85));
  const Eigen::Vector3f key = grey(darkBody ? rng.uniform(0.08, 0.25) : rng.uniform(0.75, 0.95));
  const Eigen::Vector3f keySide = 0.8f * key;
  TriangleMesh m;
  addColoredBox(m, {-w / 2, 0, -d / 2}, {w / 2, base, d / 2}, uniformFaces(body));
  const float gap = 0.15f * pitch;
  auto addKey = [&](float x0, float x1, float z0, float z1) {
    addColoredBox(m, {x0 + gap / 2, base, z0 + gap / 2}, {x1 - gap / 2, base + keyHeight, z1 - gap / 2},
                  {keySide, keySide, key, kSkip, keySide, keySide});
  };
  const float x0 = -w / 2 + margin, z0 = -d / 2 + margin;
  for (int r = 0; r < rows; ++r) {
    const float za = z0 + r * pitch, zb = za + pitch;
    if (r == rows - 1) {  // bottom row: a few keys, the space bar, a few keys
      const int side = cols / 4;
      for (int c = 0; c < side; ++c) addKey(x0 + c * pitch, x0 + (c + 1) * pitch, za, zb);
      addKey(x0 + side * pitch, x0 + (cols - side) * pitch, za, zb);
      for (int c = cols - side; c < cols; ++c) addKey(x0 + c * pitch, x0 + (c + 1) * pitch, za, zb);
    } else {
      for (int c = 0; c < cols; ++c) addKey(x0 + c * pitch, x0 + (c + 1) * pitch, za, zb);
    }
  }
  return m;
}

// A mug-sized printed carton (tea box, milk carton): faces in two colours, a printed band.
TriangleMesh makeCartonMesh(Rng& rng) {
  const float w = static_cast<float>(rng.uniform(0.05, 0.12)), d = static_cast<float>(rng.uniform(0.04, 0.1)),
              h = static_cast<float>(rng.uniform(0.06, 0.2));
  const Eigen::Vector3f a = randomColor(rng, 0.1, 0.9, 0.3, 0.95), b = randomColor(rng, 0.3, 1.0, 0.15, 0.9);
  TriangleMesh m;
  addColoredBox(m, {-w / 2, 0, -d / 2}, {w / 2, h, d / 2}, {b, b, a, a, kSkip, kSkip});
  // Front and back printed in horizontal bands (colour, band, colour) as separate quads.
  const float y1 = h * static_cast<float>(rng.uniform(0.3, 0.5)), y2 = y1 + h * static_cast<float>(rng.uniform(0.1, 0.3));
  const float ys[4] = {0, y1, y2, h};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3f c = k == 1 ? b : a;
    addColoredQuad(m, {-w / 2, ys[k], d / 2}, {w / 2, ys[k], d / 2}, {w / 2, ys[k + 1], d / 2}, {-w / 2, ys[k + 1], d / 2},
                   {0, 0, 1}, c);
    addColoredQuad(m, {w / 2, ys[k], -d / 2}, {-w / 2, ys[k], -d / 2}, {-w / 2, ys[k + 1], -d / 2},
                   {w / 2, ys[k + 1], -d / 2}, {0, 0, -1}, c);
  }
  return m;
}

}  // namespace

const char* distractorKindName(DistractorKind kind) {
  switch (kind) {
    case DistractorKind::Box: return "box";
    case DistractorKind::Sphere: return "sphere";
    case DistractorKind::Cylinder: return "cylinder";
    case DistractorKind::Torus: return "torus";
    case DistractorKind::Cone: return "cone";
    case DistractorKind::Board: return "board";
    case DistractorKind::Paper: return "paper";
    case DistractorKind::Book: return "book";
    case DistractorKind::Keyboard: return "keyboard";
    case DistractorKind::Carton: return "carton";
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
    default: break;  // the clutter kinds come from sampleClutterDistractor
  }
  normalizeToUnitDiagonal(d.mesh);
  d.scaleM = rng.uniform(0.06, 0.22);
  char name[64];
  std::snprintf(name, sizeof(name), "distractor_%s_%02d", distractorKindName(d.kind), index);
  d.name = name;
  return d;
}

DistractorShape sampleClutterDistractor(Rng& rng, int index) {
  DistractorShape d;
  // Boards and papers twice as often: REAL275's tables are covered in them.
  constexpr DistractorKind kKinds[] = {DistractorKind::Board, DistractorKind::Board,    DistractorKind::Paper,
                                       DistractorKind::Paper, DistractorKind::Book,     DistractorKind::Keyboard,
                                       DistractorKind::Carton};
  d.kind = kKinds[rng.below(7)];
  switch (d.kind) {
    case DistractorKind::Board: d.mesh = makeBoardMesh(rng); break;
    case DistractorKind::Paper: d.mesh = makePaperMesh(rng); break;
    case DistractorKind::Book: d.mesh = makeBookMesh(rng); break;
    case DistractorKind::Keyboard: d.mesh = makeKeyboardMesh(rng); break;
    default: d.mesh = makeCartonMesh(rng); break;
  }
  // Built in metres: the metric diagonal is the scale, then into the NOCS convention.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& v : d.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  d.scaleM = (hi - lo).norm();
  normalizeToUnitDiagonal(d.mesh);
  char name[64];
  std::snprintf(name, sizeof(name), "clutter_%s_%02d", distractorKindName(d.kind), index);
  d.name = name;
  return d;
}

}  // namespace dtf

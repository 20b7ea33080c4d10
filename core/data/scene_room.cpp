#include "core/data/scene_room.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/data/grid_triangles.h"
#include "core/data/scene_appearance.h"
#include "core/data/scene_layout.h"

namespace dtf {
namespace {

constexpr float kPi = static_cast<float>(M_PI);
constexpr double kWallCellM = 0.03, kFloorCellM = 0.04, kBoxCellM = 0.025;
constexpr double kWallHeightM = 2.6;

// A uniform number in [0, 1) for an integer lattice cell (tile, plank, board) of a pattern.
float cellRandom(std::uint64_t seed, long long i, long long j) {
  return static_cast<float>(static_cast<double>(hashSeeds(seed, static_cast<std::uint64_t>(i + (1ll << 40)),
                                                          static_cast<std::uint64_t>(j + (1ll << 40))) >>
                                                11) *
                            0x1.0p-53);
}

float noise(const Eigen::Vector3f& p, float frequency, std::uint64_t seed) { return valueNoise3(frequency * p, seed); }

// True when local coordinate u (metres from the grid origin) lies on a line of a lattice of
// period `period` whose lines fall on grid vertices (cell divides period): the grout / seam.
bool onLine(double u, double period, double cell) {
  const double f = std::fmod(u + 0.25 * cell, period);
  return f < 0.5 * cell;
}

// A cell size no larger than maxCell that divides `period`, so the pattern's lines are vertices.
double alignedCell(double period, double maxCell) { return period / std::ceil(period / maxCell - 1e-9); }

// Appends the grid origin + (u du_hat, v dv_hat), u in [0, lenU], v in [0, lenV], vertices every
// `cell` from the origin (the last row and column shorter), facing `normal`; albedo(u, v, p).
template <typename AlbedoFn>
void addGrid(RoomSurface& s, const Eigen::Vector3f& origin, const Eigen::Vector3f& uDir, float lenU,
             const Eigen::Vector3f& vDir, float lenV, const Eigen::Vector3f& normal, double cell, AlbedoFn albedo) {
  const int nu = std::max(1, static_cast<int>(std::ceil(lenU / cell - 1e-6))),
            nv = std::max(1, static_cast<int>(std::ceil(lenV / cell - 1e-6)));
  TriangleMesh& m = s.mesh;
  const int base = static_cast<int>(m.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const float u = std::min(static_cast<float>(i * cell), lenU), v = std::min(static_cast<float>(j * cell), lenV);
      const Eigen::Vector3f p = origin + u * uDir + v * vDir;
      m.vertices.push_back(p);
      m.normals.push_back(normal);
      s.albedo.push_back(albedo(u, v, p).cwiseMax(0.0f).cwiseMin(1.0f));
    }
  const bool flip = uDir.cross(vDir).dot(normal) < 0;
  appendGridTriangles(m, base, nu, nv, flip);
}

Eigen::Vector3f mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float w) { return (1.0f - w) * a + w * b; }

// Wood grain along direction `along` (unit), boards across it: colour A / B in fine lines.
Eigen::Vector3f woodGrain(const Eigen::Vector3f& p, const Eigen::Vector3f& along, const RoomFinish& f, float tint,
                          std::uint64_t seed) {
  const float s = p.dot(along), t = (p - s * along).norm();
  const float warp = 1.6f * noise(Eigen::Vector3f(1.5f * s, 4.0f * t, 0.0f), 1.0f, seed);
  const float grain = 0.5f + 0.5f * std::sin(2.0f * kPi * 12.0f * t + 2.5f * warp);
  return mix(f.colorA, f.colorB, grain * grain * grain) * tint;
}

Eigen::Vector3f wallAlbedo(const RoomWall& w, float u, float v, const Eigen::Vector3f& p, double cell,
                           std::uint64_t seed) {
  const RoomFinish& f = w.look;
  switch (w.finish) {
    case WallFinish::Paint: return f.colorA * (0.95f + 0.08f * noise(p, 2.0f, seed));
    case WallFinish::Tiles: {
      if (onLine(u, f.periodM, cell) || onLine(v, f.periodM, cell)) return f.colorB;
      const long long i = static_cast<long long>(std::floor(u / f.periodM)), j = static_cast<long long>(std::floor(v / f.periodM));
      return f.colorA * (0.94f + 0.1f * cellRandom(seed, i, j));
    }
    case WallFinish::Wallpaper: {
      const float stripe = 0.5f + 0.5f * std::sin(2.0f * kPi * u / static_cast<float>(f.periodM));
      const float motif = noise(Eigen::Vector3f(u, v, 0.0f), 25.0f, seed ^ 0x3a11ull);
      return mix(f.colorA, f.colorB, stripe * stripe) * (0.93f + 0.1f * motif);
    }
    case WallFinish::WoodPanels: {
      if (onLine(u, f.periodM, cell)) return 0.45f * f.colorB;
      const long long i = static_cast<long long>(std::floor(u / f.periodM));
      return woodGrain(p, Eigen::Vector3f::UnitY(), f, 0.88f + 0.2f * cellRandom(seed, i, 7), seed);
    }
  }
  return f.colorA;
}

Eigen::Vector3f floorAlbedoAt(const SceneRoom& r, float u, float v, const Eigen::Vector3f& p, double cell) {
  const RoomFinish& f = r.floorLook;
  const std::uint64_t seed = r.seed ^ 0xf1002ull;
  switch (r.floor) {
    case FloorFinish::Tiles: {
      if (onLine(u, f.periodM, cell) || onLine(v, f.periodM, cell)) return f.colorB;
      const long long i = static_cast<long long>(std::floor(u / f.periodM)), j = static_cast<long long>(std::floor(v / f.periodM));
      return f.colorA * (0.9f + 0.15f * cellRandom(seed, i, j)) * (0.95f + 0.1f * noise(p, 6.0f, seed));
    }
    case FloorFinish::Wood: {
      // Planks across u (width periodM), 1.2 m long along v, seams staggered row by row.
      const long long row = static_cast<long long>(std::floor(u / f.periodM));
      const double offset = 1.2 * cellRandom(seed, row, 1);
      if (onLine(u, f.periodM, cell) || std::fmod(v + offset, 1.2) < 0.5 * cell) return 0.5f * f.colorB;
      const long long plank = static_cast<long long>(std::floor((v + offset) / 1.2));
      return woodGrain(p, Eigen::Vector3f::UnitZ(), f, 0.85f + 0.25f * cellRandom(seed, row, plank), seed);
    }
    case FloorFinish::Carpet:
      return f.colorA * (0.8f + 0.25f * noise(p, 20.0f, seed) + 0.1f * noise(p, 3.0f, seed ^ 7));
    case FloorFinish::Concrete:
      return f.colorA * (0.78f + 0.22f * noise(p, 1.5f, seed) + 0.12f * noise(p, 14.0f, seed ^ 9));
  }
  return f.colorA;
}

Eigen::Vector3f boxAlbedo(const RoomBox& b, const Eigen::Vector3f& p, std::uint64_t seed) {
  switch (b.finish) {
    case BoxFinish::Plain: return b.color * (0.97f + 0.05f * noise(p, 4.0f, seed));
    case BoxFinish::Wood: {
      RoomFinish f{b.color, 0.8f * b.color, 0.2};
      // Grain along the box's longest side.
      const Eigen::Vector3d e = b.hi - b.lo;
      Eigen::Vector3f along = Eigen::Vector3f::UnitY();
      if (e.x() >= e.y() && e.x() >= e.z()) along = Eigen::Vector3f::UnitX();
      else if (e.z() >= e.y()) along = Eigen::Vector3f::UnitZ();
      return woodGrain(p, along, f, 1.0f, seed);
    }
    case BoxFinish::Stone: {
      const float fleck = noise(p, 500.0f, seed ^ 0x57ull);
      const float shade = fleck > 0.84f ? 0.78f : fleck < 0.12f ? 1.1f : 1.0f;
      return b.color * shade * (0.9f + 0.15f * noise(p, 5.0f, seed));
    }
    case BoxFinish::Metal: return b.color * (0.9f + 0.15f * noise(Eigen::Vector3f(p.x(), 30 * p.y(), p.z()), 8.0f, seed));
  }
  return b.color;
}

void addBox(RoomSurface& s, const RoomBox& b, std::uint64_t seed) {
  const Eigen::Vector3f lo = b.lo.cast<float>(), hi = b.hi.cast<float>(), e = hi - lo;
  auto fn = [&](float, float, const Eigen::Vector3f& p) { return boxAlbedo(b, p, seed); };
  const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(), Z = Eigen::Vector3f::UnitZ();
  addGrid(s, {hi.x(), lo.y(), lo.z()}, Z, e.z(), Y, e.y(), X, kBoxCellM, fn);
  addGrid(s, lo, Z, e.z(), Y, e.y(), -X, kBoxCellM, fn);
  addGrid(s, {lo.x(), hi.y(), lo.z()}, X, e.x(), Z, e.z(), Y, kBoxCellM, fn);
  addGrid(s, lo, X, e.x(), Z, e.z(), -Y, kBoxCellM, fn);
  addGrid(s, {lo.x(), lo.y(), hi.z()}, X, e.x(), Y, e.y(), Z, kBoxCellM, fn);
  addGrid(s, lo, X, e.x(), Y, e.y(), -Z, kBoxCellM, fn);
}

// Wall-local coordinates -> world box: lateral l along the wall, height y, depth q out of the wall.
RoomBox wallBox(const RoomWall& w, double l0, double l1, double y0, double y1, double q0, double q1, BoxFinish finish,
                const Eigen::Vector3f& color) {
  RoomBox b;
  b.finish = finish;
  b.color = color;
  const double a = w.distanceM - q1, c = w.distanceM - q0;  // |axis| range
  switch (w.side) {
    case 0: b.lo = {a, y0, l0}, b.hi = {c, y1, l1}; break;
    case 1: b.lo = {-c, y0, l0}, b.hi = {-a, y1, l1}; break;
    case 2: b.lo = {l0, y0, a}, b.hi = {l1, y1, c}; break;
    default: b.lo = {l0, y0, -c}, b.hi = {l1, y1, -a}; break;
  }
  return b;
}

Eigen::Vector3f rgb(Rng& rng, double h0, double h1, double s0, double s1, double v0, double v1) {
  return hsvToRgb(static_cast<float>(rng.uniform(h0, h1)), static_cast<float>(rng.uniform(s0, s1)),
                  static_cast<float>(rng.uniform(v0, v1)));
}

// Colours of kitchen fronts: white and cream lacquer, greys, wood, muted colours.
std::pair<BoxFinish, Eigen::Vector3f> frontLook(Rng& rng) {
  const double r = rng.uniform();
  if (r < 0.35) return {BoxFinish::Plain, rgb(rng, 0.05, 0.15, 0.0, 0.12, 0.8, 0.95)};
  if (r < 0.55) return {BoxFinish::Plain, rgb(rng, 0.0, 1.0, 0.0, 0.1, 0.25, 0.7)};
  if (r < 0.8) return {BoxFinish::Wood, rgb(rng, 0.05, 0.11, 0.35, 0.7, 0.35, 0.8)};
  return {BoxFinish::Plain, rgb(rng, 0.0, 1.0, 0.2, 0.5, 0.35, 0.8)};
}

// A row of doors (or drawer fronts) over [l0, l1] x [y0, y1] at depth q (front of the carcass),
// 4 mm gaps, a handle each.
void addFronts(std::vector<RoomBox>& out, const RoomWall& w, double l0, double l1, double y0, double y1, double q,
               BoxFinish finish, const Eigen::Vector3f& color, const Eigen::Vector3f& handle, bool drawers, Rng& rng) {
  const double unit = rng.uniform(0.4, 0.6);
  const int n = std::max(1, static_cast<int>(std::lround((l1 - l0) / unit)));
  const double width = (l1 - l0) / n, gap = 0.004, thick = 0.018;
  for (int i = 0; i < n; ++i) {
    const double a = l0 + i * width + gap / 2, b = l0 + (i + 1) * width - gap / 2;
    const int rows = drawers && rng.uniform() < 0.5 ? 3 : 1;
    for (int r = 0; r < rows; ++r) {
      const double c = y0 + (y1 - y0) * r / rows + gap / 2, d = y0 + (y1 - y0) * (r + 1) / rows - gap / 2;
      out.push_back(wallBox(w, a, b, c, d, q, q + thick, finish, color));
      if (rows > 1) {  // a horizontal bar near the drawer's top
        const double m = 0.5 * (a + b), hy = d - 0.04;
        out.push_back(wallBox(w, m - 0.07, m + 0.07, hy - 0.006, hy + 0.006, q + thick, q + thick + 0.025, BoxFinish::Metal, handle));
      } else {  // a vertical bar by the opening edge
        // Base cupboards (with drawers) open from the top, wall cupboards from the bottom.
        const double x = i % 2 == 0 ? b - 0.04 : a + 0.04, hy = drawers ? d - 0.1 : c + 0.1;
        out.push_back(wallBox(w, x - 0.006, x + 0.006, hy - 0.06, hy + 0.06, q + thick, q + thick + 0.025, BoxFinish::Metal, handle));
      }
    }
  }
}

}  // namespace

double cameraReachM(double layoutRadiusM, const SceneCameraOptions& o) {
  const double lo = std::max(o.minDistanceM, o.layoutRadiusFactor * layoutRadiusM);
  const double hi = std::max(o.maxDistanceM, lo + 0.1);
  return hi * std::cos(o.minElevationDeg * M_PI / 180.0) + 4.0 * o.lookAtJitterM * std::sqrt(2.0);
}

void sampleSceneRoom(SceneLayout& layout, double reachM, Rng& rng) {
  SceneRoom& room = layout.room;
  room = SceneRoom();
  room.enabled = true;
  room.floorY = -layout.tableHeightM;
  room.seed = rng.nextU64();
  const double h = layout.tableHalfSizeM;
  const double wallBottom = room.floorY, counterTop = room.floorY + rng.uniform(0.86, 0.94);

  // Walls on 1-3 distinct sides, each with furniture or bare.
  int sides[4] = {0, 1, 2, 3};
  for (int i = 3; i > 0; --i) std::swap(sides[i], sides[rng.below(i + 1)]);
  const int numWalls = 1 + static_cast<int>(rng.below(3));
  const Eigen::Vector3f handle = rng.uniform() < 0.7 ? rgb(rng, 0.0, 1.0, 0.0, 0.05, 0.6, 0.85) : rgb(rng, 0.0, 1.0, 0.0, 0.05, 0.05, 0.2);
  const auto [frontFinish, frontColor] = frontLook(rng);
  const Eigen::Vector3f carcass = 0.6f * frontColor;
  const bool stoneCounter = rng.uniform() < 0.6;
  const Eigen::Vector3f counterColor = stoneCounter ? rgb(rng, 0.0, 1.0, 0.0, 0.15, 0.2, 0.85) : rgb(rng, 0.05, 0.11, 0.4, 0.7, 0.4, 0.8);
  for (int k = 0; k < numWalls; ++k) {
    RoomWall w;
    w.side = sides[k];
    const double r = rng.uniform();
    w.finish = r < 0.4 ? WallFinish::Paint : r < 0.65 ? WallFinish::Tiles : r < 0.85 ? WallFinish::Wallpaper : WallFinish::WoodPanels;
    switch (w.finish) {
      case WallFinish::Paint: w.look.colorA = rgb(rng, 0.0, 1.0, 0.0, 0.25, 0.45, 0.95); break;
      case WallFinish::Tiles:
        w.look.colorA = rgb(rng, 0.0, 1.0, 0.0, 0.4, 0.4, 0.95);
        w.look.colorB = rng.uniform() < 0.6 ? rgb(rng, 0.0, 1.0, 0.0, 0.05, 0.75, 0.9) : rgb(rng, 0.0, 1.0, 0.0, 0.1, 0.15, 0.4);
        w.look.periodM = rng.uniform(0.1, 0.25);
        break;
      case WallFinish::Wallpaper:
        w.look.colorA = rgb(rng, 0.0, 1.0, 0.05, 0.4, 0.5, 0.95);
        w.look.colorB = w.look.colorA.cwiseProduct(rgb(rng, 0.0, 1.0, 0.0, 0.4, 0.6, 0.95));
        w.look.periodM = rng.uniform(0.04, 0.15);
        break;
      case WallFinish::WoodPanels:
        w.look.colorA = rgb(rng, 0.05, 0.11, 0.3, 0.65, 0.35, 0.8);
        w.look.colorB = 0.8f * w.look.colorA;
        w.look.periodM = rng.uniform(0.1, 0.2);
        break;
    }
    const double f = rng.uniform();
    const int furniture = f < 0.45 ? 1 : f < 0.7 ? 2 : 0;  // 1: cupboards + counter, 2: shelves
    const double baseDepth = rng.uniform(0.45, 0.6), shelfDepth = rng.uniform(0.2, 0.3);
    const double protrusion = furniture == 1 ? baseDepth + 0.05 : furniture == 2 ? shelfDepth : 0.0;
    w.distanceM = std::max(h + rng.uniform(0.2, 2.0), reachM + protrusion + 0.02);
    // The furniture's lateral run stays within |l| < reach, so it cannot meet another wall's.
    const double l0 = rng.uniform(-reachM, 0.0), l1 = std::min(reachM, l0 + rng.uniform(0.9, 2.2));
    if (furniture == 1) {
      const double plinth = 0.1;
      room.boxes.push_back(wallBox(w, l0, l1, wallBottom, wallBottom + plinth, 0.0, baseDepth - 0.05, BoxFinish::Plain,
                                   Eigen::Vector3f::Constant(0.12f)));
      room.boxes.push_back(wallBox(w, l0, l1, wallBottom + plinth, counterTop, 0.0, baseDepth - 0.002, BoxFinish::Plain, carcass));
      addFronts(room.boxes, w, l0 + 0.005, l1 - 0.005, wallBottom + plinth, counterTop - 0.004, baseDepth - 0.002,
                frontFinish, frontColor, handle, true, rng);
      room.boxes.push_back(wallBox(w, l0 - 0.01, l1 + 0.01, counterTop, counterTop + 0.03, 0.0, baseDepth + 0.045,
                                   stoneCounter ? BoxFinish::Stone : BoxFinish::Wood, counterColor));
      if (rng.uniform() < 0.5) {  // upper cupboards
        const double y0 = counterTop + rng.uniform(0.5, 0.65), y1 = y0 + rng.uniform(0.6, 0.75), d = 0.33;
        room.boxes.push_back(wallBox(w, l0, l1, y0, y1, 0.0, d, BoxFinish::Plain, carcass));
        addFronts(room.boxes, w, l0 + 0.005, l1 - 0.005, y0 + 0.002, y1 - 0.002, d, frontFinish, frontColor, handle, false, rng);
      }
    } else if (furniture == 2) {
      const auto [shelfFinish, shelfColor] = frontLook(rng);
      const int boards = 2 + static_cast<int>(rng.below(3));
      const double lb = l0 + 0.1, lc = std::min(l1, lb + rng.uniform(0.6, 1.2));
      for (int s = 0; s < boards; ++s) {
        const double y = counterTop + 0.1 + s * rng.uniform(0.3, 0.4);
        room.boxes.push_back(wallBox(w, lb, lc, y, y + 0.022, 0.0, shelfDepth, shelfFinish, shelfColor));
        // Things on the shelf: a row of book- and box-like blocks.
        double l = lb + rng.uniform(0.0, 0.1);
        while (l < lc - 0.05 && rng.uniform() < 0.85) {
          const double width = rng.uniform(0.02, 0.12), height = rng.uniform(0.12, 0.27);
          if (l + width > lc) break;
          room.boxes.push_back(wallBox(w, l, l + width, y + 0.022, y + 0.022 + height, 0.01,
                                       rng.uniform(0.12, shelfDepth - 0.01), BoxFinish::Plain,
                                       rgb(rng, 0.0, 1.0, 0.1, 0.8, 0.15, 0.9)));
          l += width + (rng.uniform() < 0.3 ? rng.uniform(0.02, 0.15) : 0.002);
        }
      }
    }
    room.walls.push_back(w);
  }
  room.extentM = 3.5;

  // Floor.
  const double fr = rng.uniform();
  room.floor = fr < 0.3 ? FloorFinish::Tiles : fr < 0.6 ? FloorFinish::Wood : fr < 0.8 ? FloorFinish::Carpet : FloorFinish::Concrete;
  switch (room.floor) {
    case FloorFinish::Tiles:
      room.floorLook.colorA = rgb(rng, 0.0, 1.0, 0.0, 0.3, 0.3, 0.9);
      room.floorLook.colorB = 0.7f * room.floorLook.colorA;
      room.floorLook.periodM = rng.uniform(0.3, 0.6);
      break;
    case FloorFinish::Wood:
      room.floorLook.colorA = rgb(rng, 0.05, 0.11, 0.35, 0.7, 0.3, 0.75);
      room.floorLook.colorB = 0.8f * room.floorLook.colorA;
      room.floorLook.periodM = rng.uniform(0.12, 0.24);
      break;
    case FloorFinish::Carpet: room.floorLook.colorA = rgb(rng, 0.0, 1.0, 0.05, 0.5, 0.2, 0.6); break;
    case FloorFinish::Concrete: room.floorLook.colorA = rgb(rng, 0.0, 1.0, 0.0, 0.08, 0.35, 0.7); break;
  }

  // Table top: the layout's wood, or another top (its colours replace the wood's).
  const double tr = rng.uniform();
  room.tableTop = tr < 0.3 ? TableTopFinish::Wood : tr < 0.5 ? TableTopFinish::WhiteLaminate : tr < 0.7 ? TableTopFinish::Stone
                  : tr < 0.88 ? TableTopFinish::Cloth : TableTopFinish::DarkGlass;
  TableAppearance& t = layout.table;
  Eigen::Vector3f top = t.colorA;
  switch (room.tableTop) {
    case TableTopFinish::Wood: break;
    case TableTopFinish::WhiteLaminate:
      top = rgb(rng, 0.0, 1.0, 0.0, 0.06, 0.78, 0.93);
      room.tableSpecular = 0.15f;
      break;
    case TableTopFinish::Stone:
      top = rgb(rng, 0.0, 1.0, 0.0, 0.2, 0.3, 0.85);
      room.tableSpecular = 0.25f;
      break;
    case TableTopFinish::Cloth:
      top = rgb(rng, 0.0, 1.0, 0.1, 0.7, 0.35, 0.9);
      room.tableLook.colorB = rgb(rng, 0.0, 1.0, 0.0, 0.3, 0.5, 0.8);  // the check's darkening
      room.tableLook.periodM = rng.uniform(0.02, 0.08);
      room.tableSpecular = 0.0f;
      break;
    case TableTopFinish::DarkGlass:
      top = rgb(rng, 0.0, 1.0, 0.0, 0.3, 0.04, 0.12);
      room.tableSpecular = 0.7f;
      break;
  }
  if (room.tableTop != TableTopFinish::Wood) t.colorA = t.colorB = top;
}

Eigen::Vector3f roomTableTopFactor(const SceneRoom& room, const Eigen::Vector3f& p) {
  if (!room.enabled) return Eigen::Vector3f::Ones();
  switch (room.tableTop) {
    case TableTopFinish::Stone: {
      // Sparse small flecks (value noise at 2 mm spacing, sampled at the 1.5 cm vertices).
      const float fleck = noise(p, 500.0f, room.seed ^ 0x70ull);
      const float shade = fleck > 0.84f ? 0.78f : fleck < 0.12f ? 1.1f : 1.0f;
      return Eigen::Vector3f::Constant(shade * (0.92f + 0.12f * noise(p, 4.0f, room.seed)));
    }
    case TableTopFinish::Cloth: {
      // Gingham: darker where either stripe family is on, darkest where both are.
      const float per = static_cast<float>(room.tableLook.periodM);
      const bool a = std::fmod(std::abs(p.x()) + 10.0f * per, 2.0f * per) < per,
                 b = std::fmod(std::abs(p.z()) + 10.0f * per, 2.0f * per) < per;
      const Eigen::Vector3f dark = room.tableLook.colorB;
      Eigen::Vector3f f = Eigen::Vector3f::Ones();
      if (a) f = f.cwiseProduct(dark);
      if (b) f = f.cwiseProduct(dark);
      return f * (0.93f + 0.1f * noise(p, 40.0f, room.seed));
    }
    case TableTopFinish::WhiteLaminate: return Eigen::Vector3f::Constant(0.97f + 0.05f * noise(p, 8.0f, room.seed));
    default: return Eigen::Vector3f::Ones();
  }
}

std::vector<RoomSurface> roomSurfaces(const SceneRoom& room) {
  std::vector<RoomSurface> out;
  if (!room.enabled) return out;
  const float E = static_cast<float>(room.extentM), y0 = static_cast<float>(room.floorY);
  {
    RoomSurface floor;
    const double cell = room.floor == FloorFinish::Tiles || room.floor == FloorFinish::Wood
                            ? alignedCell(room.floorLook.periodM, kFloorCellM)
                            : kFloorCellM;
    addGrid(floor, {-E, y0, -E}, Eigen::Vector3f::UnitX(), 2 * E, Eigen::Vector3f::UnitZ(), 2 * E, Eigen::Vector3f::UnitY(),
            cell, [&](float u, float v, const Eigen::Vector3f& p) { return floorAlbedoAt(room, u, v, p, cell); });
    floor.specular = room.floor == FloorFinish::Tiles ? 0.15f : room.floor == FloorFinish::Wood ? 0.08f : 0.0f;
    out.push_back(std::move(floor));
  }
  for (const auto& w : room.walls) {
    RoomSurface s;
    const double cell = w.finish == WallFinish::Tiles || w.finish == WallFinish::WoodPanels
                            ? alignedCell(w.look.periodM, kWallCellM)
                            : kWallCellM;
    const float D = static_cast<float>(w.distanceM), H = static_cast<float>(kWallHeightM);
    Eigen::Vector3f origin, along, normal;
    switch (w.side) {
      case 0: origin = {D, y0, -E}, along = Eigen::Vector3f::UnitZ(), normal = -Eigen::Vector3f::UnitX(); break;
      case 1: origin = {-D, y0, -E}, along = Eigen::Vector3f::UnitZ(), normal = Eigen::Vector3f::UnitX(); break;
      case 2: origin = {-E, y0, D}, along = Eigen::Vector3f::UnitX(), normal = -Eigen::Vector3f::UnitZ(); break;
      default: origin = {-E, y0, -D}, along = Eigen::Vector3f::UnitX(), normal = Eigen::Vector3f::UnitZ(); break;
    }
    addGrid(s, origin, along, 2 * E, Eigen::Vector3f::UnitY(), H, normal, cell,
            [&](float u, float v, const Eigen::Vector3f& p) { return wallAlbedo(w, u, v, p, cell, room.seed); });
    s.specular = w.finish == WallFinish::Tiles ? 0.25f : 0.02f;
    out.push_back(std::move(s));
  }
  // Furniture, one surface per finish (their highlight weights differ).
  const float specular[4] = {0.1f, 0.06f, 0.3f, 0.6f};
  for (int f = 0; f < 4; ++f) {
    RoomSurface s;
    s.specular = specular[f];
    for (const auto& b : room.boxes)
      if (static_cast<int>(b.finish) == f) addBox(s, b, room.seed ^ static_cast<std::uint64_t>(f + 1));
    if (!s.mesh.vertices.empty()) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace dtf

#include "core/geometry/marching_cubes_sparse.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/geometry/marching_cubes_polygonizer.h"

namespace dtf {

namespace {

// Field values by finest-grid point index, filled a level at a time in batches. A flat array
// (NaN = not evaluated) up to kFlatLimit grid points, a hash map above (memory then follows the
// surface, not the volume).
class FieldCache {
 public:
  static constexpr int64_t kFlatLimit = int64_t(1) << 25;  // 129 MiB of floats, about 320^3

  FieldCache(const BatchedField& field, const MarchingCubesGrid& grid, size_t maxBatch, MarchingCubesStats& stats)
      : field_(field), grid_(grid), maxBatch_(maxBatch), stats_(stats) {
    const int64_t n = grid.resolution + 1;
    if (n * n * n <= kFlatLimit) flat_.assign(static_cast<size_t>(n * n * n), std::numeric_limits<float>::quiet_NaN());
  }

  // Queues grid point (i, j, k) (finest indices) unless already known or queued.
  void request(int i, int j, int k) {
    const int64_t key = grid_.pointIndex(i, j, k);
    bool fresh;
    if (!flat_.empty()) {
      float& slot = flat_[static_cast<size_t>(key)];
      fresh = std::isnan(slot);
      if (fresh) slot = 0;  // queued: not NaN any more
    } else {
      fresh = map_.try_emplace(key, 0.0f).second;
    }
    if (fresh) {
      pendingKeys_.push_back(key);
      pendingPoints_.push_back(grid_.point(i, j, k));
    }
  }

  void evaluatePending() {
    std::vector<Eigen::Vector3f> batch;
    std::vector<float> sdf;
    for (size_t start = 0; start < pendingPoints_.size(); start += maxBatch_) {
      const size_t end = std::min(pendingPoints_.size(), start + maxBatch_);
      batch.assign(pendingPoints_.begin() + start, pendingPoints_.begin() + end);
      field_(batch, sdf);
      if (sdf.size() != batch.size()) throw std::runtime_error("marchingCubesSparse: field returned the wrong count");
      for (size_t m = start; m < end; ++m) slot(pendingKeys_[m]) = sdf[m - start];
      stats_.fieldEvaluations += batch.size();
      ++stats_.fieldCalls;
    }
    pendingKeys_.clear();
    pendingPoints_.clear();
  }

  float value(int i, int j, int k) {
    return slot(grid_.pointIndex(i, j, k));
  }

 private:
  float& slot(int64_t key) { return flat_.empty() ? map_.at(key) : flat_[static_cast<size_t>(key)]; }

  const BatchedField& field_;
  MarchingCubesGrid grid_;
  size_t maxBatch_;
  MarchingCubesStats& stats_;
  std::vector<float> flat_;
  std::unordered_map<int64_t, float> map_;
  std::vector<int64_t> pendingKeys_;
  std::vector<Eigen::Vector3f> pendingPoints_;
};

// Cells by finest-grid lowest corner: a flat bitmap for grids up to FieldCache's limit, a hash set
// above it.
class CellSet {
 public:
  explicit CellSet(const MarchingCubesGrid& grid) : grid_(grid) {
    if (grid.pointIndex(grid.resolution, grid.resolution, grid.resolution) < FieldCache::kFlatLimit)
      flat_.assign(static_cast<size_t>(grid.pointIndex(grid.resolution, grid.resolution, grid.resolution)) + 1, 0);
  }
  // True when the cell was not in the set before.
  bool insert(const Eigen::Vector3i& c) {
    const int64_t key = grid_.pointIndex(c.x(), c.y(), c.z());
    if (flat_.empty()) return set_.insert(key).second;
    uint8_t& slot = flat_[static_cast<size_t>(key)];
    const bool fresh = slot == 0;
    slot = 1;
    return fresh;
  }

 private:
  MarchingCubesGrid grid_;
  std::vector<uint8_t> flat_;
  std::unordered_set<int64_t> set_;
};

// One level by walking the surface instead of splitting every cell the bound keeps. Start from
// the children (size `step`) of the parent cells (size 2 * step) whose corners change sign, and
// step to a face neighbour whenever the shared face's corners change sign (the polygonized
// surface leaves a cell only through such faces), until no new cell is reached. So every
// connected piece of surface that one of those start cells touches is found whole. Returns the
// cells the surface crosses, which seed the next level.
std::vector<Eigen::Vector3i> walkSurface(FieldCache& cache, const MarchingCubesGrid& grid, float iso,
                                         const std::vector<Eigen::Vector3i>& parents, int step) {
  auto cornerOf = [](const Eigen::Vector3i& c, int corner, int size) {
    return Eigen::Vector3i(c.x() + size * (corner & 1), c.y() + size * ((corner >> 1) & 1), c.z() + size * ((corner >> 2) & 1));
  };
  auto insideMask = [&](const Eigen::Vector3i& c, int size) {
    int inside = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3i p = cornerOf(c, corner, size);
      inside |= (cache.value(p.x(), p.y(), p.z()) < iso ? 1 : 0) << corner;
    }
    return inside;
  };
  CellSet seen(grid);
  std::vector<Eigen::Vector3i> frontier, surface;
  for (const auto& c : parents) {
    const int inside = insideMask(c, 2 * step);
    if (inside == 0 || inside == 0xff) continue;
    for (int child = 0; child < 8; ++child) {
      const Eigen::Vector3i cell = cornerOf(c, child, step);
      if (seen.insert(cell)) frontier.push_back(cell);
    }
  }
  while (!frontier.empty()) {
    for (const auto& c : frontier)
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3i p = cornerOf(c, corner, step);
        cache.request(p.x(), p.y(), p.z());
      }
    cache.evaluatePending();
    std::vector<Eigen::Vector3i> next;
    for (const auto& c : frontier) {
      const int inside = insideMask(c, step);
      if (inside == 0 || inside == 0xff) continue;
      surface.push_back(c);
      // Corner bit a is the +axis-a side; the face on side `side` of axis a holds the corners
      // whose bit a equals side.
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          int faceInside = 0;
          for (int corner = 0; corner < 8; ++corner)
            if (((corner >> axis) & 1) == side) faceInside += (inside >> corner) & 1;
          if (faceInside == 0 || faceInside == 4) continue;
          Eigen::Vector3i n = c;
          n[axis] += side ? step : -step;
          if (n[axis] < 0 || n[axis] + step > grid.resolution) continue;
          if (seen.insert(n)) next.push_back(n);
        }
    }
    frontier = std::move(next);
  }
  return surface;
}

}  // namespace

TriangleMesh marchingCubesSparse(const BatchedField& field, const MarchingCubesGrid& grid,
                                 const SparseMarchingCubesOptions& options, MarchingCubesStats* stats) {
  if (grid.resolution < 1 || !(grid.halfExtent > 0)) throw std::invalid_argument("marchingCubesSparse: bad grid");
  // Halve while the resolution is even and stays >= minCoarseResolution.
  int levels = 0;
  while (grid.resolution % (2 << levels) == 0 && (grid.resolution >> (levels + 1)) >= options.minCoarseResolution)
    ++levels;
  MarchingCubesStats local;
  FieldCache cache(field, grid, std::max<size_t>(1, options.maxBatch), local);

  // Cells are named by their lowest corner in finest-grid indices; a level-l cell spans `step`.
  int step = 1 << levels;
  std::vector<Eigen::Vector3i> cells;
  for (int k = 0; k < grid.resolution; k += step)
    for (int j = 0; j < grid.resolution; j += step)
      for (int i = 0; i < grid.resolution; i += step) cells.emplace_back(i, j, k);
  auto requestCorners = [&](const std::vector<Eigen::Vector3i>& list, int s) {
    for (const auto& c : list)
      for (int corner = 0; corner < 8; ++corner)
        cache.request(c.x() + s * (corner & 1), c.y() + s * ((corner >> 1) & 1), c.z() + s * ((corner >> 2) & 1));
    cache.evaluatePending();
  };
  auto cornerValues = [&](const Eigen::Vector3i& c, int s, float out[8]) {
    for (int corner = 0; corner < 8; ++corner)
      out[corner] = cache.value(c.x() + s * (corner & 1), c.y() + s * ((corner >> 1) & 1), c.z() + s * ((corner >> 2) & 1));
  };
  requestCorners(cells, step);

  float v[8];
  // The last walkLevels levels (at most all but the coarsest) are walked instead of split.
  const int lastSplit = 1 << std::clamp(options.walkLevels, 0, levels);
  while (step > lastSplit) {
    // Keep the cells the surface may cross, then split each into its 8 children.
    const float reach = options.lipschitzBound * std::sqrt(3.0f) * grid.cellSize() * static_cast<float>(step);
    std::vector<Eigen::Vector3i> children;
    const int half = step / 2;
    for (const auto& c : cells) {
      cornerValues(c, step, v);
      float farthest = 0;
      bool below = false, above = false;
      for (float x : v) {
        farthest = std::max(farthest, std::abs(x - options.isoLevel));
        (x < options.isoLevel ? below : above) = true;
      }
      if (!(below && above) && farthest > reach) continue;
      for (int child = 0; child < 8; ++child)
        children.emplace_back(c.x() + half * (child & 1), c.y() + half * ((child >> 1) & 1), c.z() + half * ((child >> 2) & 1));
    }
    cells = std::move(children);
    step = half;
    requestCorners(cells, step);
  }

  for (; step > 1; step /= 2) cells = walkSurface(cache, grid, options.isoLevel, cells, step / 2);

  // Same cell order as the dense loop (k, then j, then i), so vertex and triangle order match too.
  std::sort(cells.begin(), cells.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::make_tuple(a.z(), a.y(), a.x()) < std::make_tuple(b.z(), b.y(), b.x());
  });
  MarchingCubesPolygonizer polygonizer(grid, options.isoLevel);
  for (const auto& c : cells) {
    cornerValues(c, 1, v);
    if (polygonizer.addCell(c.x(), c.y(), c.z(), v)) ++local.surfaceCells;
  }
  if (stats) *stats = local;
  return polygonizer.finish();
}

}  // namespace dtf

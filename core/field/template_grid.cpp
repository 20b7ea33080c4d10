#include "core/field/template_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace dtf::field {

namespace {
constexpr int kCoarseCells = 16;  // cells per axis of the first level
}

TemplateGrid::TemplateGrid(const BatchedField& templateField, std::vector<float> templateCode,
                           const TemplateGridOptions& options)
    : options_(options), templateCode_(std::move(templateCode)) {
  const int cells = options.resolution;
  if (cells < kCoarseCells || cells % kCoarseCells != 0 || !(options.halfExtent > 0))
    throw std::invalid_argument("TemplateGrid: resolution must be a positive multiple of 16 and the extent positive");
  n_ = cells + 1;
  values_.assign(static_cast<size_t>(n_) * n_ * n_, 0.f);
  std::vector<uint8_t> exact(values_.size(), 0);
  const MarchingCubesGrid grid{options.halfExtent, cells};  // for its point coordinates
  auto index = [this](int i, int j, int k) { return (static_cast<size_t>(k) * n_ + j) * n_ + i; };

  // Network values at the corners of `list` (cells of size s), where not known exactly yet.
  std::vector<size_t> keys;
  std::vector<Eigen::Vector3f> points;
  std::vector<float> sdf;
  auto evaluateCorners = [&](const std::vector<Eigen::Vector3i>& list, int s) {
    keys.clear();
    points.clear();
    for (const auto& c : list)
      for (int corner = 0; corner < 8; ++corner) {
        const int i = c.x() + s * (corner & 1), j = c.y() + s * ((corner >> 1) & 1), k = c.z() + s * ((corner >> 2) & 1);
        const size_t key = index(i, j, k);
        if (exact[key]) continue;
        exact[key] = 1;
        keys.push_back(key);
        points.push_back(grid.point(i, j, k));
      }
    for (size_t start = 0; start < points.size(); start += 1 << 16) {
      const size_t end = std::min(points.size(), start + (size_t(1) << 16));
      const std::vector<Eigen::Vector3f> batch(points.begin() + static_cast<long>(start), points.begin() + static_cast<long>(end));
      templateField(batch, sdf);
      if (sdf.size() != batch.size()) throw std::runtime_error("TemplateGrid: the field returned the wrong count");
      for (size_t m = start; m < end; ++m) values_[keys[m]] = sdf[m - start];
    }
    evaluations_ += points.size();
  };

  int step = cells / kCoarseCells;
  std::vector<Eigen::Vector3i> list;
  for (int k = 0; k < cells; k += step)
    for (int j = 0; j < cells; j += step)
      for (int i = 0; i < cells; i += step) list.emplace_back(i, j, k);
  evaluateCorners(list, step);
  while (step > 1) {
    // Refine the cells whose nearest corner is within twice the reach of the surface (twice:
    // an instance's zero set is T = -ds, a little off T's own); fill the others' inner points
    // trilinearly from their corners (all of one sign there, and far from zero).
    const float reach = 2 * options.lipschitzBound * std::sqrt(3.0f) * grid.cellSize() * static_cast<float>(step);
    const int half = step / 2;
    std::vector<Eigen::Vector3i> children;
    float v[8];
    for (const auto& c : list) {
      float nearest = std::numeric_limits<float>::infinity();
      for (int corner = 0; corner < 8; ++corner) {
        v[corner] = values_[index(c.x() + step * (corner & 1), c.y() + step * ((corner >> 1) & 1), c.z() + step * ((corner >> 2) & 1))];
        nearest = std::min(nearest, std::abs(v[corner]));
      }
      if (nearest <= reach) {
        for (int child = 0; child < 8; ++child)
          children.emplace_back(c.x() + half * (child & 1), c.y() + half * ((child >> 1) & 1), c.z() + half * ((child >> 2) & 1));
        continue;
      }
      for (int dk = 0; dk <= step; ++dk)
        for (int dj = 0; dj <= step; ++dj)
          for (int di = 0; di <= step; ++di) {
            const size_t key = index(c.x() + di, c.y() + dj, c.z() + dk);
            if (exact[key]) continue;
            const float x = static_cast<float>(di) / step, y = static_cast<float>(dj) / step, z = static_cast<float>(dk) / step;
            const float bottom = (v[0] * (1 - x) + v[1] * x) * (1 - y) + (v[2] * (1 - x) + v[3] * x) * y;
            const float top = (v[4] * (1 - x) + v[5] * x) * (1 - y) + (v[6] * (1 - x) + v[7] * x) * y;
            values_[key] = bottom * (1 - z) + top * z;
          }
    }
    list = std::move(children);
    step = half;
    evaluateCorners(list, step);
  }
}

float TemplateGrid::at(const Eigen::Vector3f& q) const {
  float out;
  const float xyz[3] = {q.x(), q.y(), q.z()};
  lookup(xyz, 1, 1, &out);
  return out;
}

void TemplateGrid::lookup(const float* q, size_t stride, size_t n, float* out) const {
  const float scale = static_cast<float>(n_ - 1) / (2 * options_.halfExtent);
  const float top = static_cast<float>(n_ - 1);
  for (size_t m = 0; m < n; ++m) {
    int cell[3];
    float f[3];
    for (int a = 0; a < 3; ++a) {
      const float u = std::clamp((q[a * stride + m] + options_.halfExtent) * scale, 0.f, top);
      cell[a] = std::min(static_cast<int>(u), n_ - 2);
      f[a] = u - static_cast<float>(cell[a]);
    }
    const size_t base = (static_cast<size_t>(cell[2]) * n_ + cell[1]) * n_ + cell[0];
    const size_t dy = static_cast<size_t>(n_), dz = static_cast<size_t>(n_) * n_;
    const float* v = values_.data() + base;
    const float c00 = v[0] + (v[1] - v[0]) * f[0], c10 = v[dy] + (v[dy + 1] - v[dy]) * f[0];
    const float c01 = v[dz] + (v[dz + 1] - v[dz]) * f[0], c11 = v[dz + dy] + (v[dz + dy + 1] - v[dz + dy]) * f[0];
    const float c0 = c00 + (c10 - c00) * f[1], c1 = c01 + (c11 - c01) * f[1];
    out[m] = c0 + (c1 - c0) * f[2];
  }
}

}  // namespace dtf::field

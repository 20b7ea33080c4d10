#include "nets/pointnet/cloud_input.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace dtf::nets {

torch::Tensor resamplePoints(const std::vector<Eigen::Vector3f>& points, int64_t n, std::mt19937& rng) {
  if (points.empty()) throw std::invalid_argument("resamplePoints: no points");
  std::vector<int64_t> idx(points.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::shuffle(idx.begin(), idx.end(), rng);
  std::uniform_int_distribution<int64_t> pick(0, static_cast<int64_t>(points.size()) - 1);
  while (static_cast<int64_t>(idx.size()) < n) idx.push_back(pick(rng));
  torch::Tensor out = torch::empty({1, n, 3});
  auto a = out.accessor<float, 3>();
  for (int64_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) a[0][i][k] = points[idx[i]][k];
  return out;
}

uint32_t cloudSeed(uint32_t seed, const std::vector<Eigen::Vector3f>& points) {
  // FNV-1a over the seed, the count and the bytes of the first, middle and last points.
  uint32_t h = 2166136261u;
  const auto mix = [&h](const void* data, size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ b[i]) * 16777619u;
  };
  const uint64_t count = points.size();
  mix(&seed, sizeof seed);
  mix(&count, sizeof count);
  if (!points.empty())
    for (size_t i : {size_t{0}, points.size() / 2, points.size() - 1}) mix(points[i].data(), 3 * sizeof(float));
  return h;
}

}  // namespace dtf::nets

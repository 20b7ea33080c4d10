#include "core/nets/pointnet_sampling.h"

#include <torch/torch.h>

#include <limits>
#include <stdexcept>
#include <vector>

namespace dtf::nets {

namespace {
void checkPoints(const torch::Tensor& xyz, const char* what) {
  if (xyz.dim() != 3 || xyz.size(2) != 3)
    throw std::invalid_argument(std::string(what) + ": expected B x N x 3 points, got " +
                                std::to_string(xyz.dim()) + "-d tensor");
}
}  // namespace

torch::Tensor farthestPointSample(const torch::Tensor& xyz, int64_t m) {
  checkPoints(xyz, "farthestPointSample");
  const int64_t B = xyz.size(0), N = xyz.size(1);
  if (m < 1 || m > N) throw std::invalid_argument("farthestPointSample: m must be in 1..N");
  torch::Tensor cpu = xyz.detach().to(torch::kCPU, torch::kFloat).contiguous();
  torch::Tensor out = torch::empty({B, m}, torch::kLong);
  auto p = cpu.accessor<float, 3>();
  auto o = out.accessor<int64_t, 2>();
  std::vector<float> dist(N);
  for (int64_t b = 0; b < B; ++b) {
    std::fill(dist.begin(), dist.end(), std::numeric_limits<float>::max());
    int64_t last = 0;
    o[b][0] = 0;
    for (int64_t s = 1; s < m; ++s) {
      const float lx = p[b][last][0], ly = p[b][last][1], lz = p[b][last][2];
      int64_t best = 0;
      float bestDist = -1.0f;
      for (int64_t i = 0; i < N; ++i) {
        const float dx = p[b][i][0] - lx, dy = p[b][i][1] - ly, dz = p[b][i][2] - lz;
        const float d = dx * dx + dy * dy + dz * dz;
        if (d < dist[i]) dist[i] = d;
        if (dist[i] > bestDist) {
          bestDist = dist[i];
          best = i;
        }
      }
      o[b][s] = best;
      last = best;
    }
  }
  return out.to(xyz.device());
}

torch::Tensor ballQuery(const torch::Tensor& xyz, const torch::Tensor& centroids, double radius, int64_t k) {
  checkPoints(xyz, "ballQuery");
  checkPoints(centroids, "ballQuery");
  if (k < 1) throw std::invalid_argument("ballQuery: k must be positive");
  const int64_t B = xyz.size(0), N = xyz.size(1), M = centroids.size(1);
  torch::Tensor pc = xyz.detach().to(torch::kCPU, torch::kFloat).contiguous();
  torch::Tensor cc = centroids.detach().to(torch::kCPU, torch::kFloat).contiguous();
  torch::Tensor out = torch::empty({B, M, k}, torch::kLong);
  auto p = pc.accessor<float, 3>();
  auto c = cc.accessor<float, 3>();
  auto o = out.accessor<int64_t, 3>();
  const float r2 = static_cast<float>(radius * radius);
  for (int64_t b = 0; b < B; ++b) {
    for (int64_t j = 0; j < M; ++j) {
      int64_t found = 0, nearest = 0;
      float nearestDist = std::numeric_limits<float>::max();
      for (int64_t i = 0; i < N && found < k; ++i) {
        const float dx = p[b][i][0] - c[b][j][0], dy = p[b][i][1] - c[b][j][1], dz = p[b][i][2] - c[b][j][2];
        const float d = dx * dx + dy * dy + dz * dz;
        if (d < nearestDist) {
          nearestDist = d;
          nearest = i;
        }
        if (d <= r2) o[b][j][found++] = i;
      }
      const int64_t fill = found > 0 ? o[b][j][0] : nearest;
      for (int64_t s = found; s < k; ++s) o[b][j][s] = fill;
    }
  }
  return out.to(xyz.device());
}

torch::Tensor gatherPoints(const torch::Tensor& points, const torch::Tensor& index) {
  const int64_t B = points.size(0), C = points.size(2);
  std::vector<int64_t> shape = index.sizes().vec();
  torch::Tensor flat = index.reshape({B, -1});
  torch::Tensor gathered = points.gather(1, flat.unsqueeze(-1).expand({B, flat.size(1), C}));
  shape.push_back(C);
  return gathered.reshape(shape);
}

}  // namespace dtf::nets

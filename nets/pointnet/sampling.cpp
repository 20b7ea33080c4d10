#include "nets/pointnet/sampling.h"

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <algorithm>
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
  const float* points = cpu.data_ptr<float>();
  int64_t* chosen = out.data_ptr<int64_t>();
  // The clouds are independent: one per thread (plain loops, no tensor operations inside).
  at::parallel_for(0, B, 1, [&](int64_t begin, int64_t end) {
    std::vector<float> dist(N);
    for (int64_t b = begin; b < end; ++b) {
      const float* p = points + b * N * 3;
      int64_t* o = chosen + b * m;
      std::fill(dist.begin(), dist.end(), std::numeric_limits<float>::max());
      int64_t last = 0;
      o[0] = 0;
      for (int64_t s = 1; s < m; ++s) {
        const float lx = p[3 * last], ly = p[3 * last + 1], lz = p[3 * last + 2];
        int64_t best = 0;
        float bestDist = -1.0f;
        for (int64_t i = 0; i < N; ++i) {
          const float dx = p[3 * i] - lx, dy = p[3 * i + 1] - ly, dz = p[3 * i + 2] - lz;
          const float d = std::min(dist[i], dx * dx + dy * dy + dz * dz);
          dist[i] = d;
          if (d > bestDist) {
            bestDist = d;
            best = i;
          }
        }
        o[s] = best;
        last = best;
      }
    }
  });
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
  const float* points = pc.data_ptr<float>();
  const float* centres = cc.data_ptr<float>();
  int64_t* found = out.data_ptr<int64_t>();
  const float r2 = static_cast<float>(radius * radius);
  at::parallel_for(0, B, 1, [&](int64_t begin, int64_t end) {
    for (int64_t b = begin; b < end; ++b) {
      const float* p = points + b * N * 3;
      for (int64_t j = 0; j < M; ++j) {
        const float* c = centres + (b * M + j) * 3;
        int64_t* o = found + (b * M + j) * k;
        int64_t count = 0, nearest = 0;
        float nearestDist = std::numeric_limits<float>::max();
        for (int64_t i = 0; i < N && count < k; ++i) {
          const float dx = p[3 * i] - c[0], dy = p[3 * i + 1] - c[1], dz = p[3 * i + 2] - c[2];
          const float d = dx * dx + dy * dy + dz * dz;
          if (d < nearestDist) {
            nearestDist = d;
            nearest = i;
          }
          if (d <= r2) o[count++] = i;
        }
        const int64_t fill = count > 0 ? o[0] : nearest;
        for (int64_t s = count; s < k; ++s) o[s] = fill;
      }
    }
  });
  return out.to(xyz.device());
}

torch::Tensor gatherPoints(const torch::Tensor& points, const torch::Tensor& index) {
  // One index_select on the flattened rows, which copies whole rows, rather than gather() with
  // an index expanded to every channel.
  const int64_t B = points.size(0), N = points.size(1), C = points.size(2);
  std::vector<int64_t> shape = index.sizes().vec();
  shape.push_back(C);
  torch::Tensor offsets = torch::arange(B, index.options()).mul_(N).reshape({B, 1});
  torch::Tensor rows = (index.reshape({B, -1}) + offsets).reshape({-1});
  return points.reshape({B * N, C}).index_select(0, rows).reshape(shape);
}

}  // namespace dtf::nets

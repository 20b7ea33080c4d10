#include <gtest/gtest.h>
#include <torch/torch.h>

#include <limits>
#include <vector>

#include "nets/pointnet/sampling.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
float dist2(const torch::Tensor& p, int64_t b, int64_t i, const torch::Tensor& q, int64_t c, int64_t j) {
  return (p[b][i] - q[c][j]).pow(2).sum().item<float>();
}
}  // namespace

// Brute force: the same greedy rule written as the definition (max over points of min distance
// to the chosen set, recomputed from scratch every step).
TEST(PointNetSampling, FarthestPointSampleMatchesBruteForce) {
  torch::manual_seed(3);
  torch::Tensor xyz = torch::rand({2, 40, 3});
  torch::Tensor idx = farthestPointSample(xyz, 10);
  ASSERT_EQ(idx.sizes(), (std::vector<int64_t>{2, 10}));
  for (int64_t b = 0; b < 2; ++b) {
    std::vector<int64_t> chosen{0};
    for (int s = 1; s < 10; ++s) {
      int64_t best = -1;
      float bestD = -1;
      for (int64_t i = 0; i < 40; ++i) {
        float d = std::numeric_limits<float>::max();
        for (int64_t c : chosen) d = std::min(d, dist2(xyz, b, i, xyz, b, c));
        if (d > bestD) bestD = d, best = i;
      }
      chosen.push_back(best);
    }
    for (int s = 0; s < 10; ++s) EXPECT_EQ(idx[b][s].item<int64_t>(), chosen[s]) << "batch " << b << " step " << s;
  }
}

TEST(PointNetSampling, FarthestPointSampleOfAllPointsIsAPermutation) {
  torch::Tensor xyz = torch::rand({1, 16, 3});
  torch::Tensor idx = std::get<0>(farthestPointSample(xyz, 16).sort(1));
  EXPECT_TRUE(idx[0].equal(torch::arange(16)));
  EXPECT_THROW(farthestPointSample(xyz, 17), std::invalid_argument);
}

TEST(PointNetSampling, BallQueryMatchesBruteForce) {
  torch::manual_seed(5);
  torch::Tensor xyz = torch::rand({2, 60, 3});
  torch::Tensor centres = xyz.index({torch::indexing::Slice(), torch::indexing::Slice(0, 8)}).clone();
  const double r = 0.3;
  const int64_t k = 6;
  torch::Tensor idx = ballQuery(xyz, centres, r, k);
  for (int64_t b = 0; b < 2; ++b)
    for (int64_t j = 0; j < 8; ++j) {
      std::vector<int64_t> within;
      for (int64_t i = 0; i < 60; ++i)
        if (dist2(xyz, b, i, centres, b, j) <= r * r) within.push_back(i);
      ASSERT_FALSE(within.empty());
      for (int64_t s = 0; s < k; ++s) {
        int64_t expected = s < (int64_t)within.size() ? within[s] : within[0];
        EXPECT_EQ(idx[b][j][s].item<int64_t>(), expected);
      }
    }
}

TEST(PointNetSampling, BallQueryFallsBackToNearestWhenBallIsEmpty) {
  torch::Tensor xyz = torch::tensor({0.f, 0.f, 0.f, 1.f, 0.f, 0.f}).reshape({1, 2, 3});
  torch::Tensor centre = torch::tensor({0.9f, 0.f, 0.f}).reshape({1, 1, 3});
  torch::Tensor idx = ballQuery(xyz, centre, 0.01, 3);
  for (int s = 0; s < 3; ++s) EXPECT_EQ(idx[0][0][s].item<int64_t>(), 1);
}

TEST(PointNetSampling, GatherKeepsGradients) {
  torch::Tensor pts = torch::rand({1, 5, 2}, torch::requires_grad());
  torch::Tensor idx = torch::tensor({4, 4, 1}, torch::kLong).reshape({1, 3});
  torch::Tensor g = gatherPoints(pts, idx);
  EXPECT_TRUE(g[0][0].equal(pts[0][4]));
  g.sum().backward();
  EXPECT_FLOAT_EQ(pts.grad()[0][4][0].item<float>(), 2.0f);
  EXPECT_FLOAT_EQ(pts.grad()[0][0][0].item<float>(), 0.0f);
}

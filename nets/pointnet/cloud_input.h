// What a point network reads of one object's cloud: a fixed number of its points, and the seed
// that makes the choice of those points depend on the cloud alone.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace dtf::nets {

// n points of `points` as a 1 x n x 3 float tensor: a random subset without replacement when
// there are enough, else all of them plus random repeats. Throws std::invalid_argument when empty.
torch::Tensor resamplePoints(const std::vector<Eigen::Vector3f>& points, int64_t n, std::mt19937& rng);

// A seed for one cloud's draws at inference, from `seed` and the cloud itself (its size and a
// few of its points): an object's pose or class then depends on its own points only, not on
// which other objects share the frame's batch or in what order.
uint32_t cloudSeed(uint32_t seed, const std::vector<Eigen::Vector3f>& points);

}  // namespace dtf::nets

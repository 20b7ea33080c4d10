// Turning pose samples into network tensors: a fixed number of points per object (random subset,
// or repeats when there are fewer), and for training the true pose, symmetry, model points and
// field codes of each sample.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <map>
#include <random>
#include <vector>

#include "core/nets/pose_field_link.h"
#include "core/nets/pose_training_sample.h"

namespace dtf::nets {

// n points of `points` as a 1 x n x 3 float tensor: a random subset without replacement when
// there are enough, else all of them plus random repeats. Throws std::invalid_argument when empty.
torch::Tensor resamplePoints(const std::vector<Eigen::Vector3f>& points, int64_t n, std::mt19937& rng);

// A seed for one cloud's draws at inference, from `seed` and the cloud itself (its size and a
// few of its points): an object's pose or class then depends on its own points only, not on
// which other objects share the frame's batch or in what order.
uint32_t cloudSeed(uint32_t seed, const std::vector<Eigen::Vector3f>& points);

struct PoseBatch {
  torch::Tensor points;       // B x N x 3
  torch::Tensor category;     // B int64
  torch::Tensor R, t, size;   // B x 3 x 3, B x 3, B x 3 (true)
  torch::Tensor symmetric;    // B bool
  torch::Tensor modelPoints;  // B x M x 3 canonical
  torch::Tensor g, v;         // B x Zg, B x Zv (undefined without a field)
  torch::Tensor templatePoints;  // B x K x 3 (undefined without a field)
};

// modelPoints: canonical surface points per instance name, at least modelPointCount each; a
// sample whose instance is missing there throws InputError. field may be null (no codes).
PoseBatch makePoseBatch(const std::vector<const PoseTrainingSample*>& samples, int64_t pointsPerObject,
                        const std::map<std::string, std::vector<Eigen::Vector3f>>& modelPoints, int64_t modelPointCount,
                        const PoseFieldLink* field, std::mt19937& rng, torch::Device device);

}  // namespace dtf::nets

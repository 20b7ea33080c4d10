// Turning pose samples into network tensors: a fixed number of points per object (random subset,
// or repeats when there are fewer), and for training the true pose, symmetry, model points and
// field codes of each sample.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <map>
#include <random>
#include <vector>

#include "core/samples/pose_sample.h"
#include "nets/pointnet/cloud_input.h"
#include "nets/pose/field_link.h"

namespace dtf::nets {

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
// generators: one per sample, which its point subsets draw from (so that a sample's draws do not
// depend on the other samples of the batch, nor on which process prepares it).
PoseBatch makePoseBatch(const std::vector<const PoseTrainingSample*>& samples, int64_t pointsPerObject,
                        const std::map<std::string, std::vector<Eigen::Vector3f>>& modelPoints, int64_t modelPointCount,
                        const PoseFieldLink* field, std::vector<std::mt19937>& generators, torch::Device device);

}  // namespace dtf::nets

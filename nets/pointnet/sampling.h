// The two index-selection steps of a PointNet++ set abstraction: farthest-point sampling picks
// well-spread centroids, ball query picks each centroid's neighbours. Neither is differentiable
// (they return indices), so both run on the CPU whatever the tensors' device and hand back
// int64 indices on the input's device; gathering with them keeps gradients.
#pragma once
#include <torch/types.h>

namespace dtf::nets {

// Farthest-point sampling, as in PointNet++: start from point 0, then repeatedly add the point
// whose distance to the chosen set is largest (ties: lowest index).
//   xyz  B x N x 3 float
//   m    number of samples, 1 <= m <= N
// Returns B x m int64 indices into N.
torch::Tensor farthestPointSample(const torch::Tensor& xyz, int64_t m);

// Ball query, as in PointNet++: for each centroid the first k points (in index order) within
// `radius` (distance <= radius); when fewer than k are found the first one found fills the rest,
// and a centroid with none at all (only possible if it is not itself a point) gets its nearest point.
//   xyz        B x N x 3, centroids B x M x 3
// Returns B x M x k int64 indices into N.
torch::Tensor ballQuery(const torch::Tensor& xyz, const torch::Tensor& centroids, double radius, int64_t k);

// Gathers rows by index along dimension 1: points B x N x C, index B x ... (any trailing shape)
// -> B x ... x C. Differentiable with respect to points.
torch::Tensor gatherPoints(const torch::Tensor& points, const torch::Tensor& index);

}  // namespace dtf::nets

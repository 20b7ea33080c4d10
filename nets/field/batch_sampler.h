// Random training batches over many shapes at once: every shape's samples live in one tensor on
// the training device, so a batch (instances x points) is drawn with a few vectorised index ops
// instead of a loop over shapes.
#pragma once
#include <torch/torch.h>

#include <vector>

#include "core/samples/field_shapes.h"

namespace dtf::nets {

struct FieldBatch {
  torch::Tensor points;    // [B * N, 3]
  torch::Tensor sdf;       // [B * N] target (0 for surface points)
  torch::Tensor instance;  // [B * N] int64 row into the code tables
  torch::Tensor batchInstances;  // [B] the distinct rows drawn (for the code regulariser)
};

class FieldBatchSampler {
 public:
  FieldBatchSampler(const std::vector<FieldShape>& shapes, torch::Device device);

  // instances shapes (with replacement), pointsPerInstance samples each, surfaceFraction of them
  // surface points with target 0 (only for shapes that have surface samples).
  FieldBatch sample(int instances, int pointsPerInstance, float surfaceFraction) const;

  int numShapes() const { return static_cast<int>(volumeCount_.size(0)); }

 private:
  torch::Tensor volume_;       // [total, 4] x y z sdf
  torch::Tensor volumeStart_, volumeCount_;
  torch::Tensor surface_;      // [total, 3]
  torch::Tensor surfaceStart_, surfaceCount_;
  torch::Device device_;
};

}  // namespace dtf::nets

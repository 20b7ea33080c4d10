// Random training batches over many shapes at once: every shape's samples live in one tensor on
// the training device, so a batch (instances x points) is drawn with a few vectorised index ops
// instead of a loop over shapes.
#pragma once
#include <torch/torch.h>

#include <optional>
#include <vector>

#include "core/samples/field_shapes.h"
#include "nets/distributed/data_parallel.h"

namespace dtf::nets {

struct FieldBatch {
  torch::Tensor points;    // [B * N, 3]
  torch::Tensor sdf;       // [B * N] target (0 for surface points)
  torch::Tensor instance;  // [B * N] int64 row into the code tables
  torch::Tensor batchInstances;  // [B] the distinct rows drawn (for the code regulariser)
  // Rows [k * volumePerInstance, (k + 1) * volumePerInstance) are the volume samples of the k-th
  // instance of batchInstances (the surface samples follow all of them).
  int64_t volumePerInstance = 0;
};

class FieldBatchSampler {
 public:
  FieldBatchSampler(const std::vector<FieldShape>& shapes, torch::Device device);

  // instances shapes (with replacement), pointsPerInstance samples each, surfaceFraction of them
  // surface points with target 0 (only for shapes that have surface samples). Every draw is made
  // for all `instances` (so it does not depend on the shard); with a shard only the instances
  // [begin, end) of them are gathered: a data-parallel rank's part of the global batch, the same
  // rows the single process gets for them.
  FieldBatch sample(int instances, int pointsPerInstance, float surfaceFraction,
                    std::optional<BatchShard> shard = std::nullopt) const;

  int numShapes() const { return static_cast<int>(volumeCount_.size(0)); }

 private:
  torch::Tensor volume_;       // [total, 4] x y z sdf
  torch::Tensor volumeStart_, volumeCount_;
  torch::Tensor surface_;      // [total, 3]
  torch::Tensor surfaceStart_, surfaceCount_;
  torch::Device device_;
};

}  // namespace dtf::nets

// Data-parallel training over N processes on libtorch's c10d engine (ProcessGroupGloo, on a
// TCPStore rendezvous): every rank computes the loss of its shard of the global batch, the
// gradients are averaged over the ranks before each optimiser step, so every rank holds the same
// weights after every step. A group of one process has no process group at all and every call is
// a no-op, so the trainers keep one code path.
//
// Semantics the trainers rely on:
// - The global batch is the sum of the ranks' batches: shardOfBatch() splits it contiguously, so
//   rank r draws the whole step's batch from the step's seed exactly as one process would and
//   keeps only its rows [begin, end). Every random draw stays seeded by the step.
// - A rank's loss is its shard's mean loss times shardLossWeight(shard, globalBatch, worldSize)
//   (= worldSize * shard rows / globalBatch, 1 when the shards are equal): averageGradients()
//   takes the mean over the ranks, so the step's gradient is that of the global batch's mean
//   loss, as one process computes it, up to float-reduction order.
// - Logged values (StepLoss::logged) are summed over the ranks by the training loop: a trainer
//   logs its shard's mean times shardShare(shard, globalBatch) (= shard rows / globalBatch), so
//   the sum is the single-process value. See TrainingLoopSpec in nets/training/training_loop.h.
// - Not synchronised: BatchNorm layers in training mode normalise with their rank's batch
//   statistics (as PyTorch's DistributedDataParallel without SyncBatchNorm), and their running
//   statistics are rank 0's when it saves. That is the one difference from the single-process
//   curve beyond float-reduction order.
#pragma once
#include <torch/csrc/distributed/c10d/Store.hpp>
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dtf::nets {

// How a process joins a group. url: "tcp://HOST:PORT" (the TCP store rank 0 serves), "" = from
// the environment (torchrun's variables) or a single process.
struct DistributedOptions {
  std::string url;
  int worldSize = 1, rank = 0, localRank = 0;
  double timeoutSeconds = 300;  // a collective or the rendezvous waiting longer fails
  // A CUDA device picks NCCL (buckets stay on the GPU) where libtorch is a CUDA build with it
  // (DTF_WITH_NCCL, cmake/Dependencies.cmake); otherwise Gloo, through the CPU.
  torch::Device device = torch::kCPU;
  // > 0: this rank kills itself (SIGKILL, as `kill -9`) after that step of its training loop, for
  // the tests of a rank that dies (--debug-exit-rank-after-step).
  int64_t debugKillAfterStep = 0;
};

// The flags completed from the environment variables torchrun sets: a flag given (url not empty,
// worldSize != 1, rank != 0) wins over MASTER_ADDR + MASTER_PORT, WORLD_SIZE, RANK, LOCAL_RANK.
// Throws std::invalid_argument naming the flag or variable for a bad value (a URL that is not
// tcp://HOST:PORT, a rank outside [0, world size), a world size < 1, a world size > 1 without
// an address).
DistributedOptions distributedFromEnvironment(DistributedOptions flags);

// Host and port of a "tcp://HOST:PORT" URL; std::invalid_argument naming `what` otherwise.
std::pair<std::string, int> parseDistributedUrl(const std::string& url, const std::string& what = "--dist-url");

// Time and volume of the collectives a group ran (summed since connect()).
struct CommunicationStats {
  int64_t calls = 0;  // allreduce calls (one per bucket, one per allReduceSum)
  int64_t bytes = 0;  // payload bytes each rank contributed
  double seconds = 0;  // wall time spent waiting for them
};

class DataParallelGroup {
 public:
  // Joins the group (rank 0 serves the store at the URL's port); a world size of 1 returns a
  // group with no process group. Throws std::runtime_error naming the URL and the rank when the
  // rendezvous does not complete within the timeout.
  static std::shared_ptr<DataParallelGroup> connect(const DistributedOptions& options);
  // A group on a store made by the caller (tests: two threads on one HashStore or TCPStore);
  // options.url is only named in errors.
  static std::shared_ptr<DataParallelGroup> connectWithStore(const DistributedOptions& options,
                                                             const c10::intrusive_ptr<c10d::Store>& store);
  ~DataParallelGroup();

  int rank() const { return options_.rank; }
  int worldSize() const { return options_.worldSize; }
  bool isMain() const { return options_.rank == 0; }
  bool distributed() const { return options_.worldSize > 1; }
  const DistributedOptions& options() const { return options_; }

  // Every parameter's grad replaced by its mean over the ranks: grads flattened into buckets of
  // about 25 MB (one allreduce each), divided by the world size. A parameter without a grad (or
  // not requiring one) is skipped; every rank must skip the same ones (the trainers' graphs are
  // the same on all ranks), which is checked by the first call's element count.
  void averageGradients(const std::vector<torch::Tensor>& parameters);
  // values summed over the ranks, in place (double precision).
  void allReduceSum(std::vector<double>& values);
  // Rank 0's values of the tensors copied to every rank (after resume, before the first step).
  void broadcastParameters(const std::vector<torch::Tensor>& tensors);
  void barrier();

  const CommunicationStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

  // Bucket size in bytes for averageGradients (default 25 MB, as DistributedDataParallel).
  void setBucketBytes(int64_t bytes) { bucketBytes_ = bytes; }

  struct Impl;

 private:
  explicit DataParallelGroup(DistributedOptions options);
  DistributedOptions options_;
  CommunicationStats stats_;
  int64_t bucketBytes_ = 25 * 1024 * 1024;
  int64_t gradientElements_ = -1;  // the first averageGradients call's count, checked after
  std::unique_ptr<Impl> impl_;
};

// The rows [begin, end) of a global batch that a rank computes: contiguous, the first
// globalBatch % worldSize ranks one row more. Empty (begin == end) for a rank beyond the batch.
struct BatchShard {
  int64_t begin = 0, end = 0;
  int64_t size() const { return end - begin; }
};
BatchShard shardOfBatch(int64_t globalBatch, int rank, int worldSize);

// The weight of a rank's shard-mean loss (see the top of this file): worldSize * rows /
// globalBatch; and its share of a logged mean: rows / globalBatch.
inline double shardLossWeight(const BatchShard& shard, int64_t globalBatch, int worldSize) {
  return globalBatch > 0 ? static_cast<double>(worldSize) * static_cast<double>(shard.size()) / globalBatch : 0.0;
}
inline double shardShare(const BatchShard& shard, int64_t globalBatch) {
  return globalBatch > 0 ? static_cast<double>(shard.size()) / globalBatch : 0.0;
}
// The same weighting for a loss written as the shard's SUM over its rows / globalBatch: times
// worldSize (1 for a single process or a null group).
inline double lossScaleForShard(const DataParallelGroup* group) {
  return group ? static_cast<double>(group->worldSize()) : 1.0;
}

}  // namespace dtf::nets

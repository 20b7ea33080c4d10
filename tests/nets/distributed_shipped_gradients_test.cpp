// The gradients of the shipped field and detector averaged by a two-rank Gloo group over
// loopback (one thread per rank, nets/distributed/data_parallel.h): every parameter's grad
// becomes the mean of the two ranks' grads, and the test prints the bytes, buckets and time of
// one all-reduce of them (the measurement behind the scaling estimates).
#include <gtest/gtest.h>
#include <torch/csrc/distributed/c10d/HashStore.hpp>

#include <future>
#include <iostream>

#include "nets/detector/model.h"
#include "nets/distributed/data_parallel.h"
#include "nets/field/model_io.h"

namespace dtf::nets {
namespace {

void averageTwoRanks(const std::string& what, const std::vector<torch::Tensor>& model) {
  auto store = c10::make_intrusive<c10d::HashStore>();
  const int repeats = 10;
  std::vector<torch::Tensor> averaged[2];
  CommunicationStats stats[2];
  auto rankThread = [&](int rank) {
    DistributedOptions options;
    options.worldSize = 2;
    options.rank = rank;
    options.timeoutSeconds = 60;
    auto group = DataParallelGroup::connectWithStore(options, store);
    std::vector<torch::Tensor> params;
    for (const auto& p : model) {
      params.push_back(torch::zeros_like(p).set_requires_grad(true));
      params.back().mutable_grad() = torch::full_like(p, rank == 0 ? 1.0 : 2.0);
    }
    group->averageGradients(params);  // warm-up: connections and algorithm caches
    for (auto& p : params) p.mutable_grad().fill_(rank == 0 ? 1.0 : 2.0);
    group->resetStats();
    for (int i = 0; i < repeats; ++i) {
      for (auto& p : params) p.mutable_grad().fill_(rank == 0 ? 1.0 : 2.0);
      group->averageGradients(params);
    }
    for (auto& p : params) averaged[rank].push_back(p.grad());
    stats[rank] = group->stats();
  };
  auto other = std::async(std::launch::async, rankThread, 1);
  rankThread(0);
  other.get();
  int64_t elements = 0;
  for (const auto& p : model) elements += p.numel();
  for (int rank = 0; rank < 2; ++rank)
    for (const auto& g : averaged[rank]) ASSERT_TRUE(torch::allclose(g, torch::full_like(g, 1.5)));
  const int64_t bytes = stats[0].bytes / repeats;
  EXPECT_EQ(bytes, elements * 4 + static_cast<int64_t>(model.size()) * 4);  // the grads and the mask
  std::cout << what << ": " << model.size() << " parameters, " << elements << " elements; one all-reduce of their "
            << "gradients: " << bytes << " bytes in " << stats[0].calls / repeats << " call(s), "
            << 1000 * stats[0].seconds / repeats << " ms (rank 0, mean of " << repeats << ")\n";
}

TEST(DistributedShippedGradients, FieldAndDetectorAverageOverTwoRanks) {
  const std::filesystem::path assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
  FieldModel field = loadFieldModel(assets / "field/model");
  averageTwoRanks("shipped field", field.net->parameters());
  DetectorModel detector = DetectorModel::load(assets / "detector", torch::kCPU);
  averageTwoRanks("shipped detector", detector.net->parameters());
}

}  // namespace
}  // namespace dtf::nets

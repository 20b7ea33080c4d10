// The data-parallel group (nets/distributed/data_parallel.h): the batch shards, the flags and
// torchrun's environment, and a real two-rank Gloo group in one process (one thread per rank on
// a shared HashStore, talking over loopback): the mean of the gradients, the sums, the broadcast,
// and a rank that stops answering ending the other's call with an error within the timeout.
#include <gtest/gtest.h>
#include <torch/csrc/distributed/c10d/HashStore.hpp>

#include <chrono>
#include <cstdlib>
#include <future>
#include <thread>

#include "nets/distributed/data_parallel.h"

namespace dtf::nets {
namespace {

TEST(DistributedShard, ContiguousAndTheFirstRanksTakeTheRemainder) {
  const BatchShard a = shardOfBatch(10, 0, 3), b = shardOfBatch(10, 1, 3), c = shardOfBatch(10, 2, 3);
  EXPECT_EQ(a.begin, 0);
  EXPECT_EQ(a.end, 4);
  EXPECT_EQ(b.begin, 4);
  EXPECT_EQ(b.end, 7);
  EXPECT_EQ(c.begin, 7);
  EXPECT_EQ(c.end, 10);
  EXPECT_EQ(shardOfBatch(7, 0, 1).size(), 7);
  EXPECT_EQ(shardOfBatch(2, 3, 4).size(), 0);  // more ranks than rows: an empty shard
  EXPECT_EQ(shardOfBatch(2, 1, 4).begin, 1);
  EXPECT_THROW(shardOfBatch(10, 3, 3), std::invalid_argument);
  // The weights make the mean over ranks of the weighted shard means the global mean.
  double mean = 0;
  for (int r = 0; r < 3; ++r) mean += shardLossWeight(shardOfBatch(10, r, 3), 10, 3) / 3;
  EXPECT_DOUBLE_EQ(mean, 1.0);
  EXPECT_DOUBLE_EQ(shardShare(a, 10), 0.4);
}

struct ScopedEnv {
  std::vector<std::string> names;
  void set(const std::string& name, const std::string& value) {
    setenv(name.c_str(), value.c_str(), 1);
    names.push_back(name);
  }
  ~ScopedEnv() {
    for (const auto& n : names) unsetenv(n.c_str());
  }
};

std::string invalidMessage(const DistributedOptions& flags) {
  try {
    distributedFromEnvironment(flags);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DistributedOptionsTest, FlagsWinOverTorchrunVariables) {
  ScopedEnv env;
  env.set("MASTER_ADDR", "10.0.0.5");
  env.set("MASTER_PORT", "29400");
  env.set("WORLD_SIZE", "4");
  env.set("RANK", "2");
  env.set("LOCAL_RANK", "1");
  DistributedOptions fromEnv = distributedFromEnvironment({});
  EXPECT_EQ(fromEnv.url, "tcp://10.0.0.5:29400");
  EXPECT_EQ(fromEnv.worldSize, 4);
  EXPECT_EQ(fromEnv.rank, 2);
  EXPECT_EQ(fromEnv.localRank, 1);
  DistributedOptions flags;
  flags.url = "tcp://127.0.0.1:1234";
  flags.worldSize = 2;
  flags.rank = 1;
  DistributedOptions given = distributedFromEnvironment(flags);
  EXPECT_EQ(given.url, "tcp://127.0.0.1:1234");
  EXPECT_EQ(given.worldSize, 2);
  EXPECT_EQ(given.rank, 1);
}

TEST(DistributedOptionsTest, BadValuesNameTheFlagOrVariable) {
  DistributedOptions flags;
  flags.worldSize = 2;
  flags.rank = 2;
  flags.url = "tcp://127.0.0.1:1234";
  EXPECT_NE(invalidMessage(flags).find("--rank 2 is outside 0..1"), std::string::npos) << invalidMessage(flags);
  flags.rank = 0;
  flags.url = "http://host:1";
  EXPECT_NE(invalidMessage(flags).find("--dist-url \"http://host:1\""), std::string::npos) << invalidMessage(flags);
  flags.url = "tcp://host:99999";
  EXPECT_NE(invalidMessage(flags).find("1..65535"), std::string::npos);
  flags.url = "";
  EXPECT_NE(invalidMessage(flags).find("needs --dist-url"), std::string::npos) << invalidMessage(flags);
  flags.worldSize = 0;
  EXPECT_NE(invalidMessage(flags).find("--world-size must be at least 1"), std::string::npos);
  {
    ScopedEnv env;
    env.set("WORLD_SIZE", "two");
    EXPECT_NE(invalidMessage({}).find("WORLD_SIZE must be an integer"), std::string::npos) << invalidMessage({});
  }
  {
    ScopedEnv env;
    env.set("MASTER_ADDR", "h");
    EXPECT_NE(invalidMessage({}).find("MASTER_PORT is not"), std::string::npos);
  }
  {
    ScopedEnv env;
    env.set("WORLD_SIZE", "2");
    env.set("RANK", "5");
    env.set("MASTER_ADDR", "h");
    env.set("MASTER_PORT", "1");
    EXPECT_NE(invalidMessage({}).find("RANK 5 is outside 0..1 (WORLD_SIZE 2)"), std::string::npos) << invalidMessage({});
  }
  EXPECT_EQ(distributedFromEnvironment({}).worldSize, 1);
}

TEST(DistributedGroupTest, ASingleProcessGroupDoesNothing) {
  auto group = DataParallelGroup::connect({});
  EXPECT_TRUE(group->isMain());
  EXPECT_FALSE(group->distributed());
  torch::Tensor p = torch::ones({3}, torch::requires_grad());
  p.mutable_grad() = torch::full({3}, 2.0);
  group->averageGradients({p});
  EXPECT_TRUE(torch::equal(p.grad(), torch::full({3}, 2.0)));
  std::vector<double> v{1.5};
  group->allReduceSum(v);
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(group->stats().calls, 0);
}

// Runs body(rank, group) on two threads, each with its own Gloo group on one HashStore.
template <typename Body>
void runTwoRanks(double timeoutSeconds, Body body) {
  auto store = c10::make_intrusive<c10d::HashStore>();
  auto rankThread = [&](int rank) {
    DistributedOptions options;
    options.worldSize = 2;
    options.rank = rank;
    options.timeoutSeconds = timeoutSeconds;
    auto group = DataParallelGroup::connectWithStore(options, store);
    body(rank, *group);
  };
  auto other = std::async(std::launch::async, rankThread, 1);
  rankThread(0);
  other.get();
}

TEST(DistributedGroupTest, TwoRanksAverageGradientsAndSumValues) {
  std::vector<torch::Tensor> results[2];
  std::vector<double> sums[2];
  CommunicationStats stats[2];
  runTwoRanks(20, [&](int rank, DataParallelGroup& group) {
    group.setBucketBytes(16);  // several buckets: 4 floats each
    torch::NoGradGuard noGrad;
    std::vector<torch::Tensor> params;
    for (int64_t n : {3, 5, 2}) params.push_back(torch::zeros({n}).set_requires_grad(true));
    params[0].mutable_grad() = torch::full({3}, rank == 0 ? 1.0 : 3.0);
    params[1].mutable_grad() = torch::arange(5, torch::kFloat32) * (rank + 1);
    // The third has a grad on rank 1 only: rank 0 contributes zeros.
    if (rank == 1) params[2].mutable_grad() = torch::full({2}, 4.0);
    torch::Tensor frozen = torch::ones({2});  // no grad required: left alone
    params.push_back(frozen);
    group.averageGradients(params);
    for (int i = 0; i < 3; ++i) results[rank].push_back(params[i].grad().clone());
    sums[rank] = {rank + 0.5, 10.0 * rank};
    group.allReduceSum(sums[rank]);
    stats[rank] = group.stats();
  });
  for (int rank = 0; rank < 2; ++rank) {
    EXPECT_TRUE(torch::allclose(results[rank][0], torch::full({3}, 2.0)));
    EXPECT_TRUE(torch::allclose(results[rank][1], torch::arange(5, torch::kFloat32) * 1.5));
    EXPECT_TRUE(torch::allclose(results[rank][2], torch::full({2}, 2.0)));
    EXPECT_DOUBLE_EQ(sums[rank][0], 2.0);
    EXPECT_DOUBLE_EQ(sums[rank][1], 10.0);
    // 10 floats in buckets of at most 4 floats (3 | 5 | 2: a parameter is never split), the
    // mask (3 floats) and the two sums.
    EXPECT_EQ(stats[rank].calls, 3 + 1 + 1);
    EXPECT_EQ(stats[rank].bytes, (10 + 3) * 4 + 2 * 8);
    EXPECT_GT(stats[rank].seconds, 0);
  }
}

TEST(DistributedGroupTest, BroadcastCopiesRankZerosParameters) {
  torch::Tensor got[2];
  runTwoRanks(20, [&](int rank, DataParallelGroup& group) {
    torch::Tensor p = torch::full({2, 3}, rank == 0 ? 7.0 : -1.0).set_requires_grad(true);
    group.broadcastParameters({p});
    group.barrier();
    got[rank] = p.detach().clone();
  });
  EXPECT_TRUE(torch::equal(got[0], torch::full({2, 3}, 7.0)));
  EXPECT_TRUE(torch::equal(got[1], torch::full({2, 3}, 7.0)));
}

TEST(DistributedGroupTest, ARankThatStopsAnsweringEndsTheOtherWithinTheTimeout) {
  std::string message;
  double waited = 0;
  std::promise<void> rankZeroDone;
  auto done = rankZeroDone.get_future();
  runTwoRanks(2, [&](int rank, DataParallelGroup& group) {
    if (rank == 1) {
      done.wait();  // joined, then never takes part in a collective
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> values{1.0};
    try {
      group.allReduceSum(values);
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rankZeroDone.set_value();
  });
  EXPECT_NE(message.find("rank 0 of 2: the sum of the logged values failed"), std::string::npos) << message;
  EXPECT_NE(message.find("within 2 s"), std::string::npos) << message;
  EXPECT_LT(waited, 10.0);
}

TEST(DistributedGroupTest, ARankThatNeverJoinsEndsTheRendezvousWithinTheTimeout) {
  auto store = c10::make_intrusive<c10d::HashStore>();
  DistributedOptions options;
  options.worldSize = 2;
  options.timeoutSeconds = 1;
  const auto start = std::chrono::steady_clock::now();
  try {
    DataParallelGroup::connectWithStore(options, store);
    FAIL() << "joined a group whose rank 1 never came";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 0 of 2 could not connect to the other ranks"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(DistributedGroupTest, TcpRendezvousWithNobodyAtTheAddressFails) {
  DistributedOptions options;
  options.worldSize = 2;
  options.rank = 1;
  options.url = "tcp://127.0.0.1:1";  // nobody serves a store there
  options.timeoutSeconds = 1;
  const auto start = std::chrono::steady_clock::now();
  try {
    DataParallelGroup::connect(options);
    FAIL() << "joined a store nobody serves";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 1 of 2 could not join tcp://127.0.0.1:1"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 15.0);
}

}  // namespace
}  // namespace dtf::nets

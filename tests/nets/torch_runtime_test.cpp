#include <gtest/gtest.h>
#include <torch/torch.h>

#include "core/nets/torch_runtime.h"

TEST(TorchRuntime, ParsesDevicesAndRefusesNonsense) {
  EXPECT_TRUE(dtf::nets::parseDevice("cpu").is_cpu());
  EXPECT_THROW(dtf::nets::parseDevice("tpu"), std::invalid_argument);
  if (!torch::cuda::is_available()) EXPECT_THROW(dtf::nets::parseDevice("cuda"), std::invalid_argument);
}

TEST(TorchRuntime, ThreadCountIsApplied) {
  dtf::nets::configureTorchThreads(1);
  EXPECT_EQ(torch::get_num_threads(), 1);
}

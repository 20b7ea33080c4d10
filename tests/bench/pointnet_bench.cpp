// Benchmark (not a test): the shipped pose network's forward pass on B random clouds of 512
// points, with each set abstraction run as its modules (1x1 Conv2d, BatchNorm2d, ReLU) and in
// the folded inference form (nets/pointnet/folded_mlp.h), alternating so that both see the
// same machine. Prints the median of each and the largest difference of the outputs.
// Usage: dtf_bench_pointnet [POSE_MODEL_DIR] [THREADS] [CLOUDS]   (defaults: assets/pose 2 20)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nets/pointnet/set_abstraction.h"
#include "nets/pose/model_io.h"
#include "nets/training/torch_runtime.h"

namespace {
using namespace dtf::nets;

void setFolded(PoseNetwork& net, bool on) {
  for (const auto& m : net->modules())
    if (auto* sa = m->as<SetAbstractionImpl>()) sa->setFoldedInference(on);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : std::string(DTF_SOURCE_DIR) + "/assets/pose";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const int clouds = argc > 3 ? std::atoi(argv[3]) : 20;
  configureTorchThreads(threads);
  PoseNetwork net = loadPoseModel(dir);
  net->eval();
  torch::NoGradGuard noGrad;
  torch::manual_seed(1);
  torch::Tensor points = torch::randn({clouds, 512, 3}) * 0.05 + torch::tensor({0.0f, 0.0f, 0.8f});
  torch::Tensor category = torch::arange(clouds, torch::kLong) % 6;
  torch::Tensor g = torch::zeros({clouds, net->templateCodeDim()}), v = torch::zeros({clouds, net->deformationCodeDim()});
  std::vector<double> modulesMs, foldedMs;
  double maxDiff = 0;
  for (int round = 0; round < 21; ++round) {
    for (bool folded : {false, true}) {
      setFolded(net, folded);
      const auto t0 = std::chrono::steady_clock::now();
      PoseOutput out = net->forward(points, category, g, v);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      (folded ? foldedMs : modulesMs).push_back(ms);
      if (round == 0 && folded) {
        setFolded(net, false);
        maxDiff = (net->forward(points, category, g, v).t - out.t).abs().max().item<double>();
      }
    }
  }
  std::printf("pose network, %d clouds of 512 points, %d thread(s), median of 21:\n", clouds, threads);
  std::printf("  modules (Conv2d + BatchNorm2d): %7.2f ms  (%.2f per cloud)\n", median(modulesMs), median(modulesMs) / clouds);
  std::printf("  folded matrix products:         %7.2f ms  (%.2f per cloud)\n", median(foldedMs), median(foldedMs) / clouds);
  std::printf("  largest translation difference: %.2g m\n", maxDiff);
}

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <stdexcept>

#include "nets/pointnet/folded_mlp.h"
#include "nets/pointnet/set_abstraction.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
// Batch norms with statistics and affine parameters far from their initial (identity) values,
// so a fold that dropped or misplaced any of them would show.
void randomiseBatchNorms(torch::nn::Module& m) {
  torch::NoGradGuard noGrad;
  for (auto& child : m.modules()) {
    if (auto bn = child->as<torch::nn::BatchNorm2d>()) {
      bn->running_mean.uniform_(-0.5, 0.5);
      bn->running_var.uniform_(0.2, 3.0);
      bn->weight.uniform_(0.5, 2.0);
      bn->bias.uniform_(-0.3, 0.3);
    }
  }
}

// The folded inference form against the modules run as they are, in eval mode.
float foldedVersusModules(SetAbstraction& sa, const torch::Tensor& xyz, const torch::Tensor& features,
                          torch::Tensor* centresFolded = nullptr, torch::Tensor* centresModules = nullptr) {
  sa->eval();
  torch::NoGradGuard noGrad;
  sa->setFoldedInference(true);
  SetAbstractionOutput folded = sa->forward(xyz, features);
  sa->setFoldedInference(false);
  SetAbstractionOutput modules = sa->forward(xyz, features);
  EXPECT_EQ(folded.features.sizes(), modules.features.sizes());
  if (centresFolded) *centresFolded = folded.xyz, *centresModules = modules.xyz;
  return (folded.features - modules.features).abs().max().item<float>() /
         modules.features.abs().max().clamp_min(1e-6).item<float>();
}
}  // namespace

TEST(PointNetFoldedMlp, FirstLevelOnCoordinatesMatchesTheModules) {
  torch::manual_seed(5);
  SetAbstractionOptions o;
  o.centroids = 16, o.radius = 0.3, o.neighbours = 8, o.inChannels = 0, o.widths = {8, 8, 16};
  SetAbstraction sa(o);
  randomiseBatchNorms(*sa);
  torch::Tensor xyz = torch::rand({3, 64, 3}) - 0.5;
  torch::Tensor cf, cm;
  EXPECT_LT(foldedVersusModules(sa, xyz, torch::Tensor(), &cf, &cm), 1e-5);
  EXPECT_TRUE(torch::equal(cf, cm));
}

TEST(PointNetFoldedMlp, LevelWithFeaturesMatchesTheModules) {
  torch::manual_seed(6);
  SetAbstractionOptions o;
  o.centroids = 8, o.radius = 0.4, o.neighbours = 6, o.inChannels = 5, o.widths = {12, 7};
  SetAbstraction sa(o);
  randomiseBatchNorms(*sa);
  EXPECT_LT(foldedVersusModules(sa, torch::rand({2, 32, 3}) - 0.5, torch::randn({2, 32, 5})), 1e-5);
}

TEST(PointNetFoldedMlp, GlobalLevelMatchesTheModules) {
  torch::manual_seed(7);
  SetAbstractionOptions o;
  o.centroids = 0, o.inChannels = 4, o.widths = {9, 11};
  SetAbstraction sa(o);
  randomiseBatchNorms(*sa);
  torch::Tensor cf, cm;
  EXPECT_LT(foldedVersusModules(sa, torch::rand({2, 10, 3}), torch::randn({2, 10, 4}), &cf, &cm), 1e-5);
  EXPECT_TRUE(torch::equal(cf, cm));
}

TEST(PointNetFoldedMlp, TrainingModeKeepsTheModules) {
  // In training the batch norms use the batch's statistics, which a fold cannot know: the
  // folded form must not be taken there, whatever the switch says.
  torch::manual_seed(8);
  SetAbstractionOptions o;
  o.centroids = 4, o.radius = 0.5, o.neighbours = 4, o.widths = {6};
  SetAbstraction sa(o);
  randomiseBatchNorms(*sa);
  torch::Tensor xyz = torch::rand({2, 16, 3});
  sa->train();
  sa->setFoldedInference(true);
  torch::Tensor a = sa->forward(xyz, torch::Tensor()).features;
  sa->setFoldedInference(false);
  torch::Tensor b = sa->forward(xyz, torch::Tensor()).features;
  EXPECT_TRUE(torch::allclose(a, b));
  sa->eval();
  torch::NoGradGuard noGrad;
  sa->setFoldedInference(true);
  EXPECT_FALSE(torch::allclose(a, sa->forward(xyz, torch::Tensor()).features, 1e-3, 1e-3));
}

TEST(PointNetFoldedMlp, RejectsAnMlpThatIsNotConvBatchNormTriples) {
  torch::nn::Sequential notTriples(torch::nn::Linear(3, 4), torch::nn::ReLU());
  EXPECT_THROW(foldConvBatchNorm(notTriples), std::invalid_argument);
  torch::nn::Sequential wrongKinds(torch::nn::Linear(3, 4), torch::nn::BatchNorm2d(4), torch::nn::ReLU());
  EXPECT_THROW(foldConvBatchNorm(wrongKinds), std::invalid_argument);
}

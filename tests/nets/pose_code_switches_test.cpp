// The ablation switches of the heads' input (strategies.use_template_code / use_deformation_code):
// a network built without one of the field's codes must ignore that code and still read the other.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <Eigen/LU>

#include <filesystem>

#include "nets/pose/config.h"
#include "nets/pose/inference.h"
#include "nets/pose/network.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
constexpr int64_t kG = 4, kV = 3;

PoseNetwork makeNetwork(bool useTemplate, bool useDeformation) {
  torch::manual_seed(3);
  PoseConfig c = readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json");
  c.strategies.useTemplateCode = useTemplate;
  c.strategies.useDeformationCode = useDeformation;
  PoseNetwork net(c, kG, kV);
  net->setMeanSizes(torch::full({6, 3}, 0.2));
  return net;
}

PoseQuery query(float g, float v) {
  PoseQuery q;
  q.category = Category::Mug;
  for (int i = 0; i < 200; ++i)
    q.points.emplace_back(0.05f * std::sin(0.3f * i), 0.04f * std::cos(0.7f * i), 0.6f + 0.03f * std::sin(1.1f * i));
  q.templateCode.assign(kG, g);
  q.deformCode.assign(kV, v);
  return q;
}

// How far apart two estimates are (rotation entries and translation).
double difference(const ObjectPose& a, const ObjectPose& b) { return (a.R - b.R).norm() + (a.t - b.t).norm(); }
}  // namespace

TEST(PoseCodeSwitches, WithoutTheTemplateCodeOnlyTheDeformationCodeMatters) {
  PoseNetwork net = makeNetwork(false, true);
  const ObjectPose base = estimatePoses(net, {query(0, 0)})[0];
  EXPECT_LT(difference(base, estimatePoses(net, {query(5, 0)})[0]), 1e-9);
  EXPECT_GT(difference(base, estimatePoses(net, {query(0, 5)})[0]), 1e-6);
  EXPECT_NEAR(base.R.determinant(), 1.0, 1e-6);
}

TEST(PoseCodeSwitches, WithoutTheDeformationCodeOnlyTheTemplateCodeMatters) {
  PoseNetwork net = makeNetwork(true, false);
  const ObjectPose base = estimatePoses(net, {query(0, 0)})[0];
  EXPECT_LT(difference(base, estimatePoses(net, {query(0, 5)})[0]), 1e-9);
  EXPECT_GT(difference(base, estimatePoses(net, {query(5, 0)})[0]), 1e-6);
}

TEST(PoseCodeSwitches, SwitchesSurviveTheConfigRoundTrip) {
  PoseConfig c = readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json");
  c.strategies.useDeformationCode = false;
  PoseConfig back = poseConfigFromJson(c.toJson(), "round trip");
  EXPECT_FALSE(back.strategies.useDeformationCode);
  EXPECT_TRUE(back.strategies.useTemplateCode);
}

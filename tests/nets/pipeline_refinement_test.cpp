// The estimator's IR stage on the shipped models and the first demo frame (ground-truth masks):
// it is refinePose with the pipeline's own iteration count and point subsets, which refinePose
// takes as arguments rather than as RefineOptions fields the estimator would overwrite. (On these
// objects IR never keeps its re-run regression, so the subsets cannot be told apart here.)
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>

#include "core/detection/object_points.h"
#include "core/io/nocs_frame_reader.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/estimation_stages.h"
#include "nets/pipeline/estimator.h"
#include "nets/pose/model_io.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
bool samePose(const ObjectPose& a, const ObjectPose& b) { return a.R == b.R && a.t == b.t && a.size == b.size; }
}  // namespace

TEST(PipelineRefinement, IsRefinePoseWithThePipelinesIterationCount) {
  torch::set_num_threads(1);
  const auto assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
  PoseNetwork pose = loadPoseModel(assets / "pose");
  FieldModel field = loadFieldModel(assets / "field/model");
  const std::vector<std::string> frames = listNocsFrames(assets / "demo/clean");
  ASSERT_FALSE(frames.empty());
  const RgbdFrame frame = readNocsFrame(frames[0]);
  const std::vector<Detection> all = detectionsFromGroundTruth(frame, field);
  ASSERT_FALSE(all.empty());
  const std::vector<Detection> dets{all[0]};

  PipelineOptions o;
  o.refine.alignment.steps = 5;  // enough to move the pose, few to keep the test short
  const PipelineResult plain = estimateObjects(pose, field, frame, dets, o);
  ASSERT_EQ(plain.objects.size(), 1u);
  // The object's query as the estimator builds it.
  PoseQuery q;
  q.category = plain.objects[0].category;
  q.points = keepPointsNearMedian(maskedPoints(frame, dets[0].mask),
                                  0.75f * pose->meanSizes()[categoryIndex(q.category)].norm().item<float>(),
                                  static_cast<size_t>(o.minPoints));
  q.templateCode = codeRow(field.net->categoryCodes, categoryIndex(q.category));
  q.deformCode = plain.objects[0].deformCode;
  const ObjectPose& start = plain.objects[0].pose;

  const RefineResult once = refinePose(pose, field, q, start, 1, o.poseSubsets, o.refine);
  const RefineResult twice = refinePose(pose, field, q, start, 2, o.poseSubsets, o.refine);
  // The comparisons below can tell the iteration counts apart.
  EXPECT_FALSE(samePose(once.pose, twice.pose));
  EXPECT_TRUE(samePose(refinePose(pose, field, q, start, 0, o.poseSubsets, o.refine).pose, start));

  o.refineIterations = 1;
  const PipelineResult r1 = estimateObjects(pose, field, frame, dets, o);
  ASSERT_EQ(r1.objects.size(), 1u);
  EXPECT_TRUE(samePose(r1.objects[0].pose, once.pose));
  EXPECT_EQ(r1.objects[0].deformCode, once.deformCode);
  o.refineIterations = 2;
  const PipelineResult r2 = estimateObjects(pose, field, frame, dets, o);
  ASSERT_EQ(r2.objects.size(), 1u);
  EXPECT_TRUE(samePose(r2.objects[0].pose, twice.pose));
  EXPECT_EQ(r2.objects[0].deformCode, twice.deformCode);
}

// The example pair in tests/data/metrics: pose metrics worked out by hand (see its README.md).
#include <gtest/gtest.h>

#include "core/eval/eval_file.h"
#include "core/eval/metrics_report.h"
#include "core/eval/nocs_metrics.h"

namespace dtf {
namespace {

TEST(EvalFixture, ExamplePairGivesTheHandComputedPoseMetrics) {
  const std::string dir = std::string(DTF_TEST_DATA_DIR) + "/data/metrics/";
  const auto gt = readEvalFile(dir + "gt.json", EvalFileKind::GroundTruth);
  const auto pred = readEvalFile(dir + "pred.json", EvalFileKind::Prediction);
  for (IouMode mode : {IouMode::Exact, IouMode::Aabb, IouMode::Nocs}) {
    const NocsMetrics m = evaluateNocs(gt, pred, mode);
    ASSERT_EQ(m.perCategory.size(), 4u);
    const auto j = metricsToJson(m);
    EXPECT_EQ(j["iou_mode"], iouModeName(mode));
    EXPECT_NEAR(j["mAP"]["5deg2cm"].get<double>(), 25, 1e-9) << iouModeName(mode);
    EXPECT_NEAR(j["mAP"]["5deg5cm"].get<double>(), 50, 1e-9);
    EXPECT_NEAR(j["mAP"]["10deg2cm"].get<double>(), 25, 1e-9);
    EXPECT_NEAR(j["mAP"]["10deg5cm"].get<double>(), 50, 1e-9);
    EXPECT_NEAR(j["mAP"]["10deg10cm"].get<double>(), 75, 1e-9);
    EXPECT_EQ(j["per_category"]["camera"]["iou25"].get<double>(), 0);
    EXPECT_FALSE(j["per_category"].contains("bowl"));
  }
}

}  // namespace
}  // namespace dtf

// The detector stage's table follows the pipeline's rule: a category with no ground truth in the
// split has AP null and stays out of the mean AP.
#include <gtest/gtest.h>

#include "nets/detector/evaluation.h"

namespace dtf::nets {
namespace {

TEST(DetectorEvaluationJson, CategoryWithoutTruthIsLeftOutOfTheMean) {
  DetectorEvaluation eval;
  const double aps[6] = {0.0, 0.6, 0.4, 0.5, 0.3, 0.8};
  for (int i = 0; i < 6; ++i) {
    eval.categories[i].groundTruths = i == 0 ? 0 : 10;  // no bottle in this split
    eval.categories[i].detections = 3;                 // false positives of the absent category count nowhere
    eval.categories[i].ap = aps[i];
  }
  const nlohmann::json j = eval.toJson();
  EXPECT_TRUE(j["categories"]["bottle"]["ap"].is_null());
  EXPECT_NEAR(j["categories"]["bowl"]["ap"].get<double>(), 0.6, 1e-12);
  EXPECT_NEAR(j["mean"]["ap"].get<double>(), (0.6 + 0.4 + 0.5 + 0.3 + 0.8) / 5, 1e-12);

  DetectorEvaluation empty;
  EXPECT_TRUE(empty.toJson()["mean"]["ap"].is_null());
}

}  // namespace
}  // namespace dtf::nets

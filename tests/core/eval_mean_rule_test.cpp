// The mean over categories: a category without ground truth is left out, never counted as 0.
#include <gtest/gtest.h>

#include "core/eval/voc_average_precision.h"

namespace dtf {
namespace {

TEST(EvalMeanRule, CategoriesWithoutTruthAreLeftOut) {
  // Six categories, the first (say bottle) absent from the split: the mean is over the other five.
  const std::vector<std::pair<size_t, double>> perCategory = {{0, 0.0}, {4, 0.5}, {2, 0.7}, {1, 0.3}, {6, 0.4}, {3, 0.9}};
  const std::optional<double> mean = meanOverCategoriesWithTruth(perCategory);
  ASSERT_TRUE(mean.has_value());
  EXPECT_NEAR(*mean, (0.5 + 0.7 + 0.3 + 0.4 + 0.9) / 5, 1e-12);
  EXPECT_FALSE(meanOverCategoriesWithTruth({{0, 0.0}, {0, 0.0}}).has_value());
  EXPECT_FALSE(meanOverCategoriesWithTruth({}).has_value());
}

}  // namespace
}  // namespace dtf

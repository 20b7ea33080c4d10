#include <gtest/gtest.h>

#include "core/common/category.h"

using namespace dtf;

TEST(Category, NamesAndIdsRoundTrip) {
  for (Category c : kCategories) {
    EXPECT_EQ(categoryFromName(categoryName(c)), c);
    EXPECT_EQ(categoryFromId(categoryId(c)), c);
  }
  EXPECT_FALSE(categoryFromName("teapot").has_value());
  EXPECT_FALSE(categoryFromId(7).has_value());
  EXPECT_EQ(categoryIndex(Category::Bottle), 0);
  EXPECT_EQ(categoryIndex(Category::Mug), 5);
}

TEST(Category, SymmetryFollowsTheProtocol) {
  EXPECT_TRUE(isAxisSymmetric(Category::Bottle));
  EXPECT_TRUE(isAxisSymmetric(Category::Bowl));
  EXPECT_TRUE(isAxisSymmetric(Category::Can));
  EXPECT_FALSE(isAxisSymmetric(Category::Camera));
  EXPECT_FALSE(isAxisSymmetric(Category::Laptop));
  EXPECT_FALSE(isAxisSymmetric(Category::Mug, true));
  EXPECT_TRUE(isAxisSymmetric(Category::Mug, false));
}

#include <gtest/gtest.h>

#include "core/common/median.h"
#include "core/common/number_format.h"

using dtf::duration;
using dtf::rounded;

// What the command line prints for a measured time: as many digits as the measurement holds.
TEST(CliNumberFormat, DurationsAreRoundedToTheirScale) {
  EXPECT_EQ(duration(0.4213), "0.42 ms");
  EXPECT_EQ(duration(8.345), "8.3 ms");
  EXPECT_EQ(duration(165.4), "165 ms");
  EXPECT_EQ(duration(7397.81), "7.4 s");
  EXPECT_EQ(duration(72077), "72 s");
  EXPECT_EQ(duration(186000), "3.1 min");
}

TEST(CliNumberFormat, RatesKeepThreeSignificantDigits) {
  EXPECT_EQ(rounded(15.4321), "15.4");
  EXPECT_EQ(rounded(0.031234), "0.0312");
  EXPECT_EQ(rounded(1234.4), "1234");
  EXPECT_EQ(rounded(0.0), "0");
}

TEST(Median, MiddleValueOrMeanOfTheTwoMiddleOnes) {
  EXPECT_EQ(dtf::median({}), 0);
  EXPECT_EQ(dtf::median({3, 1, 2}), 2);
  EXPECT_EQ(dtf::median({4, 1, 3, 2}), 2.5);  // not the upper middle (3)
}

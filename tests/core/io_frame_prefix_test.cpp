#include <gtest/gtest.h>

#include "core/io/frame_prefix.h"

using dtf::framePrefixOf;

TEST(FramePrefix, AFileOfTheFrameNamesItsPrefix) {
  EXPECT_EQ(framePrefixOf("assets/demo/clean/0000_color.png"), "assets/demo/clean/0000");
  EXPECT_EQ(framePrefixOf("d/0003_depth.png"), "d/0003");
  EXPECT_EQ(framePrefixOf("0001_mask.png"), "0001");
  EXPECT_EQ(framePrefixOf("d/0001_coord.png"), "d/0001");
  EXPECT_EQ(framePrefixOf("d/0001_meta.txt"), "d/0001");
  EXPECT_EQ(framePrefixOf("d/0001_gt.json"), "d/0001");
}

TEST(FramePrefix, OtherArgumentsStayAsGiven) {
  EXPECT_EQ(framePrefixOf("assets/demo/clean/0000"), "assets/demo/clean/0000");
  EXPECT_EQ(framePrefixOf("d/0000.png"), "d/0000.png");
  EXPECT_EQ(framePrefixOf("d/_color.png"), "d/_color.png");  // no prefix left to name
  EXPECT_EQ(framePrefixOf(""), "");
}

// The contact sheet of frames: an annotated frame gets its four tiles; a bare capture (colour and
// depth only, as a real sensor gives) opens too, with black mask and coord tiles, so real captures
// can sit beside generated frames on one sheet.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/data/scene_contact_sheet.h"
#include "tests/common/nocs_fixture.h"

namespace dtf {
namespace fs = std::filesystem;

TEST(SceneContactSheet, BareCaptureRowBesideAnAnnotatedFrame) {
  const std::string annotated = test::demoFramePrefixes().at(0);
  const fs::path dir = fs::temp_directory_path() / "contact_sheet_bare";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* file : {"_color.png", "_depth.png"}) fs::copy_file(annotated + file, dir / (std::string("0000") + file));
  fs::copy_file(fs::path(annotated).parent_path() / "intrinsics.json", dir / "intrinsics.json");

  const int tile = 160;
  const cv::Mat sheet = frameContactSheet({{annotated, "generated"}, {(dir / "0000").string(), "capture"}}, tile);
  const int tileHeight = tile * 480 / 640;
  ASSERT_EQ(sheet.cols, 4 * tile);
  ASSERT_EQ(sheet.rows, 2 * tileHeight);
  // Below the label strip: the annotated row's mask tile shows objects, the capture's is black.
  const cv::Rect maskBody(2 * tile, 30, tile, tileHeight - 30);
  const cv::Mat generatedMask = sheet(maskBody), captureMask = sheet(maskBody + cv::Point(0, tileHeight));
  EXPECT_GT(cv::countNonZero(generatedMask.reshape(1)), 100);
  EXPECT_EQ(cv::countNonZero(captureMask.reshape(1)), 0);
  // Its colour tile is the same picture as the annotated frame's.
  const cv::Rect colorBody(0, 30, tile, tileHeight - 30);
  EXPECT_EQ(cv::norm(sheet(colorBody), sheet(colorBody + cv::Point(0, tileHeight)), cv::NORM_INF), 0.0);
  fs::remove_all(dir);
}

}  // namespace dtf

// A user's own RGB-D capture: colour + depth + camera, no annotations (core/io/capture_files.h and
// the FrameAnnotations modes of readNocsFrame). The captures are copies of a shipped demo frame
// with the annotation files left out, so their colour and depth are known.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/geometry/depth_back_projection.h"
#include "core/io/capture_files.h"
#include "core/io/frame_prefix.h"
#include "core/io/image_file.h"
#include "core/io/nocs_frame_reader.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;
using dtf::test::freshTestDir;

namespace {
const fs::path kDemo = fs::path(DTF_SOURCE_DIR) / "assets/demo/clean";

// DIR/0000_color.png, _depth.png and intrinsics.json of the demo's frame 0000, nothing else.
fs::path bareCapture() {
  const fs::path d = freshTestDir();
  for (const char* f : {"0000_color.png", "0000_depth.png", "intrinsics.json"}) fs::copy_file(kDemo / f, d / f);
  return d;
}

FrameReadOptions withAnnotations(FrameAnnotations a) {
  FrameReadOptions o;
  o.annotations = a;
  return o;
}

double maxDifference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }
}  // namespace

TEST(IoCapture, BareCaptureReadsInAutoModeAndFailsInRequiredMode) {
  const fs::path d = bareCapture();
  const std::string prefix = (d / "0000").string();
  EXPECT_INPUT_ERROR(readNocsFrame(prefix), "0000_mask.png", "not found");
  const RgbdFrame bare = readNocsFrame(prefix, withAnnotations(FrameAnnotations::Auto));
  EXPECT_TRUE(bare.mask.empty());
  EXPECT_TRUE(bare.meta.empty());
  EXPECT_FALSE(bare.gt.has_value());
  EXPECT_EQ(bare.colorFile, prefix + "_color.png");
  EXPECT_EQ(bare.depthFile, prefix + "_depth.png");
  const RgbdFrame full = readNocsFrame((kDemo / "0000").string());
  EXPECT_EQ(maxDifference(bare.colorBgr, full.colorBgr), 0);
  EXPECT_EQ(maxDifference(bare.depthMm, full.depthMm), 0);
  EXPECT_EQ(bare.intrinsics.fx, full.intrinsics.fx);
}

TEST(IoCapture, AutoModeReadsAnnotationsWhenThereAndNamesTheMissingHalf) {
  const RgbdFrame annotated = readNocsFrame((kDemo / "0000").string(), withAnnotations(FrameAnnotations::Auto));
  EXPECT_FALSE(annotated.mask.empty());
  EXPECT_FALSE(annotated.meta.empty());
  EXPECT_TRUE(annotated.gt.has_value());
  EXPECT_FALSE(annotated.coord.empty());

  const fs::path d = bareCapture();
  const std::string prefix = (d / "0000").string();
  fs::copy_file(kDemo / "0000_mask.png", d / "0000_mask.png");
  EXPECT_INPUT_ERROR(readNocsFrame(prefix, withAnnotations(FrameAnnotations::Auto)), "0000_meta.txt", "not found",
                     "0000_mask.png is there");
  fs::remove(d / "0000_mask.png");
  fs::copy_file(kDemo / "0000_meta.txt", d / "0000_meta.txt");
  EXPECT_INPUT_ERROR(readNocsFrame(prefix, withAnnotations(FrameAnnotations::Auto)), "0000_mask.png", "not found",
                     "0000_meta.txt is there");
  // None ignores whatever lies beside the images.
  EXPECT_TRUE(readNocsFrame(prefix, withAnnotations(FrameAnnotations::None)).meta.empty());
  // A gt.json or coord.png alone is not read without mask and meta.
  fs::remove(d / "0000_meta.txt");
  fs::copy_file(kDemo / "0000_gt.json", d / "0000_gt.json");
  EXPECT_FALSE(readNocsFrame(prefix, withAnnotations(FrameAnnotations::Auto)).gt.has_value());
}

TEST(IoCapture, JpegColourIsFoundByPrefixAndListed) {
  const fs::path d = bareCapture();
  const cv::Mat color = cv::imread((d / "0000_color.png").string(), cv::IMREAD_UNCHANGED);
  fs::remove(d / "0000_color.png");
  ASSERT_TRUE(cv::imwrite((d / "0000_color.jpg").string(), color));
  EXPECT_EQ(listNocsFrames(d), std::vector<std::string>{(d / "0000").string()});
  const RgbdFrame f = readNocsFrame((d / "0000").string(), withAnnotations(FrameAnnotations::Auto));
  EXPECT_EQ(f.colorFile, (d / "0000_color.jpg").string());
  EXPECT_EQ(f.colorBgr.size(), color.size());
  EXPECT_LT(cv::norm(f.colorBgr, color, cv::NORM_L1) / color.total() / 3, 8.0);  // JPEG's loss, a few levels
  EXPECT_EQ(framePrefixOf((d / "0000_color.jpg").string()), (d / "0000").string());
}

TEST(IoCapture, TumScaledDepthGivesTheSamePointsAsMillimetres) {
  const fs::path d = bareCapture();
  const RgbdFrame mm = readNocsFrame((d / "0000").string(), withAnnotations(FrameAnnotations::Auto));
  double maxMm = 0;
  cv::minMaxLoc(mm.depthMm, nullptr, &maxMm);
  ASSERT_LT(maxMm * 5, 65535) << "the demo frame's depth must fit 16 bits at 5000 units per metre";
  cv::Mat tum;
  mm.depthMm.convertTo(tum, CV_16U, 5.0);
  const fs::path t = d / "tum";
  fs::create_directories(t);
  fs::copy_file(d / "0000_color.png", t / "rgb.png");
  writePngAtomically(t / "depth.png", tum);
  CaptureSpec spec;
  spec.color = (t / "rgb.png").string();
  spec.depth = (t / "depth.png").string();
  spec.intrinsics = "577.5,577.5,319.5,239.5";
  spec.depthScale = 5000;
  const RgbdFrame r = readCapture(spec);
  EXPECT_EQ(r.prefix, (t / "rgb").string());
  EXPECT_EQ(r.depthFile, spec.depth);
  EXPECT_EQ(maxDifference(r.depthMm, mm.depthMm), 0);
  const auto a = backProjectDepth(mm.depthMm, mm.intrinsics), b = backProjectDepth(r.depthMm, r.intrinsics);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  // Read as millimetres, the same file is five times as far: the flag is what decides.
  spec.depthScale = 1000;
  EXPECT_GT(cv::norm(readCapture(spec).depthMm, mm.depthMm, cv::NORM_INF), 0);
  // Another scale rounds to millimetres: 3 units of 1/3000 m are 1 mm.
  writePngAtomically(t / "depth.png", cv::Mat(mm.depthMm.size(), CV_16UC1, cv::Scalar(3)));
  spec.depthScale = 3000;
  double lo = 0, hi = 0;
  cv::minMaxLoc(readCapture(spec).depthMm, &lo, &hi);
  EXPECT_EQ(lo, 1);
  EXPECT_EQ(hi, 1);
  // Beyond 16-bit millimetres after the conversion: no reading, not a wrapped distance.
  writePngAtomically(t / "depth.png", cv::Mat(mm.depthMm.size(), CV_16UC1, cv::Scalar(40000)));
  spec.depthScale = 100;
  EXPECT_EQ(cv::countNonZero(readCapture(spec).depthMm), 0);
}

TEST(IoCapture, IntrinsicsFlagOverridesTheFileAndTakesTheImageSize) {
  const fs::path d = bareCapture();
  CaptureSpec spec;
  spec.frame = (d / "0000_color.png").string();
  spec.intrinsics = " 600.5, 601 ,320,240.25";
  const RgbdFrame f = readCapture(spec);
  EXPECT_EQ(f.intrinsicsSource.kind, IntrinsicsSource::Kind::CommandLine);
  EXPECT_EQ(f.intrinsics.fx, 600.5);
  EXPECT_EQ(f.intrinsics.fy, 601);
  EXPECT_EQ(f.intrinsics.cx, 320);
  EXPECT_EQ(f.intrinsics.cy, 240.25);
  EXPECT_EQ(f.intrinsics.width, f.colorBgr.cols);
  EXPECT_EQ(f.intrinsics.height, f.colorBgr.rows);
  // Without the flag, the intrinsics.json beside the frame.
  EXPECT_EQ(readCapture({spec.frame, "", "", "", 1000}).intrinsicsSource.kind, IntrinsicsSource::Kind::File);
}

TEST(IoCapture, BadIntrinsicsFlagsNameTheFlag) {
  for (const char* bad : {"", "600,600,320", "600,600,320,240,1", "600,600,320,x", "a,b,c,d", "600,,320,240",
                          "600,600,320,240,", "0,600,320,240", "-5,600,320,240", "600,nan,320,240", "600,600,inf,240"}) {
    SCOPED_TRACE(bad);
    EXPECT_INPUT_ERROR(parseIntrinsicsFlag(bad), "--intrinsics");
  }
  EXPECT_INPUT_ERROR(parseIntrinsicsFlag("600,600,320"), "--intrinsics", "expected fx,fy,cx,cy", "'600,600,320'");
  EXPECT_INPUT_ERROR(parseIntrinsicsFlag("0,600,320,240"), "--intrinsics", "positive");
  // A principal point off the image is found once the image size is known.
  const fs::path d = bareCapture();
  EXPECT_INPUT_ERROR(readCapture({(d / "0000").string(), "", "", "600,600,9000,240", 1000}), "--intrinsics");
}

TEST(IoCapture, BadDepthScaleAndIncompleteFilesNameTheFlag) {
  const fs::path d = bareCapture();
  const std::string prefix = (d / "0000").string();
  for (double scale : {0.0, -1000.0, std::nan("")})
    EXPECT_INPUT_ERROR(readCapture({prefix, "", "", "", scale}), "--depth-scale", "positive");
  EXPECT_INPUT_ERROR(readCapture({"", prefix + "_color.png", "", "", 1000}), "--color", "needs --depth");
  EXPECT_INPUT_ERROR(readCapture({"", "", prefix + "_depth.png", "", 1000}), "--depth", "needs --color");
  EXPECT_INPUT_ERROR(readCapture({prefix, prefix + "_color.png", prefix + "_depth.png", "", 1000}), "--color/--depth",
                     "not both");
  EXPECT_INPUT_ERROR(readCapture({}), "--frame", "no frame");
  // Explicit files of a NOCS-named frame keep its prefix, so its annotations are found.
  const RgbdFrame f = readCapture({"", prefix + "_color.png", prefix + "_depth.png", "", 1000});
  EXPECT_EQ(f.prefix, prefix);
}

TEST(IoCapture, DepthOfAnotherSizeNamesBothFiles) {
  const fs::path d = bareCapture();
  writePngAtomically(d / "small_depth.png", cv::Mat(240, 320, CV_16UC1, cv::Scalar(800)));
  CaptureSpec spec;
  spec.color = (d / "0000_color.png").string();
  spec.depth = (d / "small_depth.png").string();
  EXPECT_INPUT_ERROR(readCapture(spec), spec.depth, "320x240", "0000_color.png", "640x480");
}

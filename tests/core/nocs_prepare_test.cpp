// The pieces of `dtf prepare nocs` (core/nocs/prepare_*.h) that the command-line tests
// (tests/cli_prepare.cmake) see only through their output: the frame writer's colour copy and
// finished-frame marker, the CAMERA metric sizes, the frame names and the run's refusals.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <thread>

#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/io/image_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nocs/prepare_frame_writer.h"
#include "core/nocs/prepare_instance_sizes.h"
#include "core/nocs/prepare_nocs.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dtf_nocs_prepare_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string kDemo = std::string(DTF_SOURCE_DIR) + "/assets/demo/clean/0000";

}  // namespace

TEST(NocsPrepareFrameWriter, CopiedColourIsTheSourceAndReadsLikeTheEncodedOne) {
  const fs::path dir = scratch("writer");
  RgbdFrame frame = readNocsFrame(kDemo);
  ASSERT_TRUE(writePreparedFrame(dir / "copy", frame, kDemo + "_color.png", PreparedColor::Copy));
  EXPECT_FALSE(writePreparedFrame(dir / "encode", frame, kDemo + "_color.png", PreparedColor::Encode));
  EXPECT_EQ(readWholeFile(dir / "copy_color.png"), readWholeFile(kDemo + "_color.png"));
  const cv::Mat copied = readImageFile(dir / "copy_color.png"), encoded = readImageFile(dir / "encode_color.png");
  ASSERT_EQ(copied.size(), encoded.size());
  EXPECT_EQ(cv::norm(copied, encoded, cv::NORM_INF), 0.0);
  // Read back as a project frame: the same objects and poses.
  const RgbdFrame back = readNocsFrame((dir / "copy").string());
  ASSERT_TRUE(back.gt.has_value());
  ASSERT_EQ(back.gt->size(), frame.gt->size());
  EXPECT_EQ(cv::norm(back.depthMm, frame.depthMm, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(back.mask, frame.mask, cv::NORM_INF), 0.0);
}

TEST(NocsPrepareFrameWriter, ColourThatIsNoPlainRgbPngIsEncoded) {
  const fs::path dir = scratch("writer_jpeg_source");
  RgbdFrame frame = readNocsFrame(kDemo);
  // A source that is not a PNG of the frame's size (here: a greyscale PNG) is not copied.
  cv::Mat grey(frame.colorBgr.size(), CV_8UC1, cv::Scalar(90));
  writePngAtomically(dir / "grey.png", grey);
  EXPECT_FALSE(writePreparedFrame(dir / "out", frame, dir / "grey.png", PreparedColor::Copy));
  EXPECT_EQ(cv::norm(readImageFile(dir / "out_color.png"), frame.colorBgr, cv::NORM_INF), 0.0);
}

TEST(NocsPrepareFrameWriter, GroundTruthIsAlwaysWrittenAndMarksTheFrameDone) {
  const fs::path dir = scratch("marker");
  RgbdFrame frame = readNocsFrame(kDemo);
  frame.gt.reset();  // no object with a pose: the frame is still finished
  EXPECT_FALSE(preparedFrameExists(dir / "000000"));
  writePreparedFrame(dir / "000000", frame, kDemo + "_color.png", PreparedColor::Copy);
  EXPECT_TRUE(preparedFrameExists(dir / "000000"));
  const RgbdFrame back = readNocsFrame((dir / "000000").string());
  ASSERT_TRUE(back.gt.has_value());
  EXPECT_TRUE(back.gt->empty());
}

TEST(NocsPrepareSizes, TheLowestFrameWinsWhateverTheOrder) {
  FirstFrameSizes forward, backward;
  for (int k = 0; k < 50; ++k) forward.offer("mug_a", k, Eigen::Vector3d::Constant(0.1 + k));
  for (int k = 49; k >= 0; --k) backward.offer("mug_a", k, Eigen::Vector3d::Constant(0.1 + k));
  ASSERT_EQ(forward.sizes().size(), 1u);
  EXPECT_EQ(forward.sizes().at("mug_a"), Eigen::Vector3d::Constant(0.1));
  EXPECT_EQ(backward.sizes().at("mug_a"), Eigen::Vector3d::Constant(0.1));
}

TEST(NocsPrepareSizes, IndexEntriesAreUpdatedOnceAndOthersKept) {
  const fs::path dir = scratch("sizes");
  fs::create_directories(dir / "instances");
  {
    std::ofstream index(dir / "instances" / "index.json");
    index << R"({"format": "dtf-instances-1", "instances": [
      {"name": "a", "metric_size": [0.5, 0.5, 0.70710678], "metric_scale": 1.0, "extra": 7},
      {"name": "b", "metric_size": [0.5, 0.5, 0.70710678], "metric_scale": 1.0}]})";
  }
  const Eigen::Vector3d size(0.03, 0.04, 0.12);
  EXPECT_EQ(updateInstanceMetricSizes(dir, {{"a", size}}), 1);
  const std::string once = readWholeFile(dir / "instances" / "index.json");
  EXPECT_EQ(updateInstanceMetricSizes(dir, {{"a", size}}), 0);
  EXPECT_EQ(readWholeFile(dir / "instances" / "index.json"), once);
  const auto j = nlohmann::json::parse(once);
  EXPECT_DOUBLE_EQ(j["instances"][0]["metric_scale"].get<double>(), 0.13);
  EXPECT_EQ(j["instances"][0]["extra"].get<int>(), 7);
  EXPECT_DOUBLE_EQ(j["instances"][1]["metric_scale"].get<double>(), 1.0);
}

TEST(NocsPrepareNames, SixDigitsInPublishedOrder) {
  EXPECT_EQ(preparedFrameName(0), "000000");
  EXPECT_EQ(preparedFrameName(42), "000042");
  EXPECT_EQ(preparedFrameName(274999), "274999");
  EXPECT_LT(preparedFrameName(9999), preparedFrameName(10000));
}

TEST(NocsPrepareRun, RefusesWhenNothingCanBePrepared) {
  const fs::path root = scratch("empty_root"), out = scratch("empty_out");
  PrepareNocsOptions o;
  o.root = root;
  o.out = out;
  try {
    prepareNocs(o);
    FAIL() << "an empty root was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing could be prepared"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("camera/train"), std::string::npos) << e.what();
  }
  // The report says what was looked for even then.
  EXPECT_TRUE(fs::exists(out / "prepare_report.json"));
}

TEST(NocsPrepareRun, RefusesBadOptions) {
  const fs::path root = scratch("options_root");
  PrepareNocsOptions o;
  o.root = root;
  o.out = root / "out";
  o.splits = {"real_train", "real_train"};
  EXPECT_THROW(prepareNocs(o), InputError);
  o.splits = {"real_tset"};
  EXPECT_THROW(prepareNocs(o), InputError);
  o.splits = {"real_test"};
  o.threads = 0;
  EXPECT_THROW(prepareNocs(o), InputError);
  o.threads = 2;
  o.instances = o.frames = false;
  EXPECT_THROW(prepareNocs(o), InputError);
  o.frames = true;
  o.root = root / "missing";
  EXPECT_THROW(prepareNocs(o), InputError);
}

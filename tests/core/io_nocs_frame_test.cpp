#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/io/coord_map.h"
#include "core/io/depth_encoding.h"
#include "core/io/frame_warnings.h"
#include "core/io/gt_file.h"
#include "core/io/image_file.h"
#include "core/io/intrinsics_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/io/nocs_frame_writer.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;
using dtf::test::freshTestDir;

namespace {
// A 640x480 frame with two objects (ids 1 and 2) and a third meta entry (id 3) with no pixels.
RgbdFrame syntheticFrame(int width = 640, int height = 480) {
  RgbdFrame f;
  f.colorBgr.create(height, width, CV_8UC3);
  f.depthMm.create(height, width, CV_16UC1);
  f.mask = cv::Mat(height, width, CV_8UC1, cv::Scalar(255));
  f.coord = cv::Mat(height, width, CV_32FC3, cv::Scalar::all(std::nanf("")));
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      f.colorBgr.at<cv::Vec3b>(v, u) = cv::Vec3b(u % 256, v % 256, (u + v) % 256);
      // Spans both bytes within the plausible range of CAMERA depth (kMaxPlausibleDepthMm); 65535
      // itself is read as a hole (the saturation test below).
      f.depthMm.at<uint16_t>(v, u) = static_cast<uint16_t>((u * 97 + v * 131) % (kMaxPlausibleDepthMm + 1));
      int id = (u < width / 4) ? 1 : (v > height / 2 ? 2 : 255);
      f.mask.at<uint8_t>(v, u) = static_cast<uint8_t>(id);
      if (id != 255) f.coord.at<cv::Vec3f>(v, u) = cv::Vec3f((u % 256) / 255.f - 0.5f, (v % 256) / 255.f - 0.5f, 0.5f - (id * 40) / 255.f);
    }
  f.meta = {{1, Category::Mug, "mug_0007", ""}, {2, Category::Laptop, "02992529", "abc123"}, {3, Category::Distractor, "box_1", ""}};
  GtObject g;
  g.category = Category::Mug;
  g.pose.t = {0.1, -0.2, 0.9};
  g.pose.size = {0.12, 0.1, 0.09};
  g.handleVisible = false;
  g.instanceId = 1;
  g.model = "mug_0007";
  g.params = {{"radius", 0.04}, {"handle", true}};
  f.gt = std::vector<GtObject>{g};
  return f;
}

void expectSameFrame(const RgbdFrame& a, const RgbdFrame& b) {
  EXPECT_EQ(cv::norm(a.colorBgr, b.colorBgr, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.depthMm, b.depthMm, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.mask, b.mask, cv::NORM_INF), 0);
  ASSERT_EQ(b.coord.type(), CV_32FC3);
  for (int v = 0; v < a.coord.rows; ++v)
    for (int u = 0; u < a.coord.cols; ++u) {
      cv::Vec3f x = a.coord.at<cv::Vec3f>(v, u), y = b.coord.at<cv::Vec3f>(v, u);
      if (std::isnan(x[0])) {
        ASSERT_TRUE(std::isnan(y[0])) << u << "," << v;
      } else {
        ASSERT_LT(cv::norm(x - y, cv::NORM_INF), 0.5 / 255 + 1e-6) << u << "," << v;
      }
    }
  ASSERT_EQ(a.meta.size(), b.meta.size());
  for (size_t i = 0; i < a.meta.size(); ++i) {
    EXPECT_EQ(a.meta[i].instanceId, b.meta[i].instanceId);
    EXPECT_EQ(a.meta[i].category, b.meta[i].category);
    EXPECT_EQ(a.meta[i].model, b.meta[i].model);
    EXPECT_EQ(a.meta[i].synset, b.meta[i].synset);
  }
  ASSERT_TRUE(b.gt.has_value());
  ASSERT_EQ(b.gt->size(), 1u);
  const GtObject &x = a.gt->at(0), &y = b.gt->at(0);
  EXPECT_EQ(x.category, y.category);
  EXPECT_TRUE(x.pose.R.isApprox(y.pose.R));
  EXPECT_EQ(x.pose.t, y.pose.t);  // JSON doubles round-trip exactly
  EXPECT_EQ(x.pose.size, y.pose.size);
  EXPECT_EQ(x.handleVisible, y.handleVisible);
  EXPECT_EQ(x.instanceId, y.instanceId);
  EXPECT_EQ(x.model, y.model);
  EXPECT_EQ(x.params, y.params);
}

std::string prefixIn(const fs::path& d) { return (d / "0000").string(); }
}  // namespace

TEST(IoNocsFrame, RoundTripInBothDepthEncodings) {
  for (DepthEncoding enc : {DepthEncoding::Uint16Mm, DepthEncoding::ThreeChannel}) {
    fs::path d = freshTestDir();
    RgbdFrame f = syntheticFrame();
    writeNocsFrame(prefixIn(d), f, enc);
    RgbdFrame r = readNocsFrame(prefixIn(d));
    expectSameFrame(f, r);
    EXPECT_EQ(r.prefix, prefixIn(d));
    EXPECT_EQ(r.instancesWithoutPixels, std::vector<int>{3});
    // No intrinsics.json: the preset follows the depth encoding (d is under the temp dir).
    if (!findIntrinsicsFile(d).empty()) GTEST_SKIP() << "an intrinsics.json above " << d << " hides the defaults";
    const bool camera = enc == DepthEncoding::ThreeChannel;
    EXPECT_EQ(r.intrinsicsSource.kind, camera ? IntrinsicsSource::Kind::Camera25Default : IntrinsicsSource::Kind::Real275Default);
    EXPECT_EQ(r.intrinsics.fx, camera ? 577.5 : 591.0125);
  }
}

TEST(IoNocsFrame, StoredEncodingsAreTheNocsOnes) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame();
  f.depthMm.at<uint16_t>(0, 0) = 0x1234;
  f.coord.at<cv::Vec3f>(0, 0) = cv::Vec3f(0.5f, -0.5f, 0.5f);  // x max, y min, z max
  writeNocsFrame(prefixIn(d), f, DepthEncoding::ThreeChannel);
  cv::Mat depth = cv::imread(prefixIn(d) + "_depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_8UC3);
  EXPECT_EQ(depth.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0x12, 0x34));  // depth = ch1 * 256 + ch2
  cv::Mat coord = cv::imread(prefixIn(d) + "_coord.png", cv::IMREAD_UNCHANGED);
  EXPECT_EQ(coord.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // B = 1 - (z + .5), G = y + .5, R = x + .5
  EXPECT_EQ(coord.at<cv::Vec3b>(0, 400), cv::Vec3b(0, 0, 0));  // background is black
  writeNocsFrame(prefixIn(d), f, DepthEncoding::Uint16Mm);
  depth = cv::imread(prefixIn(d) + "_depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(depth.at<uint16_t>(0, 0), 0x1234);
}

TEST(IoNocsFrame, IntrinsicsComeFromTheNearestJson) {
  fs::path d = freshTestDir();
  fs::create_directories(d / "scenes" / "test");
  CameraIntrinsics k{600, 610, 300, 200, 640, 480};
  writeIntrinsicsFile(d / "intrinsics.json", k);
  writeNocsFrame((d / "scenes" / "test" / "0000").string(), syntheticFrame());
  RgbdFrame r = readNocsFrame((d / "scenes" / "test" / "0000").string());
  EXPECT_EQ(r.intrinsicsSource.kind, IntrinsicsSource::Kind::File);
  EXPECT_EQ(r.intrinsicsSource.file, d / "intrinsics.json");
  EXPECT_EQ(r.intrinsics.fy, 610);
  writeIntrinsicsFile(d / "scenes" / "test" / "intrinsics.json", CameraIntrinsics::real275());
  r = readNocsFrame((d / "scenes" / "test" / "0000").string());
  EXPECT_EQ(r.intrinsicsSource.file, d / "scenes" / "test" / "intrinsics.json");
  EXPECT_EQ(r.intrinsics.cx, 322.525);
}

TEST(IoNocsFrame, ListsFramesInOrderAndReadsWithoutAnnotations) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  for (const char* id : {"0002", "0000", "0001"}) writeNocsFrame((d / id).string(), f);
  dtf::test::writeAllBytes(d / "notes.txt", "x");
  EXPECT_EQ(listNocsFrames(d), (std::vector<std::string>{(d / "0000").string(), (d / "0001").string(), (d / "0002").string()}));
  fs::remove(d / "0001_mask.png");
  fs::remove(d / "0001_meta.txt");
  RgbdFrame r = readNocsFrame((d / "0001").string(), FrameReadOptions{FrameAnnotations::None});
  EXPECT_TRUE(r.mask.empty());
  EXPECT_EQ(r.depthMm.cols, 64);
  EXPECT_INPUT_ERROR(listNocsFrames(d / "nope"), "nope", "not a folder");
}

TEST(IoNocsFrame, ThreeChannelMaskUsesChannelTwo) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  writeNocsFrame(prefixIn(d), f);
  cv::Mat three;
  cv::Mat zeros(f.mask.size(), CV_8UC1, cv::Scalar(7));  // channels 0 and 1 hold an id not in meta
  cv::merge(std::vector<cv::Mat>{zeros, zeros, f.mask}, three);
  writePngAtomically(prefixIn(d) + "_mask.png", three);
  EXPECT_EQ(cv::norm(readNocsFrame(prefixIn(d)).mask, f.mask, cv::NORM_INF), 0);
}

TEST(IoNocsFrame, BadImagesAreRefusedWithTheFileNamed) {
  fs::path d = freshTestDir();
  const std::string p = prefixIn(d);
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  auto reset = [&] { writeNocsFrame(p, f); };

  reset();
  fs::remove(p + "_depth.png");
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_depth.png", "not found");
  reset();
  fs::remove(p + "_meta.txt");
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_meta.txt", "not found");
  reset();
  dtf::test::writeAllBytes(p + "_color.png", "");
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_color.png", "empty");
  reset();
  std::string png = dtf::test::readAllBytes(p + "_depth.png");
  dtf::test::writeAllBytes(p + "_depth.png", png.substr(0, png.size() / 2));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_depth.png", "truncated");
  reset();
  dtf::test::writeAllBytes(p + "_mask.png", "GIF89a this is not a png at all");
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_mask.png", "not an image");
  reset();
  writePngAtomically(p + "_depth.png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(3)));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_depth.png", "8-bit single-channel");
  reset();
  writePngAtomically(p + "_color.png", cv::Mat(48, 64, CV_16UC3, cv::Scalar(3, 4, 5)));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_color.png", "16-bit");
  reset();
  writePngAtomically(p + "_mask.png", cv::Mat(48, 64, CV_16UC1, cv::Scalar(255)));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_mask.png", "8-bit");
  reset();
  writePngAtomically(p + "_depth.png", cv::Mat(48, 63, CV_16UC1, cv::Scalar(3)));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_depth.png", "64x48");
  reset();
  writePngAtomically(p + "_mask.png", cv::Mat(47, 64, CV_8UC1, cv::Scalar(255)));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_mask.png", "64x47");
  reset();
  writePngAtomically(p + "_coord.png", cv::Mat(48, 65, CV_8UC3, cv::Scalar(0)));
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_coord.png", "65x48");
}

TEST(IoNocsFrame, MaskAndMetaMustAgree) {
  fs::path d = freshTestDir();
  const std::string p = prefixIn(d);
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  f.mask.at<uint8_t>(40, 60) = 9;
  writeNocsFrame(p, f);
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_mask.png", "instance id 9", "meta.txt");

  f = syntheticFrame(64, 48);
  f.gt->at(0).instanceId = 5;
  writeNocsFrame(p, f);
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_gt.json object 0", "instance_id 5");
  f.gt->at(0).instanceId = 2;  // a laptop in meta.txt
  writeNocsFrame(p, f);
  EXPECT_INPUT_ERROR(readNocsFrame(p), "0000_gt.json object 0", "laptop");
}

TEST(IoNocsFrame, MalformedMetaLinesNameTheLine) {
  const std::string w = "x_meta.txt";
  EXPECT_EQ(parseMetaText("1 6 mug_0001\n\n2 0 03797390 ab12\r\n", w).size(), 2u);
  EXPECT_INPUT_ERROR(parseMetaText("1 6 mug\n2 6\n", w), "x_meta.txt:2", "2 field");
  EXPECT_INPUT_ERROR(parseMetaText("1 9 thing\n", w), "x_meta.txt:1", "unknown class id 9");
  EXPECT_INPUT_ERROR(parseMetaText("one 1 bottle\n", w), "x_meta.txt:1", "'one'");
  EXPECT_INPUT_ERROR(parseMetaText("1 1.5 bottle\n", w), "x_meta.txt:1", "'1.5'");
  EXPECT_INPUT_ERROR(parseMetaText("255 1 bottle\n", w), "x_meta.txt:1", "255");
  EXPECT_INPUT_ERROR(parseMetaText("3 1 a\n3 2 b\n", w), "x_meta.txt:2", "twice");
  EXPECT_INPUT_ERROR(parseMetaText("1 2 3 4 5\n", w), "x_meta.txt:1", "5 field");
}

TEST(IoNocsFrame, BadIntrinsicsAreRefused) {
  fs::path d = freshTestDir();
  auto check = [&](const std::string& json, const std::string& part) {
    dtf::test::writeAllBytes(d / "intrinsics.json", json);
    EXPECT_INPUT_ERROR(readIntrinsicsFile(d / "intrinsics.json"), "intrinsics.json", part);
  };
  check(R"({"fx": 500, "fy": 500, "cx": 320, "cy": 240, "width": 640})", "missing field \"height\"");
  check(R"({"fx": 0, "fy": 500, "cx": 320, "cy": 240, "width": 640, "height": 480})", "fx must be a positive");
  check(R"({"fx": 500, "fy": -5, "cx": 320, "cy": 240, "width": 640, "height": 480})", "fy must be a positive");
  check(R"({"fx": 500, "fy": 500, "cx": 700, "cy": 240, "width": 640, "height": 480})", "outside");
  check(R"({"fx": 500, "fy": 500, "cx": 320, "cy": -1, "width": 640, "height": 480})", "outside");
  check(R"({"fx": "500", "fy": 500, "cx": 320, "cy": 240, "width": 640, "height": 480})", "\"fx\" must be a number");
  check(R"({"fx": 500, "fy": 500, "cx": 320, "cy": 240, "width": 640.5, "height": 480})", "integer");
  check(R"({"fx": 500, "fy": 500,)", "not valid JSON");

  // A good file for another image size, and no file for a non-640x480 image.
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", CameraIntrinsics::real275());
  writeNocsFrame(prefixIn(d), f);
  EXPECT_INPUT_ERROR(readNocsFrame(prefixIn(d)), "intrinsics.json", "640x480", "64x48");
  fs::remove(d / "intrinsics.json");
  if (findIntrinsicsFile(d).empty()) EXPECT_INPUT_ERROR(readNocsFrame(prefixIn(d)), "0000_depth.png", "intrinsics.json");
}

TEST(IoNocsFrame, BadGroundTruthIsRefused) {
  fs::path d = freshTestDir();
  auto check = [&](const std::string& json, const std::vector<std::string>& parts) {
    dtf::test::writeAllBytes(d / "0000_gt.json", json);
    try {
      readGtFile(d / "0000_gt.json");
      ADD_FAILURE() << "accepted " << json;
    } catch (const InputError& e) {
      for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  const std::string I = R"("R": [1,0,0, 0,1,0, 0,0,1], "t": [0,0,1], "size": [0.1,0.1,0.1])";
  check(R"({"objects": [{"category": "mug", "handle_visible": true, )" + I + "}, {\"category\": \"teapot\", " + I + "}]}",
        {"0000_gt.json object 1", "teapot"});
  check(R"({"objects": [{"category": "can", "R": [2,0,0, 0,2,0, 0,0,2], "t": [0,0,1], "size": [0.1,0.1,0.1]}]})",
        {"object 0 field R", "not a rotation"});
  check(R"({"objects": [{"category": "can", "R": [1,0,0, 0,1,0, 0,0,-1], "t": [0,0,1], "size": [0.1,0.1,0.1]}]})",
        {"object 0 field R", "det"});
  check(R"({"objects": [{"category": "can", "R": [1,0,0, 0,1,0, 0,0,1], "t": [0,0,1], "size": [0.1,-0.1,0.1]}]})",
        {"object 0 field size", "positive"});
  check(R"({"objects": [{"category": "can", "R": [1,0,0, 0,1,0], "t": [0,0,1], "size": [0.1,0.1,0.1]}]})",
        {"object 0 field R", "9 numbers"});
  check(R"({"objects": [{"category": "mug", )" + I + "}]}", {"object 0", "handle_visible"});
  check(R"({"objects": [{"category": "can", )" + I + R"(, "instance_id": "one"}]})", {"object 0 field instance_id"});
  check(R"({"objects": {}})", {"0000_gt.json", "objects"});
  check(R"({"objects": [)", {"0000_gt.json", "JSON"});
}

TEST(IoNocsFrame, GroundTruthConvertsToMetricsFormat) {
  RgbdFrame f = syntheticFrame(8, 8);
  EvalFrame e = evalFrameFromGt("scenes/test/0000", *f.gt);
  ASSERT_EQ(e.objects.size(), 1u);
  EXPECT_EQ(e.id, "scenes/test/0000");
  EXPECT_EQ(e.objects[0].category, Category::Mug);
  EXPECT_FALSE(e.objects[0].handleVisible);
  EXPECT_EQ(e.objects[0].pose.t, f.gt->at(0).pose.t);
}

TEST(IoNocsFrame, CoordMapDecodesAsTheNocsLoader) {
  // One pixel B=10, G=20, R=30: x = 30/255 - .5, y = 20/255 - .5, z = (1 - 10/255) - .5.
  cv::Mat raw(1, 2, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat mask(1, 2, CV_8UC1, cv::Scalar(1));
  mask.at<uint8_t>(0, 1) = 255;
  cv::Mat c = decodeCoordMap(raw, mask, "c.png");
  EXPECT_FLOAT_EQ(c.at<cv::Vec3f>(0, 0)[0], 30 / 255.f - 0.5f);
  EXPECT_FLOAT_EQ(c.at<cv::Vec3f>(0, 0)[1], 20 / 255.f - 0.5f);
  EXPECT_FLOAT_EQ(c.at<cv::Vec3f>(0, 0)[2], 0.5f - 10 / 255.f);
  EXPECT_TRUE(std::isnan(c.at<cv::Vec3f>(0, 1)[0]));
  EXPECT_EQ(encodeCoordMap(c).at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
  EXPECT_INPUT_ERROR(decodeCoordMap(cv::Mat(1, 2, CV_16UC3), mask, "c.png"), "c.png", "8-bit");
}

TEST(IoNocsFrame, WriterRefusesInconsistentFrames) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame(64, 48);
  f.depthMm = cv::Mat(48, 64, CV_32FC1);
  EXPECT_INPUT_ERROR(writeNocsFrame(prefixIn(d), f), "0000_depth.png", "pixel type");
  f = syntheticFrame(64, 48);
  f.mask = cv::Mat(40, 64, CV_8UC1);
  EXPECT_INPUT_ERROR(writeNocsFrame(prefixIn(d), f), "0000_mask.png", "size");
  EXPECT_FALSE(fs::exists(prefixIn(d) + "_color.png"));  // checked before anything is written
  f = syntheticFrame(64, 48);
  EXPECT_INPUT_ERROR(writeNocsFrame((d / "missing" / "0000").string(), f), "0000_color.png", "folder");
}

TEST(IoNocsFrame, WarningsSayWhatIsLegalButSuspicious) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  f.depthMm.setTo(0, f.mask == 2);  // instance 2 (laptop) has pixels but no depth
  writeNocsFrame(prefixIn(d), f);
  std::vector<std::string> w = frameWarnings(readNocsFrame(prefixIn(d)));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("instance 3 in meta.txt has no pixel"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("instance 2 (laptop)"), std::string::npos) << w[1];
  f.depthMm.setTo(0);
  writeNocsFrame(prefixIn(d), f);
  w = frameWarnings(readNocsFrame(prefixIn(d)));
  EXPECT_NE(w.at(0).find("no valid reading"), std::string::npos) << w.at(0);
}

TEST(IoNocsFrame, PathsWithSpacesAndNonAsciiNames) {
  fs::path d = freshTestDir() / "my scans" / "küche 台所";
  fs::create_directories(d);
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  writeNocsFrame((d / "0007").string(), f, DepthEncoding::ThreeChannel);
  std::vector<std::string> frames = listNocsFrames(d);
  ASSERT_EQ(frames.size(), 1u);
  expectSameFrame(f, readNocsFrame(frames[0]));
  fs::remove(d / "0007_meta.txt");
  EXPECT_INPUT_ERROR(readNocsFrame(frames[0]), "my scans/küche 台所/0007_meta.txt");
}

TEST(IoNocsFrame, ReadOnlyFolderIsAClearError) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop writes";
  fs::path d = freshTestDir();
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_INPUT_ERROR(writeNocsFrame(prefixIn(d), syntheticFrame(8, 8)), "0000_color.png", "not writable");
  fs::permissions(d, fs::perms::owner_all);
}

TEST(IoNocsFrame, SaturatedDepthIsAHoleAndGreyColourIsSaid) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  f.depthMm.setTo(1000);
  f.depthMm(cv::Rect(0, 0, 8, 6)).setTo(65535);  // 48 of 3072 pixels
  writeNocsFrame(prefixIn(d), f);
  cv::Mat grey;
  cv::cvtColor(f.colorBgr, grey, cv::COLOR_BGR2GRAY);
  writePngAtomically(prefixIn(d) + "_color.png", grey);
  const RgbdFrame r = readNocsFrame(prefixIn(d));
  EXPECT_EQ(r.saturatedDepthPixels, 48);
  EXPECT_EQ(r.depthMm.at<uint16_t>(0, 0), 0);
  EXPECT_EQ(r.depthMm.at<uint16_t>(10, 10), 1000);
  EXPECT_EQ(r.colorFileChannels, 1);
  EXPECT_EQ(r.colorBgr.type(), CV_8UC3);
  std::string all;
  for (const std::string& w : frameWarnings(r)) all += w + "\n";
  EXPECT_NE(all.find("greyscale"), std::string::npos) << all;
  EXPECT_NE(all.find("48 depth pixel(s) (1.6%) hold 65535"), std::string::npos) << all;
  EXPECT_NO_THROW(requireDepthReadings(r));
  // Every pixel saturated: no tool can locate anything, and the message says why.
  f.depthMm.setTo(65535);
  writeNocsFrame(prefixIn(d), f);
  EXPECT_INPUT_ERROR(requireDepthReadings(readNocsFrame(prefixIn(d))), "_depth.png", "65535");
  f.depthMm.setTo(0);
  writeNocsFrame(prefixIn(d), f);
  EXPECT_INPUT_ERROR(requireDepthReadings(readNocsFrame(prefixIn(d))), "_depth.png", "0 (no reading) at every pixel");
}

TEST(IoNocsFrame, DegenerateFramesFoldersAndOrphanDepthAreRefused) {
  fs::path d = freshTestDir();
  RgbdFrame f = syntheticFrame(64, 48);
  writeIntrinsicsFile(d / "intrinsics.json", {50, 50, 32, 24, 64, 48});
  writeNocsFrame(prefixIn(d), f);
  // A folder given where a frame prefix is expected.
  EXPECT_INPUT_ERROR(readNocsFrame(d.string()), d.string(), "is a folder; a frame is named by its prefix");
  // A 1x1 frame.
  const fs::path tiny = d / "tiny";
  fs::create_directories(tiny);
  writeIntrinsicsFile(tiny / "intrinsics.json", {1, 1, 0, 0, 1, 1});
  writePngAtomically((tiny / "0000").string() + "_color.png", cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)));
  writePngAtomically((tiny / "0000").string() + "_depth.png", cv::Mat(1, 1, CV_16UC1, cv::Scalar(900)));
  EXPECT_INPUT_ERROR(readNocsFrame((tiny / "0000").string(), FrameReadOptions{FrameAnnotations::None}), "0000_color.png",
                     "image is 1x1; a frame must be at least 8x8");
  // A frame whose colour image is missing does not silently drop out of a listing.
  fs::copy_file(prefixIn(d) + "_depth.png", (d / "0005_depth.png"));
  EXPECT_INPUT_ERROR(listNocsFrames(d), "0005_color.png", "0005_depth.png is there");
}

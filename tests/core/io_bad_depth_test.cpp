// Depth files that are not depth, and frame files that cannot be read to the end: each is refused
// with an InputError naming the file, instead of being decoded as CAMERA depth or hanging the reader.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/io/depth_encoding.h"
#include "core/io/image_file.h"
#include "core/io/intrinsics_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/io/nocs_frame_writer.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;
using dtf::test::freshTestDir;

namespace {
constexpr int kW = 32, kH = 24;

// A frame in `d` with its own intrinsics.json; a textured colour image, so that its blue
// channel is not zero.
std::string writeFrame(const fs::path& d, DepthEncoding encoding = DepthEncoding::Uint16Mm) {
  RgbdFrame f;
  f.colorBgr.create(kH, kW, CV_8UC3);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) f.colorBgr.at<cv::Vec3b>(v, u) = cv::Vec3b(40 + 5 * u, 30 + 7 * v, 200 - 3 * u);
  f.depthMm = cv::Mat(kH, kW, CV_16UC1, cv::Scalar(830));
  f.mask = cv::Mat(kH, kW, CV_8UC1, cv::Scalar(255));
  f.mask(cv::Rect(4, 4, 8, 8)).setTo(1);
  f.meta = {{1, Category::Can, "can_0001", ""}};
  writeIntrinsicsFile(d / "intrinsics.json", {30, 30, 16, 12, kW, kH});
  const std::string prefix = (d / "0000").string();
  writeNocsFrame(prefix, f, encoding);
  return prefix;
}

cv::Mat cameraEncoded(int greenByte, int redByte) {
  cv::Mat raw(kH, kW, CV_8UC3, cv::Scalar(0, greenByte, redByte));
  return raw;
}
}  // namespace

TEST(IoBadDepth, ColourPhotoUnderTheDepthNameIsRefused) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  fs::copy_file(p + "_color.png", p + "_depth.png", fs::copy_options::overwrite_existing);
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "first (B) channel is not zero", "colour picture");
}

TEST(IoBadDepth, JpegBytesUnderThePngNameAreRefused) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  std::vector<unsigned char> jpeg;
  // Even a JPEG of CAMERA-encoded depth is refused: its compression changes the bytes.
  ASSERT_TRUE(cv::imencode(".jpg", cameraEncoded(3, 60), jpeg));
  dtf::test::writeAllBytes(p + "_depth.png", std::string(jpeg.begin(), jpeg.end()));
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "JPEG");
}

TEST(IoBadDepth, ThreeChannelDepthBeyondAnyTableIsRefused) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  // B = 0 as the encoding wants, but G = 200: 51 m at every pixel.
  writePngAtomically(p + "_depth.png", cameraEncoded(200, 17));
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "beyond 20 m", "768 of 768");
}

TEST(IoBadDepth, RealCameraEncodingStillLoads) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d, DepthEncoding::ThreeChannel);
  // CAMERA25's background marker (32001) and saturation (65535) on most pixels do not count as
  // implausible readings.
  cv::Mat raw = cameraEncoded(3, 62);  // 830 mm
  raw(cv::Rect(0, 0, kW, kH / 2)).setTo(cv::Scalar(0, 32001 >> 8, 32001 & 0xff));
  raw(cv::Rect(0, kH / 2, kW / 2, kH / 4)).setTo(cv::Scalar(0, 255, 255));
  writePngAtomically(p + "_depth.png", raw);
  const RgbdFrame f = readNocsFrame(p);
  EXPECT_EQ(f.depthMm.at<uint16_t>(kH - 1, kW - 1), 830);
  EXPECT_EQ(f.depthMm.at<uint16_t>(0, 0), 0);  // the background marker is no reading, not 32 m
  EXPECT_EQ(f.saturatedDepthPixels, kW / 2 * (kH / 4));
}

TEST(IoBadDepth, FifoDepthIsRefusedWithoutBlocking) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  fs::remove(p + "_depth.png");
  ASSERT_EQ(::mkfifo((p + "_depth.png").c_str(), 0600), 0);
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "FIFO");
}

TEST(IoBadDepth, DepthLinkedToAnEndlessDeviceIsRefused) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  fs::remove(p + "_depth.png");
  fs::create_symlink("/dev/urandom", p + "_depth.png");
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "is a device");
  fs::remove(p + "_color.png");
  fs::create_symlink("/dev/zero", p + "_color.png");
  EXPECT_INPUT_ERROR(readImageFile(p + "_color.png"), p + "_color.png", "is a device");
}

TEST(IoBadDepth, DanglingLinkAndLinkLoopAreNamedAsLinks) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  fs::remove(p + "_depth.png");
  fs::create_symlink(d / "nowhere.png", p + "_depth.png");
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "symbolic link that cannot be followed");
  fs::remove(p + "_depth.png");
  fs::create_symlink(p + "_depth.png", p + "_depth.png");
  EXPECT_INPUT_ERROR(readNocsFrame(p), p + "_depth.png", "symbolic link that cannot be followed");
}

// Only a truly absent intrinsics.json lets the NOCS presets apply; anything else under that name
// is an error naming it (the preset camera would give wrong poses without a word).
TEST(IoBadDepth, UnreadableIntrinsicsIsAnErrorNotThePreset) {
  const fs::path d = freshTestDir();
  const std::string p = writeFrame(d);
  const fs::path k = d / "intrinsics.json";
  const auto replaceWith = [&](const std::function<void()>& make) {
    fs::remove_all(k);
    make();
  };
  replaceWith([&] { fs::create_directory(k); });
  EXPECT_INPUT_ERROR(readNocsFrame(p), k.string(), "is a folder");
  replaceWith([&] { fs::create_symlink(k, k); });
  EXPECT_INPUT_ERROR(readNocsFrame(p), k.string(), "symbolic link that cannot be followed");
  replaceWith([&] { fs::create_symlink(d / "gone.json", k); });
  EXPECT_INPUT_ERROR(readNocsFrame(p), k.string(), "symbolic link that cannot be followed");
  replaceWith([&] { fs::create_symlink("/dev/zero", k); });
  EXPECT_INPUT_ERROR(readNocsFrame(p), k.string(), "is a device");
  replaceWith([&] { ASSERT_EQ(::mkfifo(k.c_str(), 0600), 0); });
  EXPECT_INPUT_ERROR(readNocsFrame(p), k.string(), "FIFO");
  // The file itself found from a folder below, as the frames of a split find their camera.
  fs::create_directories(d / "below");
  EXPECT_EQ(findIntrinsicsFile(d / "below"), k);
}

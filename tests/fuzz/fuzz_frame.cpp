// libFuzzer target: the NOCS frame loader (readNocsFrame). A good frame (colour, 3-channel depth,
// mask, coord, meta.txt, gt.json, intrinsics.json) is written once; each input then replaces one
// of its files and the frame is read, so every cross-file check runs on otherwise valid data.
// Input: byte 0 picks the file, the rest is its content. Selectors 0..6 take the bytes raw (PNG
// decoding, truncation, text/JSON parsing); 7..9 instead build a well-formed PNG for colour,
// depth or mask whose size, bit depth, channel count and pixels come from the bytes -- random
// bytes almost never pass libpng's CRCs, and this reaches the size/type/id checks behind them.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/io/intrinsics_file.h"
#include "core/io/meta_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/io/nocs_frame_writer.h"
#include "fuzz_util.h"

namespace fs = std::filesystem;

namespace {
// At least the reader's minimum frame side (8), or every input stops at the size check (it did:
// 246 edges in 60 s until the good frame grew from 8x6).
constexpr int kW = 10, kH = 8;
const std::array<const char*, 7> kParts = {"_color.png", "_depth.png", "_mask.png", "_coord.png",
                                           "_meta.txt",  "_gt.json",   "intrinsics.json"};

struct GoodFrame {
  fs::path dir;
  std::string prefix;
  std::array<std::string, 7> bytes;  // the good content of each part
  fs::path partPath(size_t i) const { return i == 6 ? dir / kParts[i] : fs::path(prefix + kParts[i]); }
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

GoodFrame makeGoodFrame() {
  GoodFrame g;
  g.dir = dtf::fuzz::scratchDir() / "frame";
  fs::create_directories(g.dir);
  g.prefix = (g.dir / "0000").string();
  dtf::RgbdFrame f;
  f.colorBgr = cv::Mat(kH, kW, CV_8UC3, cv::Scalar(10, 200, 30));
  f.depthMm = cv::Mat(kH, kW, CV_16UC1, cv::Scalar(800));
  f.mask = cv::Mat(kH, kW, CV_8UC1, cv::Scalar(255));
  f.mask(cv::Rect(1, 1, 3, 3)).setTo(1);
  f.mask(cv::Rect(5, 2, 2, 2)).setTo(2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  f.coord = cv::Mat(kH, kW, CV_32FC3, cv::Scalar(nan, nan, nan));
  f.coord(cv::Rect(1, 1, 3, 3)).setTo(cv::Scalar(0.1, -0.2, 0.3));
  f.meta = {{1, dtf::Category::Mug, "mug_0007", ""}, {2, dtf::Category::Can, "can_0001", ""}};
  dtf::writeNocsFrame(g.prefix, f, dtf::DepthEncoding::ThreeChannel);
  dtf::writeIntrinsicsFile(g.dir / "intrinsics.json", {6, 6, 4, 3, kW, kH});
  std::ofstream(g.prefix + "_gt.json")
      << R"({"objects": [{"category": "mug", "R": [1,0,0,0,1,0,0,0,1], "t": [0.1,0,0.8], "size": [0.1,0.12,0.1],)"
      << R"( "handle_visible": true, "instance_id": 1, "model": "mug_0007"},)"
      << R"( {"category": "can", "R": [0,-1,0,1,0,0,0,0,1], "t": [-0.1,0,0.9], "size": [0.07,0.1,0.07], "instance_id": 2}]})";
  for (size_t i = 0; i < kParts.size(); ++i) g.bytes[i] = readAll(g.partPath(i));
  return g;
}

// A valid PNG whose shape and pixels the fuzzer controls.
std::vector<uint8_t> synthesizedPng(const uint8_t* data, size_t size) {
  if (size < 3) return {};
  const int w = 1 + data[0] % 16, h = 1 + data[1] % 12;
  const int depth = (data[2] & 1) ? CV_16U : CV_8U;
  const int channels = std::array<int, 4>{1, 3, 4, 2}[(data[2] >> 1) & 3];
  if (channels == 2) return {};  // PNG has no 2-channel form OpenCV writes
  cv::Mat img(h, w, CV_MAKETYPE(depth, channels), cv::Scalar::all(0));
  const size_t n = img.total() * img.elemSize();
  for (size_t i = 0; i < n && 3 + i < size; ++i) img.data[i] = data[3 + i];
  std::vector<uint8_t> png;
  cv::imencode(".png", img, png);
  return png;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const GoodFrame good = makeGoodFrame();
  if (size == 0) return 0;
  const size_t selector = data[0] % 10;
  const size_t part = selector < 7 ? selector : selector - 7;  // 7, 8, 9: colour, depth, mask
  if (selector < 7) {
    dtf::fuzz::writeBytes(good.partPath(part), data + 1, size - 1);
  } else {
    std::vector<uint8_t> png = synthesizedPng(data + 1, size - 1);
    if (png.empty()) return 0;
    dtf::fuzz::writeBytes(good.partPath(part), png.data(), png.size());
  }
  dtf::fuzz::expectReadOrError([&] { dtf::readNocsFrame(good.prefix); });
  dtf::FrameReadOptions imagesOnly;
  imagesOnly.annotations = dtf::FrameAnnotations::None;
  dtf::fuzz::expectReadOrError([&] { dtf::readNocsFrame(good.prefix, imagesOnly); });
  const std::string& restore = good.bytes[part];
  dtf::fuzz::writeBytes(good.partPath(part), reinterpret_cast<const uint8_t*>(restore.data()), restore.size());
  return 0;
}

// Corrupted copies of valid files (bytes flipped, cut, spliced; fixed seed) go through every
// reader: each must either read or throw InputError, never crash or throw anything else. A cheap,
// deterministic cousin of fuzzing that runs with the unit tests.
#include <gtest/gtest.h>

#include <random>

#include "core/common/error.h"
#include "core/io/gt_file.h"
#include "core/io/image_file.h"
#include "core/io/intrinsics_file.h"
#include "core/io/mesh_file.h"
#include "core/io/meta_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/io/nocs_frame_writer.h"
#include "core/io/point_cloud_file.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
std::string mutate(const std::string& good, std::mt19937& rng) {
  std::string s = good;
  std::uniform_int_distribution<int> kind(0, 3), byte(0, 255);
  auto pos = [&] { return std::uniform_int_distribution<size_t>(0, s.empty() ? 0 : s.size() - 1)(rng); };
  switch (kind(rng)) {
    case 0:  // flip a few bytes
      for (int i = 0; i < 1 + static_cast<int>(rng() % 8) && !s.empty(); ++i) s[pos()] = static_cast<char>(byte(rng));
      break;
    case 1:  // cut
      s.resize(pos());
      break;
    case 2: {  // duplicate a chunk somewhere else
      size_t a = pos(), n = std::min<size_t>(rng() % 64, s.size() - a);
      s.insert(pos(), s.substr(a, n));
      break;
    }
    default:  // overwrite a chunk with digits and spaces (hits text parsers' number paths)
      for (int i = 0; i < 16 && !s.empty(); ++i) s[pos()] = "0123456789 -.e\n"[rng() % 15];
  }
  return s;
}

// Runs `read` on `iterations` corruptions of `good` written to `file`; counts the InputErrors.
template <class Read>
int survive(const fs::path& file, const std::string& good, int iterations, unsigned seed, Read read) {
  std::mt19937 rng(seed);
  int refused = 0;
  for (int i = 0; i < iterations; ++i) {
    dtf::test::writeAllBytes(file, mutate(good, rng));
    try {
      read();
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << " iteration " << i << ": not an InputError: " << e.what();
    }
  }
  return refused;
}

// Writing a file costs milliseconds on a loaded machine: the default run keeps to ~100 per reader,
// the Long* suite (ctest label long) runs 30 times more.
void meshAndPointCloudReaders(int kIterations) {
  fs::path d = dtf::test::freshTestDir();
  TriangleMesh m;
  for (int i = 0; i < 20; ++i) m.vertices.emplace_back(i * 0.1f, (i % 3) * 0.2f, (i % 5) * 0.3f), m.colors.emplace_back(0.5f, 0.1f, 0.9f);
  for (int i = 0; i + 2 < 20; ++i) m.triangles.emplace_back(i, i + 1, i + 2);
  writeTriangleMesh(d / "good.ply", m);
  writeTriangleMesh(d / "good.obj", m);
  const std::string ply = dtf::test::readAllBytes(d / "good.ply"), obj = dtf::test::readAllBytes(d / "good.obj");
  int refused = survive(d / "m.ply", ply, kIterations, 1, [&] { readTriangleMesh(d / "m.ply"); });
  EXPECT_GT(refused, 0);
  survive(d / "m.obj", obj, kIterations, 2, [&] { readTriangleMesh(d / "m.obj"); });
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n";
  survive(d / "a.ply", ascii, kIterations, 9, [&] { readTriangleMesh(d / "a.ply"); });
  survive(d / "c.ply", ply, kIterations, 3, [&] { readPointCloudPly(d / "c.ply"); });
}

void textAndJsonReaders(int kIterations) {
  fs::path d = dtf::test::freshTestDir();
  const std::string meta = "1 6 mug_0007\n2 0 03797390 5c48d471200d2bf16e8a121e6886e18d\n3 1 bottle_0001\n";
  EXPECT_GT(survive(d / "x_meta.txt", meta, kIterations, 4, [&] { readMetaFile(d / "x_meta.txt"); }), 0);
  std::mt19937 rng(8);  // in memory, so many more
  for (int i = 0; i < 30 * kIterations; ++i) {
    try {
      parseMetaText(mutate(meta, rng), "x_meta.txt");
    } catch (const InputError&) {
    }
  }
  const std::string intr = R"({"fx": 591.0125, "fy": 590.16775, "cx": 322.525, "cy": 244.11084, "width": 640, "height": 480})";
  survive(d / "intrinsics.json", intr, kIterations, 5, [&] { readIntrinsicsFile(d / "intrinsics.json"); });
  const std::string gt = R"({"objects": [{"category": "mug", "R": [1,0,0,0,1,0,0,0,1], "t": [0.1,0,0.8],
      "size": [0.1,0.12,0.1], "handle_visible": true, "instance_id": 1, "model": "mug_0007", "params": {"r": 1}}]})";
  survive(d / "x_gt.json", gt, kIterations, 6, [&] { readGtFile(d / "x_gt.json"); });
}

void frameImages(int kIterations) {
  fs::path d = dtf::test::freshTestDir();
  RgbdFrame f;
  f.colorBgr = cv::Mat(24, 32, CV_8UC3, cv::Scalar(10, 200, 30));
  f.depthMm = cv::Mat(24, 32, CV_16UC1, cv::Scalar(800));
  f.mask = cv::Mat(24, 32, CV_8UC1, cv::Scalar(255));
  f.mask(cv::Rect(4, 4, 8, 8)).setTo(1);
  f.meta = {{1, Category::Can, "can_0001", ""}};
  writeIntrinsicsFile(d / "intrinsics.json", {30, 30, 16, 12, 32, 24});
  const std::string p = (d / "0000").string();
  for (const char* which : {"_color.png", "_depth.png", "_mask.png"}) {
    writeNocsFrame(p, f, DepthEncoding::ThreeChannel);
    const std::string good = dtf::test::readAllBytes(p + which);
    EXPECT_GT(survive(p + which, good, kIterations / 2, 7, [&] { readNocsFrame(p); }), 0) << which;
  }
}
}  // namespace

TEST(IoCorruptInput, MeshAndPointCloudReaders) { meshAndPointCloudReaders(100); }
TEST(IoCorruptInput, TextAndJsonReaders) { textAndJsonReaders(100); }
TEST(IoCorruptInput, FrameImages) { frameImages(100); }
TEST(LongIoCorruptInput, MeshAndPointCloudReaders) { meshAndPointCloudReaders(3000); }
TEST(LongIoCorruptInput, TextAndJsonReaders) { textAndJsonReaders(3000); }
TEST(LongIoCorruptInput, FrameImages) { frameImages(3000); }

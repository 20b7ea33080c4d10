// Paths a user's own data has: folders and files with spaces and non-ASCII (UTF-8) names. Every
// reader and writer takes std::filesystem::path and hands OpenCV / OpenMesh the narrow (UTF-8 on
// Linux) string, so such paths must round-trip, and errors must name them as given.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

#include "core/common/error.h"
#include "core/data/sdf_samples.h"
#include "core/io/intrinsics_file.h"
#include "core/io/mesh_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/io/nocs_frame_writer.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
// "my scans/Küche – 日本語 2023": spaces, Latin-1 range, a dash outside Latin-1, CJK.
fs::path awkwardFolder() {
  fs::path d = dtf::test::freshTestDir() / fs::u8path(u8"my scans/K\u00fcche \u2013 \u65e5\u672c\u8a9e 2023");
  fs::create_directories(d);
  return d;
}

double maxAbsDiff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }
}  // namespace

TEST(IoBadInputPaths, FrameWithSpacesAndNonAsciiNamesRoundTrips) {
  const fs::path d = awkwardFolder();
  RgbdFrame f;
  f.colorBgr = cv::Mat(12, 16, CV_8UC3, cv::Scalar(10, 200, 30));
  f.depthMm = cv::Mat(12, 16, CV_16UC1, cv::Scalar(812));
  f.mask = cv::Mat(12, 16, CV_8UC1, cv::Scalar(255));
  f.mask(cv::Rect(2, 3, 5, 4)).setTo(1);
  f.meta = {{1, Category::Mug, u8"mug_\u00e9t\u00e9", ""}};
  writeIntrinsicsFile(d / "intrinsics.json", {20, 20, 8, 6, 16, 12});
  const std::string prefix = (d / "0007").string();
  writeNocsFrame(prefix, f);

  const std::vector<std::string> listed = listNocsFrames(d);
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0], prefix);
  RgbdFrame back = readNocsFrame(prefix);
  EXPECT_EQ(maxAbsDiff(back.colorBgr, f.colorBgr), 0);
  EXPECT_EQ(maxAbsDiff(back.depthMm, f.depthMm), 0);
  EXPECT_EQ(maxAbsDiff(back.mask, f.mask), 0);
  ASSERT_EQ(back.meta.size(), 1u);
  EXPECT_EQ(back.meta[0].category, Category::Mug);
  EXPECT_EQ(back.intrinsicsSource.kind, IntrinsicsSource::Kind::File);
  EXPECT_EQ(back.intrinsicsSource.file, d / "intrinsics.json");
}

TEST(IoBadInputPaths, MissingFrameFileInNonAsciiFolderIsNamedAsGiven) {
  const fs::path d = awkwardFolder();
  const std::string prefix = (d / "0001").string();
  EXPECT_INPUT_ERROR(readNocsFrame(prefix), prefix + "_color.png");
}

TEST(IoBadInputPaths, MeshWriteReadWithSpacesAndNonAsciiNames) {
  const fs::path d = awkwardFolder();
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (const char* name : {u8"t\u00eate de cafeti\u00e8re.ply", u8"\u676f\u5b50 mesh.OBJ"}) {
    const fs::path file = d / fs::u8path(name);
    writeTriangleMesh(file, m);
    TriangleMesh back = readTriangleMesh(file);
    ASSERT_EQ(back.vertices.size(), 4u) << file;
    ASSERT_EQ(back.triangles.size(), 4u) << file;
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ((back.vertices[i] - m.vertices[i]).norm(), 0.0f) << file;
  }
  EXPECT_INPUT_ERROR(readTriangleMesh(d / fs::u8path(u8"n\u00e9ant.ply")), (d / fs::u8path(u8"n\u00e9ant.ply")).string());
}

TEST(IoBadInputPaths, SdfSamplesWithNonAsciiName) {
  const fs::path file = awkwardFolder() / fs::u8path(u8"\u00e9chantillons 1.sdf");
  SdfSamples s;
  s.points = {{0.1f, 0.2f, 0.3f}};
  s.sdf = {-0.05f};
  s.surfacePoints = {{0.5f, 0, 0}};
  s.surfaceNormals = {{1, 0, 0}};
  writeSdfSamples(file, s);
  SdfSamples back = readSdfSamples(file);
  ASSERT_EQ(back.points.size(), 1u);
  EXPECT_EQ(back.sdf[0], -0.05f);
  EXPECT_EQ(back.surfaceNormals[0], s.surfaceNormals[0]);
}

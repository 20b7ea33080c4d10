// The .sdf sample file round-trips and rejects bad files; the DeepSDF-style sampler gives true
// distances, points on the surface with outward normals, and the documented mix of scales.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/common/error.h"
#include "core/data/sdf_sampling.h"

namespace dtf {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("dtf_data_shapes_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeRaw(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

SdfSamples smallSamples() {
  SdfSamples s;
  for (int i = 0; i < 5; ++i) {
    s.points.emplace_back(0.1f * i, -0.2f * i, 0.3f);
    s.sdf.push_back(0.01f * i - 0.02f);
  }
  s.surfacePoints = {{0.5f, 0, 0}, {0, 0.5f, 0}};
  s.surfaceNormals = {{1, 0, 0}, {0, 1, 0}};
  return s;
}

TEST(DataShapesSdfFile, RoundTripAndLayout) {
  fs::path dir = tempDir("roundtrip");
  SdfSamples s = smallSamples();
  writeSdfSamples(dir / "a.sdf", s);
  const std::string bytes = fileBytes(dir / "a.sdf");
  EXPECT_EQ(bytes.size(), 16u + 5 * 16 + 2 * 24);
  EXPECT_EQ(bytes.substr(0, 8), "DTFSDF01");
  SdfSamples r = readSdfSamples(dir / "a.sdf");
  ASSERT_EQ(r.points.size(), 5u);
  ASSERT_EQ(r.surfacePoints.size(), 2u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(r.points[i], s.points[i]);
    EXPECT_EQ(r.sdf[i], s.sdf[i]);
  }
  EXPECT_EQ(r.surfaceNormals[1], s.surfaceNormals[1]);
  // Empty sets are valid.
  writeSdfSamples(dir / "empty.sdf", SdfSamples{});
  EXPECT_TRUE(readSdfSamples(dir / "empty.sdf").points.empty());
  fs::remove_all(dir);
}

TEST(DataShapesSdfFile, BadFilesThrowInputErrorNamingTheFile) {
  fs::path dir = tempDir("bad");
  writeSdfSamples(dir / "good.sdf", smallSamples());
  const std::string good = fileBytes(dir / "good.sdf");
  auto expectError = [&](const fs::path& file, const std::string& fragment) {
    try {
      readSdfSamples(file);
      ADD_FAILURE() << "no error for " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  writeRaw(dir / "truncated.sdf", good.substr(0, good.size() - 7));
  expectError(dir / "truncated.sdf", "truncated");
  writeRaw(dir / "header_only.sdf", good.substr(0, 12));
  expectError(dir / "header_only.sdf", "");
  std::string magic = good;
  magic[3] = 'X';
  writeRaw(dir / "magic.sdf", magic);
  expectError(dir / "magic.sdf", "magic");
  writeRaw(dir / "trailing.sdf", good + "xx");
  expectError(dir / "trailing.sdf", "unexpected bytes");
  expectError(dir / "missing.sdf", "cannot open");
  SdfSamples mismatched = smallSamples();
  mismatched.sdf.pop_back();
  EXPECT_THROW(writeSdfSamples(dir / "mismatch.sdf", mismatched), InputError);
  fs::remove_all(dir);
}

TEST(DataShapesSampling, TrueDistancesSurfacePointsAndScales) {
  ShapeInstance mug = generateShape(Category::Mug, 3, {64});
  SdfSampleOptions opt;
  opt.volumeSamples = 6000;
  opt.surfaceSamples = 1500;
  SdfSamples s = sampleSdf(mug, opt, 10);
  ASSERT_EQ(s.points.size(), 6000u);
  ASSERT_EQ(s.sdf.size(), 6000u);
  ASSERT_EQ(s.surfacePoints.size(), 1500u);
  ASSERT_EQ(s.surfaceNormals.size(), 1500u);
  std::vector<float> truth = evaluateSdf(mug, s.points);
  for (size_t i = 0; i < truth.size(); ++i) ASSERT_EQ(s.sdf[i], truth[i]);
  // Layout: 2820 coarse, 2820 fine, 360 uniform (6 %). The fine ones hug the surface closer.
  const int nUniform = 360, nCoarse = 2820;
  double coarse = 0, fine = 0;
  int negative = 0;
  for (int i = 0; i < nCoarse; ++i) coarse += std::abs(s.sdf[i]);
  for (int i = nCoarse; i < 2 * nCoarse; ++i) fine += std::abs(s.sdf[i]);
  for (float d : s.sdf) negative += d < 0;
  EXPECT_LT(fine / nCoarse, 0.5 * coarse / nCoarse);
  EXPECT_LT(fine / nCoarse, 0.012);
  EXPECT_GT(negative, 600);  // a real share of points inside the thin walls and handle
  for (int i = 6000 - nUniform; i < 6000; ++i) ASSERT_LE(s.points[i].cwiseAbs().maxCoeff(), opt.cubeHalfExtent);
  // Surface points lie on the analytic surface; normals are unit and point out.
  for (size_t i = 0; i < s.surfacePoints.size(); ++i) {
    ASSERT_LT(std::abs(mug.sdf(s.surfacePoints[i])), 2e-4f);
    ASSERT_NEAR(s.surfaceNormals[i].norm(), 1.0f, 1e-4f);
    const Eigen::Vector3f p = s.surfacePoints[i];
    EXPECT_GT(mug.sdf(p + 0.004f * s.surfaceNormals[i]), mug.sdf(p - 0.004f * s.surfaceNormals[i]));
  }
  SdfSamples again = sampleSdf(mug, opt, 10);
  EXPECT_EQ(again.points, s.points);
  EXPECT_EQ(again.surfaceNormals, s.surfaceNormals);
  EXPECT_NE(sampleSdf(mug, opt, 11).points, s.points);
}

}  // namespace
}  // namespace dtf

// Writing instance sets: the data set layout, index merging across splits, and byte-identical
// output for the same seed.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/io/mesh_file.h"

namespace dtf {
namespace {

namespace fs = std::filesystem;

std::string fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

InstanceSetOptions smallOptions(int threads) {
  InstanceSetOptions o;
  o.mesh.resolution = 32;
  o.samples.volumeSamples = 500;
  o.samples.surfaceSamples = 100;
  o.threads = threads;
  return o;
}

TEST(DataShapesInstanceSet, WritesLayoutMergesSplitsAndIsDeterministic) {
  const fs::path root = fs::temp_directory_path() / ("dtf_data_shapes_set_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path a = root / "a", b = root / "b";
  InstanceCounts counts = InstanceCounts::same(1);
  counts.perCategory[categoryIndex(Category::Mug)] = 2;
  int calls = 0, lastDone = 0;
  auto ids = writeInstanceSet(a, Split::Train, counts, 99, smallOptions(2), [&](int done, int total, const std::string&) {
    ++calls;
    lastDone = done;
    EXPECT_EQ(total, 7);
  });
  EXPECT_EQ(ids.size(), 7u);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(lastDone, 7);
  writeInstanceSet(a, Split::Test, InstanceCounts::same(1), 99, smallOptions(2));
  // One thread, other folder, splits written in the other order: same bytes.
  writeInstanceSet(b, Split::Test, InstanceCounts::same(1), 99, smallOptions(1));
  writeInstanceSet(b, Split::Train, counts, 99, smallOptions(1));
  for (const char* rel : {"instances/index.json", "instances/train/mug_0001.ply", "instances/train/mug_0001.sdf",
                          "instances/test/laptop_8000.ply", "instances/test/camera_8000.sdf"}) {
    ASSERT_TRUE(fs::exists(a / rel)) << rel;
    EXPECT_EQ(fileBytes(a / rel), fileBytes(b / rel)) << rel;
  }
  std::vector<InstanceRecord> index = readInstanceIndex(a);
  ASSERT_EQ(index.size(), 13u);
  EXPECT_EQ(index.front().split, Split::Train);
  EXPECT_EQ(index.back().split, Split::Test);
  for (const auto& r : index) {
    EXPECT_TRUE(fs::exists(r.meshFile)) << r.meshFile;
    EXPECT_NEAR(r.metricSize.norm(), r.metricScale, 1e-6);  // float box, double norm
  }
  // The files are what the generator makes: the mesh reads back, the samples match.
  const InstanceRecord& mug = *std::find_if(index.begin(), index.end(), [](auto& r) { return r.name == "mug_0001"; });
  TriangleMesh mesh = readTriangleMesh(mug.meshFile);
  ShapeInstance regenerated = generateShape(Category::Mug, mug.params, {32});
  EXPECT_EQ(mesh.triangles.size(), regenerated.mesh.triangles.size());
  EXPECT_EQ(readSdfSamples(mug.samplesFile).points.size(), 500u);
  // Rewriting one split keeps the other's entries.
  writeInstanceSet(a, Split::Test, InstanceCounts::same(0), 99, smallOptions(2));
  EXPECT_EQ(readInstanceIndex(a).size(), 7u);
  // A broken index is an InputError naming it.
  std::ofstream(a / "instances/index.json") << "{\"instances\": [{\"name\": 3}]}";
  EXPECT_THROW(readInstanceIndex(a), InputError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace dtf

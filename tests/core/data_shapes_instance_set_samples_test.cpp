// Instance sets without SDF samples (what `dtf synth` writes for scenes unless asked for them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "core/data/instance_set.h"

namespace dtf {
namespace {

namespace fs = std::filesystem;

TEST(DataShapesInstanceSet, WithoutSamplesWritesMeshesAndRemovesStaleSamples) {
  const fs::path root = fs::temp_directory_path() / ("dtf_data_shapes_no_sdf_" + std::to_string(::getpid()));
  fs::remove_all(root);
  InstanceSetOptions o;
  o.mesh.resolution = 32;
  o.samples.volumeSamples = 500;
  o.samples.surfaceSamples = 100;
  writeInstanceSet(root, Split::Test, InstanceCounts::same(1), 5, o);
  const fs::path samples = root / "instances" / "test" / "mug_8000.sdf";
  ASSERT_TRUE(fs::exists(samples));
  // Another instance seed, same names: the earlier samples are another shape's and must go.
  o.sdfSamples = false;
  writeInstanceSet(root, Split::Test, InstanceCounts::same(1), 6, o);
  EXPECT_FALSE(fs::exists(samples));
  EXPECT_TRUE(fs::exists(root / "instances" / "test" / "mug_8000.ply"));
  for (const auto& r : readInstanceIndex(root)) {
    EXPECT_TRUE(fs::exists(r.meshFile)) << r.meshFile;
    EXPECT_FALSE(fs::exists(r.samplesFile)) << r.samplesFile;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace dtf

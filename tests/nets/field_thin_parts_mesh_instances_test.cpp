// The thin-parts report compares against the generator's analytic truth, which instances made from
// mesh files (NOCS models, scans) do not have: it skips them instead of building a shape from
// missing parameters.
#include <gtest/gtest.h>

#include <unistd.h>

#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/data/shape_instance.h"
#include "nets/field/thin_parts.h"

namespace dtf {
namespace {

namespace fs = std::filesystem;

PreparedInstance meshInstance(const std::string& name) {
  ShapeMeshOptions mesh;
  mesh.resolution = 32;
  const ShapeInstance can = generateShape(Category::Can, 3, mesh);
  SdfSampleOptions samples;
  samples.volumeSamples = 100;
  samples.surfaceSamples = 20;
  PreparedInstance p;
  p.name = name;
  p.category = Category::Can;
  p.canonicalMesh = can.mesh;
  p.samples = sampleSdf(can, samples, 1);
  p.metricSize = can.metricSize;
  p.metricScale = can.metricScale;
  return p;
}

TEST(FieldThinPartsMeshInstances, AreSkipped) {
  const fs::path root = fs::temp_directory_path() / ("dtf_thin_parts_mesh_" + std::to_string(::getpid()));
  fs::remove_all(root);
  writeMeshInstance(root / "only_meshes", Split::Test, meshInstance("can_scan"));
  try {
    nets::loadThinPartsInstances(root / "only_meshes", "test");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no procedural instance"), std::string::npos) << e.what();
  }

  InstanceSetOptions options;
  options.mesh.resolution = 32;
  options.samples.volumeSamples = 100;
  options.samples.surfaceSamples = 20;
  InstanceCounts counts;
  counts.perCategory[categoryIndex(Category::Mug)] = 1;
  writeInstanceSet(root / "mixed", Split::Test, counts, 1, options);
  writeMeshInstance(root / "mixed", Split::Test, meshInstance("can_scan"));
  const auto instances = nets::loadThinPartsInstances(root / "mixed", "test");
  ASSERT_EQ(instances.size(), 1u);
  EXPECT_EQ(instances[0].name, "mug_8000");
  EXPECT_FALSE(instances[0].params.empty());
  fs::remove_all(root);
}

}  // namespace
}  // namespace dtf

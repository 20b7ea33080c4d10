// The fixed, disjoint sets of object instances of the train, val and test splits (unseen
// instances at test time, as in CAMERA25), and writing them to disk in the data set layout of
// docs/ARCHITECTURE.md:
//   DIR/instances/index.json            every instance: name, category, split, params, metric size
//   DIR/instances/<split>/<name>.ply    canonical mesh (diagonal 1), binary PLY
//   DIR/instances/<split>/<name>.sdf    SDF samples (core/data/sdf_samples.h)
// Instance k of a category in a split has the global number offset(split) + k (train 0-5999,
// val 6000-7999, test 8000-9999), its name is "<category>_<NNNN>" with that number, and its shape
// seed is hashSeeds(setSeed, category id, number): different numbers, so the splits are disjoint
// by construction, and a larger count only appends instances. Instances of the wide families
// (core/data/shape_families.h) are named "<category>_w<NNNN>" (same numbers), so that no name
// means two shapes, and their seed is hashSeeds(setSeed, category id, number, kWideFamiliesTag).
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/prepared_instance.h"
#include "core/data/sdf_sampling.h"
#include "core/data/shape_families.h"
#include "core/data/shape_instance.h"

namespace dtf {

enum class Split { Train, Val, Test };
const std::string& splitName(Split split);                     // "train", "val", "test"
std::optional<Split> splitFromName(const std::string& name);
int splitFirstNumber(Split split);                            // 0, 6000, 8000
int splitCapacity(Split split);                               // 6000, 2000, 2000

// Instances per category, indexed by categoryIndex (bottle first).
struct InstanceCounts {
  std::array<int, kNumCategories> perCategory{};
  static InstanceCounts same(int n) {
    InstanceCounts c;
    c.perCategory.fill(n);
    return c;
  }
};

struct InstanceId {
  Category category;
  Split split;
  int number;        // global number (see above)
  std::string name;  // "<category>_<NNNN>" ("<category>_w<NNNN>" for the wide families)
  uint64_t seed;     // shape seed
  ShapeFamilies families = ShapeFamilies::Classic;
};

constexpr uint64_t kWideFamiliesTag = 0x71de5ba9ULL;

// The instances of a split, category by category in NOCS id order. Throws InputError when a count
// is negative or above the split's capacity.
std::vector<InstanceId> listInstances(Split split, const InstanceCounts& counts, uint64_t setSeed,
                                      ShapeFamilies families = ShapeFamilies::Classic);
// The instance itself (name filled in).
ShapeInstance generateInstance(const InstanceId& id, const ShapeMeshOptions& mesh = {});

struct InstanceSetOptions {
  SdfSampleOptions samples;
  ShapeMeshOptions mesh;
  int threads = 2;  // instances generated in parallel; the output does not depend on it
  // The .sdf files (what the field trainer and code fits read); off, an instance is its mesh and
  // its index entry only, and a .sdf left from an earlier run under its name is removed, as it
  // may be another shape's.
  bool sdfSamples = true;
  ShapeFamilies families = ShapeFamilies::Classic;  // which instances (listInstances)
};

// Called after each instance is written (from worker threads, one call at a time).
using InstanceProgress = std::function<void(int done, int total, const std::string& name)>;

// Writes every instance of the split (mesh and, unless options.sdfSamples is off, samples; the
// sample seed is derived from the shape seed) and merges them into DIR/instances/index.json, replacing that split's entries and
// keeping the others. Byte-identical output for the same arguments. Returns the instances.
std::vector<InstanceId> writeInstanceSet(const std::filesystem::path& dir, Split split, const InstanceCounts& counts,
                                         uint64_t setSeed, const InstanceSetOptions& options = {},
                                         const InstanceProgress& progress = {});

// One entry of index.json, as the field trainer and the scene writer read it.
struct InstanceRecord {
  std::string name;
  Category category;
  Split split;
  uint64_t seed;
  ShapeParams params;                 // empty for a mesh instance (source "mesh")
  ShapeFamilies families = ShapeFamilies::Classic;  // whose parameter table `params` follows
  std::string source = "procedural";  // "procedural" (made from params) or "mesh" (writeMeshInstance)
  Eigen::Vector3d metricSize;
  double metricScale;
  std::filesystem::path meshFile;     // absolute (dir / instances / split / name.ply)
  std::filesystem::path samplesFile;  // likewise .sdf
};

// Writes DIR/instances/<split>/<name>.ply and .sdf, and merges the record into index.json
// (replacing an entry of the same name; source "mesh", no params, seed 0). Thread-safe within a
// process: the index.json merge runs under a process-wide lock. Throws InputError naming the file when a write fails, or
// naming the instance when its name is not a plain file name or its samples are empty.
void writeMeshInstance(const std::filesystem::path& dir, Split split, const PreparedInstance& instance);

// Reads DIR/instances/index.json. Throws InputError naming the file (and entry) when it is
// missing or malformed. An entry without "source" is procedural and must have every parameter of
// its families' table ("families": "wide", or classic when absent);
// one with "source": "mesh" has none (params empty).
std::vector<InstanceRecord> readInstanceIndex(const std::filesystem::path& dir);

}  // namespace dtf

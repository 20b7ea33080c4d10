// The shapes the field trains on (and is evaluated on): an instance's name, its category and its
// SDF samples, read from a data set's instances/<split>/<name>.sdf files (ARCHITECTURE.md layout).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/sdf_samples.h"

namespace dtf {

struct FieldShape {
  std::string name;
  Category category = Category::Distractor;
  SdfSamples samples;
};

// Every instances/<split>/*.sdf under dataDir, sorted by name; the category is the one
// instances/index.json gives (instancesCategories), else the name's prefix (`mug_0007`). Throws
// InputError when the folder is missing or empty, an instance's category is unknown, or a file is
// unreadable. maxPerCategory > 0 keeps only the first N per category.
std::vector<FieldShape> loadFieldShapes(const std::filesystem::path& dataDir, const std::string& split,
                                        int maxPerCategory = 0);

// The category of an instance name `<category>_<anything>` (`mug_0007`, `bottle_red_stanford_norm`);
// throws InputError naming `where` otherwise.
Category categoryOfInstanceName(const std::string& name, const std::string& where);

// Instance name -> category from dataDir/instances/index.json; empty when there is no index.
// Instances made from meshes keep their source's name (a ShapeNet model id in CAMERA25), which
// need not say the category, so readers ask the index first.
std::map<std::string, Category> instancesCategories(const std::filesystem::path& dataDir);

}  // namespace dtf

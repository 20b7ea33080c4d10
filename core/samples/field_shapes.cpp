#include "core/samples/field_shapes.h"

#include <algorithm>
#include <map>

#include "core/common/error.h"
#include "core/data/instance_set.h"

namespace dtf {

Category categoryOfInstanceName(const std::string& name, const std::string& where) {
  size_t underscore = name.find('_');
  auto c = underscore == std::string::npos ? std::nullopt : categoryFromName(name.substr(0, underscore));
  if (!c || *c == Category::Distractor)
    throw InputError(where, "instance name '" + name + "' does not start with a category (bottle_0001, ...)");
  return *c;
}

std::map<std::string, Category> instancesCategories(const std::filesystem::path& dataDir) {
  std::map<std::string, Category> out;
  if (!std::filesystem::exists(dataDir / "instances" / "index.json")) return out;
  for (const InstanceRecord& r : readInstanceIndex(dataDir)) out[r.name] = r.category;
  return out;
}

std::vector<FieldShape> loadFieldShapes(const std::filesystem::path& dataDir, const std::string& split,
                                        int maxPerCategory) {
  namespace fs = std::filesystem;
  fs::path folder = dataDir / "instances" / split;
  if (!fs::is_directory(folder)) throw InputError(folder.string(), "no such folder (expected DIR/instances/<split>)");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".sdf") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder.string(), "no .sdf files");
  const std::map<std::string, Category> indexed = instancesCategories(dataDir);
  std::vector<FieldShape> shapes;
  std::map<Category, int> counts;
  for (const auto& file : files) {
    std::string name = file.stem().string();
    const auto known = indexed.find(name);
    Category c = known != indexed.end() ? known->second : categoryOfInstanceName(name, file.string());
    if (maxPerCategory > 0 && counts[c] >= maxPerCategory) continue;
    ++counts[c];
    shapes.push_back({name, c, readSdfSamples(file)});
    if (shapes.back().samples.points.empty()) throw InputError(file.string(), "no volume samples");
  }
  return shapes;
}

}  // namespace dtf

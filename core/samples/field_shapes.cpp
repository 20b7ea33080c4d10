#include "core/samples/field_shapes.h"

#include <algorithm>
#include <map>

#include "core/common/error.h"

namespace dtf {

Category categoryOfInstanceName(const std::string& name, const std::string& where) {
  size_t underscore = name.rfind('_');
  auto c = underscore == std::string::npos ? std::nullopt : categoryFromName(name.substr(0, underscore));
  if (!c || *c == Category::Distractor)
    throw InputError(where, "instance name '" + name + "' does not start with a category (bottle_0001, ...)");
  return *c;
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
  std::vector<FieldShape> shapes;
  std::map<Category, int> counts;
  for (const auto& file : files) {
    std::string name = file.stem().string();
    Category c = categoryOfInstanceName(name, file.string());
    if (maxPerCategory > 0 && counts[c] >= maxPerCategory) continue;
    ++counts[c];
    shapes.push_back({name, c, readSdfSamples(file)});
    if (shapes.back().samples.points.empty()) throw InputError(file.string(), "no volume samples");
  }
  return shapes;
}

}  // namespace dtf

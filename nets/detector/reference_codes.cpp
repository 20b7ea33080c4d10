#include "nets/detector/reference_codes.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/samples/field_shapes.h"
#include "nets/field/code_inference.h"
#include "nets/field/model_io.h"

namespace dtf::nets {

FieldCodeTable referenceCodesForSplit(const std::filesystem::path& fieldDir, const std::filesystem::path& dataDir,
                                      const std::string& split, torch::Device device,
                                      const std::filesystem::path& cacheFile, std::ostream* log) {
  FieldCodeTable table = readFieldCodeTable(fieldDir);
  if (!cacheFile.empty() && std::filesystem::exists(cacheFile)) {
    std::ifstream in(cacheFile);
    nlohmann::json j;
    try {
      in >> j;
      for (const auto& [name, v] : j.at("codes").items())
        if (!table.find(name)) table.codes[name] = v.get<std::vector<float>>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(cacheFile.string(), std::string("not a code cache: ") + e.what());
    }
  }
  const auto instanceDir = dataDir / "instances" / split;
  if (!std::filesystem::is_directory(instanceDir)) return table;
  std::vector<std::filesystem::path> missing;
  for (const auto& entry : std::filesystem::directory_iterator(instanceDir))
    if (entry.path().extension() == ".sdf" && !table.find(entry.path().stem().string())) missing.push_back(entry.path());
  std::sort(missing.begin(), missing.end());
  if (missing.empty()) return table;

  FieldModel model = loadFieldModel(fieldDir, device);
  nlohmann::json cache = {{"codes", nlohmann::json::object()}};
  for (const auto& [name, v] : table.codes)
    if (model.instanceIndex(name) < 0) cache["codes"][name] = v;
  const std::map<std::string, Category> indexed = instancesCategories(dataDir);
  for (size_t i = 0; i < missing.size(); ++i) {
    const std::string name = missing[i].stem().string();
    const auto known = indexed.find(name);
    const Category category =
        known != indexed.end() ? known->second : categoryOfInstanceName(name, missing[i].string());
    CodeFitResult fit = fitCode(model, category, FitTarget::DeformationCode,
                                fitDataFromSdfSamples(readSdfSamples(missing[i])), device);
    table.codes[name] = fit.code.deformCode;
    cache["codes"][name] = fit.code.deformCode;
    if (log)
      *log << "  fitted v for " << name << " (" << i + 1 << "/" << missing.size() << ", loss " << fit.finalLoss << ", "
           << fit.milliseconds << " ms)\n";
  }
  if (!cacheFile.empty()) writeBytesAtomically(cacheFile, cache.dump() + "\n");
  return table;
}

}  // namespace dtf::nets

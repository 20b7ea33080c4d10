#include "core/nets/detector_config.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/json_file.h"

namespace dtf::nets {
namespace {

// One table of (name, reader, writer) so that parsing and writing can never disagree.
struct Field {
  std::function<void(const nlohmann::json&, DetectorConfig&, const std::string&)> read;
  std::function<nlohmann::json(const DetectorConfig&)> write;
};

template <typename T>
Field field(T DetectorConfig::*member, double lo, double hi) {
  return {[member, lo, hi](const nlohmann::json& v, DetectorConfig& c, const std::string& where) {
            if (!v.is_number()) throw InputError(where, "must be a number");
            if constexpr (std::is_integral_v<T>) {
              if (!v.is_number_integer()) throw InputError(where, "must be an integer");
            }
            double x = v.get<double>();
            if (x < lo || x > hi)
              throw InputError(where, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                          v.dump());
            c.*member = v.get<T>();
          },
          [member](const DetectorConfig& c) { return nlohmann::json(c.*member); }};
}

// An integer that must be one of `allowed`.
Field oneOf(int DetectorConfig::*member, std::vector<int> allowed) {
  return {[member, allowed](const nlohmann::json& v, DetectorConfig& c, const std::string& where) {
            if (v.is_number_integer() && std::find(allowed.begin(), allowed.end(), v.get<int>()) != allowed.end()) {
              c.*member = v.get<int>();
              return;
            }
            std::string list;
            for (int x : allowed) list += (list.empty() ? "" : " or ") + std::to_string(x);
            throw InputError(where, "must be " + list + ", got " + v.dump());
          },
          [member](const DetectorConfig& c) { return nlohmann::json(c.*member); }};
}

Field flag(bool DetectorConfig::*member) {
  return {[member](const nlohmann::json& v, DetectorConfig& c, const std::string& where) {
            if (!v.is_boolean()) throw InputError(where, "must be true or false, got " + v.dump());
            c.*member = v.get<bool>();
          },
          [member](const DetectorConfig& c) { return nlohmann::json(c.*member); }};
}

// An object {"bottle": m, ..., "mug": m} (absent categories stay 0), or one number for all.
Field perCategoryMetres(std::array<double, 6> DetectorConfig::*member) {
  return {[member](const nlohmann::json& v, DetectorConfig& c, const std::string& where) {
            auto check = [&](const nlohmann::json& x, const std::string& at) {
              if (!x.is_number() || x.get<double>() < 0 || x.get<double>() > 10)
                throw InputError(at, "must be a distance in metres in [0, 10], got " + x.dump());
              return x.get<double>();
            };
            if (v.is_number()) {
              (c.*member).fill(check(v, where));
              return;
            }
            if (!v.is_object()) throw InputError(where, "must be a number or an object keyed by category");
            (c.*member).fill(0);
            for (const auto& [name, x] : v.items()) {
              const auto cat = categoryFromName(name);
              if (!cat || *cat == Category::Distractor)
                throw InputError(where, "unknown category '" + name + "' (bottle, bowl, camera, can, laptop, mug)");
              (c.*member)[static_cast<size_t>(categoryIndex(*cat))] = check(x, where + " '" + name + "'");
            }
          },
          [member](const DetectorConfig& c) {
            nlohmann::json j = nlohmann::json::object();
            for (int i = 0; i < 6; ++i) j[categoryName(kCategories[i])] = (c.*member)[static_cast<size_t>(i)];
            return j;
          }};
}

const std::map<std::string, Field>& fields() {
  static const std::map<std::string, Field> table = {
      {"inputWidth", field(&DetectorConfig::inputWidth, 32, 4096)},
      {"inputHeight", field(&DetectorConfig::inputHeight, 32, 4096)},
      {"baseWidth", field(&DetectorConfig::baseWidth, 2, 256)},
      {"decoderWidth", field(&DetectorConfig::decoderWidth, 0, 1024)},
      {"decoderFusionKernel", oneOf(&DetectorConfig::decoderFusionKernel, {1, 3})},
      {"separableHeads", flag(&DetectorConfig::separableHeads)},
      {"encoderStages", field(&DetectorConfig::encoderStages, 3, 4)},
      {"codeSize", field(&DetectorConfig::codeSize, 1, 1024)},
      {"depthMeanM", field(&DetectorConfig::depthMeanM, 0.0, 100.0)},
      {"depthStdM", field(&DetectorConfig::depthStdM, 1e-3, 100.0)},
      {"weightCode", field(&DetectorConfig::weightCode, 0.0, 1e6)},
      {"weightSeg", field(&DetectorConfig::weightSeg, 0.0, 1e6)},
      {"weightHeatmap", field(&DetectorConfig::weightHeatmap, 0.0, 1e6)},
      {"gaussianMinOverlap", field(&DetectorConfig::gaussianMinOverlap, 0.05, 0.99)},
      {"steps", field(&DetectorConfig::steps, 1, 1e8)},
      {"batchSize", field(&DetectorConfig::batchSize, 1, 4096)},
      {"learningRate", field(&DetectorConfig::learningRate, 0.0, 10.0)},
      {"learningRateFinalFactor", field(&DetectorConfig::learningRateFinalFactor, 0.0, 1.0)},
      {"colorJitter", field(&DetectorConfig::colorJitter, 0.0, 1.0)},
      {"seed", field(&DetectorConfig::seed, 0, 2147483647.0)},
      {"logEvery", field(&DetectorConfig::logEvery, 1, 1e8)},
      {"checkpointEvery", field(&DetectorConfig::checkpointEvery, 1, 1e8)},
      {"topK", field(&DetectorConfig::topK, 1, 10000)},
      {"scoreThreshold", field(&DetectorConfig::scoreThreshold, 0.0, 1.0)},
      {"weakScoreThreshold", field(&DetectorConfig::weakScoreThreshold, 0.0, 1.0)},
      {"minDistancePx", field(&DetectorConfig::minDistancePx, 0.0, 1e4)},
      {"minDistanceM", perCategoryMetres(&DetectorConfig::minDistanceM)},
      {"maskThreshold", field(&DetectorConfig::maskThreshold, 0.0, 1.0)},
  };
  return table;
}

}  // namespace

DetectorConfig detectorConfigFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "the detector config must be a JSON object");
  DetectorConfig c;
  for (const auto& [key, value] : j.items()) {
    if (!key.empty() && key[0] == '_') continue;  // "_comment" and friends
    auto it = fields().find(key);
    if (it == fields().end()) throw InputError(where, "unknown field '" + key + "'");
    it->second.read(value, c, where + " field '" + key + "'");
  }
  // Every stride-2 stage must halve the map exactly: sizes must divide by 2^encoderStages.
  const int divisor = 1 << c.encoderStages;
  if (c.inputWidth % divisor != 0 || c.inputHeight % divisor != 0)
    throw InputError(where, "inputWidth and inputHeight must be multiples of " + std::to_string(divisor) + " (2^" +
                                std::to_string(c.encoderStages) + " for " + std::to_string(c.encoderStages) +
                                " encoder stages)");
  c.decoderWidth = c.resolvedDecoderWidth();  // written back explicitly
  return c;
}

nlohmann::json detectorConfigToJson(const DetectorConfig& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, f] : fields()) j[key] = f.write(c);
  return j;
}

DetectorConfig readDetectorConfig(const std::filesystem::path& file) {
  const nlohmann::json j = readJsonFile(file);
  return detectorConfigFromJson(j, file.string());
}

void writeDetectorConfig(const std::filesystem::path& file, const DetectorConfig& c) {
  writeBytesAtomically(file, detectorConfigToJson(c).dump(2) + "\n");
}

}  // namespace dtf::nets

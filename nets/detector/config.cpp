#include "nets/detector/config.h"

#include <algorithm>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/training/config_fields.h"

namespace dtf::nets {
namespace {

using Fields = ConfigFields<DetectorConfig>;

// An integer that must be one of `allowed`.
void oneOf(Fields& f, const std::string& key, int DetectorConfig::*member, std::vector<int> allowed) {
  f.custom(
      key,
      [member, allowed, key](const nlohmann::json& v, DetectorConfig& c, const std::string& where) {
        if (v.is_number_integer() && std::find(allowed.begin(), allowed.end(), v.get<int>()) != allowed.end()) {
          c.*member = v.get<int>();
          return;
        }
        std::string list;
        for (int x : allowed) list += (list.empty() ? "" : " or ") + std::to_string(x);
        throw InputError(where, "field '" + key + "' must be " + list + ", got " + v.dump());
      },
      [member](const DetectorConfig& c) { return nlohmann::json(c.*member); });
}

// An object {"bottle": m, ..., "mug": m} (absent categories stay 0), or one number for all.
void perCategoryMetres(Fields& f, const std::string& key, std::array<double, 6> DetectorConfig::*member) {
  f.custom(
      key,
      [member, key](const nlohmann::json& v, DetectorConfig& c, const std::string& where) {
        auto check = [&](const nlohmann::json& x, const std::string& at) {
          if (!x.is_number() || x.get<double>() < 0 || x.get<double>() > 10)
            throw InputError(where, at + " must be a distance in metres in [0, 10], got " + x.dump());
          return x.get<double>();
        };
        const std::string name = "field '" + key + "'";
        if (v.is_number()) {
          (c.*member).fill(check(v, name));
          return;
        }
        if (!v.is_object()) throw InputError(where, name + " must be a number or an object keyed by category");
        (c.*member).fill(0);
        for (const auto& [category, x] : v.items()) {
          const auto cat = categoryFromName(category);
          if (!cat || *cat == Category::Distractor)
            throw InputError(where,
                             name + ": unknown category '" + category + "' (bottle, bowl, camera, can, laptop, mug)");
          (c.*member)[static_cast<size_t>(categoryIndex(*cat))] = check(x, name + " '" + category + "'");
        }
      },
      [member](const DetectorConfig& c) {
        nlohmann::json j = nlohmann::json::object();
        for (int i = 0; i < 6; ++i) j[categoryName(kCategories[i])] = (c.*member)[static_cast<size_t>(i)];
        return j;
      });
}

const Fields& fields() {
  static const Fields table = [] {
    using C = DetectorConfig;
    Fields f;
    f.field("inputWidth", &C::inputWidth, 32, 4096)
        .field("inputHeight", &C::inputHeight, 32, 4096)
        .field("baseWidth", &C::baseWidth, 2, 256)
        .field("decoderWidth", &C::decoderWidth, 0, 1024)
        .field("separableHeads", &C::separableHeads)
        .field("encoderStages", &C::encoderStages, 3, 4)
        .field("codeSize", &C::codeSize, 1, 1024)
        .field("depthMeanM", &C::depthMeanM, 0.0, 100.0)
        .field("depthStdM", &C::depthStdM, 1e-3, 100.0)
        .field("weightCode", &C::weightCode, 0.0, 1e6)
        .field("weightSeg", &C::weightSeg, 0.0, 1e6)
        .field("weightHeatmap", &C::weightHeatmap, 0.0, 1e6)
        .field("gaussianMinOverlap", &C::gaussianMinOverlap, 0.05, 0.99)
        .field("steps", &C::steps, 1, 1e8)
        .field("batchSize", &C::batchSize, 1, 4096)
        .field("learningRate", &C::learningRate, 0.0, 10.0)
        .field("learningRateFinalFactor", &C::learningRateFinalFactor, 0.0, 1.0)
        .field("colorJitter", &C::colorJitter, 0.0, 1.0)
        .field("contrastJitter", &C::contrastJitter, 0.0, 1.0)
        .field("saturationJitter", &C::saturationJitter, 0.0, 1.0)
        .field("greyProbability", &C::greyProbability, 0.0, 1.0)
        .field("colorDropoutProbability", &C::colorDropoutProbability, 0.0, 1.0)
        .field("colorNoiseSigma", &C::colorNoiseSigma, 0.0, 0.5)
        .field("seed", &C::seed, 0, 2147483647.0)
        .field("logEvery", &C::logEvery, 1, 1e8)
        .field("checkpointEvery", &C::checkpointEvery, 1, 1e8)
        .field("topK", &C::topK, 1, 10000)
        .field("scoreThreshold", &C::scoreThreshold, 0.0, 1.0)
        .field("weakScoreThreshold", &C::weakScoreThreshold, 0.0, 1.0)
        .field("minDistancePx", &C::minDistancePx, 0.0, 1e4)
        .field("maskThreshold", &C::maskThreshold, 0.0, 1.0)
        .check([](const C& c, const std::string& where) {
          // Every stride-2 stage must halve the map exactly: sizes must divide by 2^encoderStages.
          const int divisor = 1 << c.encoderStages;
          if (c.inputWidth % divisor != 0 || c.inputHeight % divisor != 0)
            throw InputError(where, "inputWidth and inputHeight must be multiples of " + std::to_string(divisor) +
                                        " (2^" + std::to_string(c.encoderStages) + " for " +
                                        std::to_string(c.encoderStages) + " encoder stages)");
        });
    oneOf(f, "decoderFusionKernel", &C::decoderFusionKernel, {1, 3});
    perCategoryMetres(f, "minDistanceM", &C::minDistanceM);
    return f;
  }();
  return table;
}

}  // namespace

DetectorConfig detectorConfigFromJson(const nlohmann::json& j, const std::string& where) {
  DetectorConfig c = fields().read(j, where);
  c.decoderWidth = c.resolvedDecoderWidth();  // written back explicitly
  return c;
}

nlohmann::json detectorConfigToJson(const DetectorConfig& c) { return fields().write(c); }

DetectorConfig readDetectorConfig(const std::filesystem::path& file) {
  const nlohmann::json j = readJsonFile(file);
  return detectorConfigFromJson(j, file.string());
}

void writeDetectorConfig(const std::filesystem::path& file, const DetectorConfig& c) {
  writeBytesAtomically(file, detectorConfigToJson(c).dump(2) + "\n");
}

}  // namespace dtf::nets

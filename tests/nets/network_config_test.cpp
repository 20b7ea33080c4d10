// The four network configs (detector, field, pose, point classifier) read JSON in one strict style
// (core/training/config_fields.h): absent keys keep their defaults, a wrong type, an out-of-range
// value or an unknown key is refused naming the file, the section and the key, notes ("comment",
// "_...") are skipped in all four, and every shipped config and model folder still loads and
// writes back what it holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "nets/classifier/config.h"
#include "nets/detector/config.h"
#include "nets/field/config.h"
#include "nets/pose/config.h"

namespace dtf::nets {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path asset(const std::string& relative) { return fs::path(DTF_SOURCE_DIR) / "assets" / relative; }

// The InputError's message, or "" when `read` accepted the config.
std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(NetworkConfig, PoseConfigReadsTheRetiredRefineIterationsAndNeverWritesIt) {
  // A pose model folder from before the key was retired still loads.
  const PoseConfig c = poseConfigFromJson(json{{"refine_iterations", 3}, {"points", 256}}, "old.json");
  EXPECT_EQ(c.points, 256);
  EXPECT_FALSE(c.toJson().contains("refine_iterations"));
  EXPECT_EQ(poseConfigFromJson(c.toJson(), "round trip").toJson(), c.toJson());
}

TEST(NetworkConfig, PoseConfigRefusesAnUnknownKeyNamingFileSectionAndKey) {
  std::string e = refusal([] { poseConfigFromJson(json{{"refine_iteration", 0}}, "pose.json"); });
  EXPECT_NE(e.find("pose.json"), std::string::npos) << e;
  EXPECT_NE(e.find("'refine_iteration'"), std::string::npos) << e;
  e = refusal([] { poseConfigFromJson(json{{"encoder", {{"widht", 32}}}}, "pose.json"); });
  EXPECT_NE(e.find("pose.json encoder"), std::string::npos) << e;
  EXPECT_NE(e.find("'widht'"), std::string::npos) << e;
}

TEST(NetworkConfig, WrongTypesAndRangesAreRefusedInEveryConfig) {
  // An integer key given a fraction or a flag, a flag given a number: never silently converted.
  EXPECT_NE(refusal([] { poseConfigFromJson(json{{"points", 512.5}}, "p.json"); }).find("'points'"), std::string::npos);
  EXPECT_NE(refusal([] { poseConfigFromJson(json{{"head_width", true}}, "p.json"); }).find("'head_width'"),
            std::string::npos);
  EXPECT_NE(refusal([] { poseConfigFromJson(json{{"strategies", {{"residual", 1}}}}, "p.json"); }).find("'residual'"),
            std::string::npos);
  EXPECT_NE(refusal([] { poseConfigFromJson(json{{"training", {{"log_every", 0}}}}, "p.json"); }).find("'log_every'"),
            std::string::npos);
  EXPECT_NE(refusal([] { pointClassifierConfigFromJson(json{{"training", {{"steps", 10.5}}}}, "c.json"); })
                .find("c.json training"),
            std::string::npos);
  EXPECT_NE(refusal([] { pointClassifierConfigFromJson(json{{"augmentation", {{"cut_probability", 1.5}}}}, "c.json"); })
                .find("'cut_probability'"),
            std::string::npos);
  EXPECT_NE(refusal([] { fieldConfigFromJson(json{{"seed", -1}}, "f.json"); }).find("'seed'"), std::string::npos);
  EXPECT_NE(refusal([] { fieldConfigFromJson(json{{"template_width", 0}}, "f.json"); }).find("'template_width'"),
            std::string::npos);
  EXPECT_NE(refusal([] { detectorConfigFromJson(json{{"topK", "64"}}, "d.json"); }).find("'topK'"), std::string::npos);
}

TEST(NetworkConfig, NotesAreSkippedInAllFour) {
  for (const char* note : {"comment", "_comment"}) {
    const json j{{note, "why this config"}};
    EXPECT_NO_THROW(poseConfigFromJson(j, "p.json")) << note;
    EXPECT_NO_THROW(pointClassifierConfigFromJson(j, "c.json")) << note;
    EXPECT_NO_THROW(fieldConfigFromJson(j, "f.json")) << note;
    EXPECT_NO_THROW(detectorConfigFromJson(j, "d.json")) << note;
  }
}

TEST(NetworkConfig, EveryShippedConfigLoads) {
  for (const char* f : {"pose/pose.json", "pose/paper.json", "pose/tiny.json", "pose_v3/pose.json"})
    EXPECT_NO_THROW(readPoseConfig(asset(f))) << f;
  for (const auto& e : fs::directory_iterator(asset("pose/ablation")))
    EXPECT_NO_THROW(readPoseConfig(e.path())) << e.path();
  for (const char* f : {"classifier/classifier.json", "classifier/tiny.json"})
    EXPECT_NO_THROW(readPointClassifierConfig(asset(f))) << f;
  for (const char* f : {"field/field.json", "field/tiny.json"}) EXPECT_NO_THROW(loadFieldConfig(asset(f))) << f;
  for (const char* dir : {"detector", "detector_v5"})
    for (const auto& e : fs::directory_iterator(asset(dir))) {
      const std::string name = e.path().filename().string();
      if (name.rfind("train_config", 0) == 0 || name == "detector_config.json")
        EXPECT_NO_THROW(readDetectorConfig(e.path())) << e.path();
    }
}

// Every setting a model folder's config holds is written back as it was: reading changes no
// setting of a shipped model (keys a folder predates, in any section, are written with their
// defaults).
void expectWrittenBack(const json& held, const json& written, const std::string& what) {
  for (const auto& [key, value] : held.items()) {
    ASSERT_TRUE(written.contains(key)) << what << ": " << key;
    if (value.is_object()) expectWrittenBack(value, written.at(key), what + " " + key);
    else EXPECT_EQ(written.at(key), value) << what << ": " << key;
  }
}

TEST(NetworkConfig, ShippedModelConfigsWriteBackUnchanged) {
  for (const char* dir : {"pose", "pose_v3"}) {
    const json config = readJsonFile(asset(dir) / "pose_manifest.json").at("config");
    expectWrittenBack(config, poseConfigFromJson(config, dir).toJson(), dir);
  }
  const json classifier = readJsonFile(asset("classifier/classifier_manifest.json")).at("config");
  expectWrittenBack(classifier, pointClassifierConfigFromJson(classifier, "classifier").toJson(), "classifier");
  const json field = readJsonFile(asset("field/model/manifest.json")).at("config");
  expectWrittenBack(field, fieldConfigToJson(fieldConfigFromJson(field, "field")), "field");
  for (const char* dir : {"detector", "detector_v5"}) {
    const json detector = readJsonFile(asset(dir) / "detector_config.json");
    expectWrittenBack(detector, detectorConfigToJson(detectorConfigFromJson(detector, dir)), dir);
  }
}

}  // namespace
}  // namespace dtf::nets

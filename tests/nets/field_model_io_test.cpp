// Bad model files give an InputError that names the file.
#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.h"
#include "nets/field/model_io.h"
#include "nets/field/trainer.h"
#include "field_test_shapes.h"

namespace dtf::nets {
namespace {

class FieldModelIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dtf_field_io_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    config_ = loadFieldConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/tiny.json");
    FieldModel model = makeFieldModel(config_, test::analyticShapes(50));
    saveFieldModel(model, dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Expects loadFieldModel to throw InputError whose message contains `file`.
  void expectErrorNaming(const std::string& file) {
    try {
      loadFieldModel(dir_);
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
  void rewriteManifest(const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json m;
    std::ifstream(dir_ / "manifest.json") >> m;
    edit(m);
    std::ofstream(dir_ / "manifest.json") << m.dump();
  }

  std::filesystem::path dir_;
  FieldConfig config_;
};

TEST_F(FieldModelIoTest, GoodModelLoads) { EXPECT_EQ(loadFieldModel(dir_).names.size(), 4u); }

TEST_F(FieldModelIoTest, MissingManifest) {
  std::filesystem::remove(dir_ / "manifest.json");
  expectErrorNaming("manifest.json");
}

TEST_F(FieldModelIoTest, MissingWeights) {
  std::filesystem::remove(dir_ / "field.pt");
  expectErrorNaming("field.pt");
}

TEST_F(FieldModelIoTest, TruncatedWeights) {
  auto size = std::filesystem::file_size(dir_ / "field.pt");
  std::filesystem::resize_file(dir_ / "field.pt", size / 2);
  expectErrorNaming("field.pt");
}

TEST_F(FieldModelIoTest, TruncatedManifest) {
  auto size = std::filesystem::file_size(dir_ / "manifest.json");
  std::filesystem::resize_file(dir_ / "manifest.json", size / 2);
  expectErrorNaming("manifest.json");
}

TEST_F(FieldModelIoTest, ConfigThatDoesNotMatchTheWeights) {
  rewriteManifest([](nlohmann::json& m) { m["config"]["template_width"] = 48; });
  expectErrorNaming("field.pt");
}

TEST_F(FieldModelIoTest, InstanceCountThatDoesNotMatchTheWeights) {
  rewriteManifest([](nlohmann::json& m) { m["instances"].erase(m["instances"].begin()); });
  expectErrorNaming("field.pt");
}

TEST_F(FieldModelIoTest, UnknownCategory) {
  rewriteManifest([](nlohmann::json& m) { m["instances"][0]["category"] = "teapot"; });
  expectErrorNaming("manifest.json");
}

// The manifest's codes are read without libtorch (viewer, scripts): they must be the weights' codes.
TEST_F(FieldModelIoTest, ManifestCodesThatAreNotTheWeightsCodes) {
  rewriteManifest([](nlohmann::json& m) { m["category_codes"]["mug"][0] = m["category_codes"]["mug"][0].get<double>() + 0.5; });
  expectErrorNaming("category_codes.mug differs from the code stored in the weights");
}

TEST_F(FieldModelIoTest, ManifestWithoutACategoryCode) {
  rewriteManifest([](nlohmann::json& m) { m["category_codes"].erase("mug"); });
  expectErrorNaming("category_codes has no entry for mug");
}

TEST_F(FieldModelIoTest, ManifestInstanceCodeOfTheWrongLength) {
  rewriteManifest([](nlohmann::json& m) { m["instances"][1]["v"].erase(0); });
  expectErrorNaming("manifest.json");
}

TEST_F(FieldModelIoTest, BadConfigValue) {
  rewriteManifest([](nlohmann::json& m) { m["config"]["template_depth"] = "five"; });
  expectErrorNaming("manifest.json");
}

}  // namespace
}  // namespace dtf::nets

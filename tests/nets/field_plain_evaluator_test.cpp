// The libtorch-free evaluator (core/field) against the libtorch field it was exported from: the
// same SDF, the same correspondences, the same mesh; and a bad .dtfw names the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>
#include <random>

#include "core/common/error.h"
#include "core/field/field_evaluator.h"
#include "core/field/field_mesh.h"
#include "core/field/field_weights.h"
#include "nets/field/model_io.h"
#include "nets/field/query.h"
#include "nets/field/trainer.h"
#include "nets/field/weights_export.h"
#include "field_test_shapes.h"

namespace dtf::nets {
namespace {

class FieldPlainEvaluatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("dtf_field_plain_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    FieldConfig config = loadFieldConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/tiny.json");
    model_ = std::make_unique<FieldModel>(makeFieldModel(config, test::analyticShapes(50)));
    // Non-trivial codes, so the code folding into the biases is exercised.
    torch::NoGradGuard noGrad;
    model_->net->templateCodes.normal_(0, 0.3);
    model_->net->deformCodes.normal_(0, 0.3);
    model_->net->updateCategoryCodes(model_->categoryIndices());
    exportFieldWeights(*model_, dir_ / "field.dtfw");
    weights_ = field::readFieldWeights(dir_ / "field.dtfw");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static std::vector<Eigen::Vector3f> randomPoints(int n) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.55f, 0.55f);
    std::vector<Eigen::Vector3f> p(static_cast<size_t>(n));
    for (auto& x : p) x = {u(rng), u(rng), u(rng)};
    return p;
  }

  std::filesystem::path dir_;
  std::unique_ptr<FieldModel> model_;
  field::FieldWeights weights_;
};

TEST_F(FieldPlainEvaluatorTest, SdfMatchesLibtorchForTemplatesInstancesAndBlends) {
  const auto points = randomPoints(1500);  // more than one evaluation block
  for (int instance = 0; instance < static_cast<int>(model_->names.size()); ++instance) {
    const field::ShapeCode plainCode = field::instanceShape(weights_, instance);
    const std::vector<float> expected = evaluateField(*model_, instanceFieldCode(*model_, instance), points);
    std::vector<float> got;
    field::FieldEvaluator(weights_, plainCode).sdf(points, got);
    ASSERT_EQ(got.size(), expected.size());
    for (size_t i = 0; i < got.size(); ++i) ASSERT_NEAR(got[i], expected[i], 1e-4f) << "instance " << instance << " point " << i;
  }
  const auto blendTorch = interpolateCodes(categoryTemplateCode(*model_, Category::Mug), instanceFieldCode(*model_, 1), 0.3f);
  const auto blendPlain = field::blendCodes(field::categoryTemplate(weights_, Category::Mug), field::instanceShape(weights_, 1), 0.3f);
  const std::vector<float> expected = evaluateField(*model_, blendTorch, points);
  std::vector<float> got;
  field::FieldEvaluator(weights_, blendPlain).sdf(points, got);
  for (size_t i = 0; i < got.size(); ++i) ASSERT_NEAR(got[i], expected[i], 1e-4f);
}

TEST_F(FieldPlainEvaluatorTest, CorrespondencesMatchLibtorchAndTemplatesMapToThemselves) {
  const auto points = randomPoints(300);
  const auto expected = templateCoordinates(*model_, instanceFieldCode(*model_, 0), points);
  const auto got = field::FieldEvaluator(weights_, field::instanceShape(weights_, 0)).templateCoordinates(points);
  for (size_t i = 0; i < got.size(); ++i) ASSERT_LT((got[i] - expected[i]).norm(), 1e-4f);
  const auto identity = field::FieldEvaluator(weights_, field::categoryTemplate(weights_, Category::Can)).templateCoordinates(points);
  for (size_t i = 0; i < points.size(); ++i) ASSERT_EQ(identity[i], points[i]);
}

// On the shipped model (a random tiny net has no surface): its .dtfw and its libtorch weights
// give the same mesh.
TEST(FieldPlainEvaluatorShippedModel, MeshEqualsTheLibtorchMeshAndThreadsDoNotChangeIt) {
  const std::filesystem::path root = std::filesystem::path(DTF_SOURCE_DIR) / "assets/field";
  FieldModel model = loadFieldModel(root / "model");
  const field::FieldWeights weights = field::readFieldWeights(root / "field.dtfw");
  ASSERT_EQ(weights.instanceNames, model.names) << "assets/field/field.dtfw was exported from another model";
  const TriangleMesh expected = extractFieldMesh(model, instanceFieldCode(model, 2), {32, true, 1.5f, /*libtorchEvaluator=*/true});
  const field::FieldEvaluator plain(weights, field::instanceShape(weights, 2));
  const TriangleMesh one = field::extractShapeMesh(plain, {32, true, 1.5f, 1, false});
  const TriangleMesh two = field::extractShapeMesh(plain, {32, true, 1.5f, 2, true});
  ASSERT_FALSE(one.empty());
  ASSERT_EQ(one.triangles.size(), expected.triangles.size());
  ASSERT_EQ(two.triangles, one.triangles);
  for (size_t i = 0; i < one.vertices.size(); ++i) ASSERT_LT((one.vertices[i] - expected.vertices[i]).norm(), 1e-4f);
  EXPECT_EQ(two.normals.size(), two.vertices.size());
}

// Mean distance from every 4th vertex of a to the nearest vertex of b.
double meanNearestVertexDistance(const TriangleMesh& a, const TriangleMesh& b) {
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < a.vertices.size(); i += 4, ++count) {
    float best = std::numeric_limits<float>::infinity();
    for (const auto& q : b.vertices) best = std::min(best, (a.vertices[i] - q).squaredNorm());
    sum += std::sqrt(best);
  }
  return count ? sum / count : 0;
}

// The viewer's two speed-ups (live_shape.h) on the shipped field, one instance per category at
// 64^3: the surface walk gives the exact sparse mesh (measured: every triangle on 17 of 18
// shapes, an 8-triangle speck lost on one), and T from the template grid moves the surface by a
// small fraction of a cell (measured 0.02 to 0.08 cells on average).
TEST(FieldPlainEvaluatorShippedModel, TheSurfaceWalkAndTheTemplateGridKeepTheMesh) {
  const field::FieldWeights weights =
      field::readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw");
  const float cell = 1.1f / 64;
  for (Category c : kCategories) {
    const field::ShapeCode code = field::instanceShape(weights, weights.instancesOf(c).at(0));
    const field::FieldEvaluator exact(weights, code);
    const TriangleMesh reference = field::extractShapeMesh(exact, {64, true, 1.5f, 1, false});
    const TriangleMesh walked = field::extractShapeMesh(exact, {64, true, 1.5f, 1, false, 1});
    EXPECT_NEAR(double(walked.triangles.size()), double(reference.triangles.size()), 0.01 * reference.triangles.size())
        << categoryName(c);
    const field::FieldEvaluator fast(weights, code, field::FieldEvaluator::buildTemplateGrid(weights, code.templateCode));
    const TriangleMesh gridded = field::extractShapeMesh(fast, {64, true, 1.5f, 1, false, 1});
    EXPECT_NEAR(double(gridded.triangles.size()), double(reference.triangles.size()), 0.05 * reference.triangles.size())
        << categoryName(c);
    EXPECT_LT(meanNearestVertexDistance(gridded, reference), 0.15 * cell) << categoryName(c);
    EXPECT_LT(meanNearestVertexDistance(reference, gridded), 0.15 * cell) << categoryName(c);
  }
  // A grid is tied to its template code.
  const field::ShapeCode mug = field::instanceShape(weights, weights.instancesOf(Category::Mug).at(0));
  const auto bowlGrid = field::FieldEvaluator::buildTemplateGrid(
      weights, field::categoryTemplate(weights, Category::Bowl).templateCode, {32, 0.7f, 1.5f});
  EXPECT_THROW(field::FieldEvaluator(weights, mug, bowlGrid), InputError);
}

TEST_F(FieldPlainEvaluatorTest, ShapeCodeJsonRoundTripsAndChecksLengths) {
  const field::ShapeCode code = field::instanceShape(weights_, 1);
  const field::ShapeCode back = field::shapeCodeFromJson(field::shapeCodeToJson(code), weights_, "code.json");
  EXPECT_EQ(back.deformCode, code.deformCode);
  EXPECT_EQ(back.templateCode, code.templateCode);
  nlohmann::json bad = field::shapeCodeToJson(code);
  bad["deform_code"].push_back(1.0);
  EXPECT_THROW(field::shapeCodeFromJson(bad, weights_, "code.json"), InputError);
}

TEST_F(FieldPlainEvaluatorTest, BadWeightFilesNameTheFileAndTheProblem) {
  std::ifstream in(dir_ / "field.dtfw", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto expectError = [&](const std::string& content, const std::string& phrase) {
    const std::filesystem::path f = dir_ / "bad weights é.dtfw";
    std::ofstream(f, std::ios::binary) << content;
    try {
      field::readFieldWeights(f);
      FAIL() << "no error for " << phrase;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(f.string()), std::string::npos) << m;
      EXPECT_NE(m.find(phrase), std::string::npos) << m;
    }
  };
  expectError(bytes.substr(0, bytes.size() - 40), "truncated");
  expectError(bytes + "abcd", "bytes after the last tensor");
  expectError("PK\x03\x04 not weights", "not a field weights file");
  expectError("", "not a field weights file");
  std::string wrongShape = bytes;
  const size_t at = wrongShape.find("\"in\":");
  ASSERT_NE(at, std::string::npos);
  wrongShape[at + 5] = wrongShape[at + 5] == '9' ? '8' : '9';
  expectError(wrongShape, "does not follow");
  EXPECT_THROW(field::readFieldWeights(dir_ / "missing.dtfw"), InputError);
}

}  // namespace
}  // namespace dtf::nets

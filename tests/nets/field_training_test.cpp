// The field with the tiny config on analytic spheres and boxes: training lowers the loss, a saved
// model reloads to identical outputs, the template shape is closed, correspondences of the template
// to itself are the identity, code inference recovers a training shape, training resumes.
#include <gtest/gtest.h>

#include <map>

#include "core/geometry/chamfer_distance.h"
#include "nets/field/code_inference.h"
#include "nets/field/model_io.h"
#include "nets/field/query.h"
#include "nets/field/trainer.h"
#include "nets/training/torch_runtime.h"
#include "field_test_shapes.h"

namespace dtf::nets {
namespace {

std::filesystem::path tinyConfigPath() { return std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/tiny.json"; }

std::filesystem::path tempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("dtf_field_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Every parameter and buffer of two modules bit-equal (the same training, not just a similar one).
void expectSameState(torch::nn::Module& a, torch::nn::Module& b) {
  const auto pa = a.named_parameters(), pb = b.named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) {
    const torch::Tensor* other = pb.find(item.key());
    ASSERT_NE(other, nullptr) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), *other)) << item.key() << " differs after resuming";
  }
  const auto ba = a.named_buffers(), bb = b.named_buffers();
  for (const auto& item : ba) {
    const torch::Tensor* other = bb.find(item.key());
    ASSERT_NE(other, nullptr) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), *other)) << item.key() << " differs after resuming";
  }
}

class FieldTrainingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    configureTorchThreads(1);
    shapes_ = new std::vector<FieldShape>(test::analyticShapes());
    model_ = new FieldModel(makeFieldModel(loadFieldConfig(tinyConfigPath()), *shapes_));
    report_ = new FieldTrainingReport(trainField(*model_, *shapes_, {}));
  }
  static void TearDownTestSuite() {
    delete report_;
    delete model_;
    delete shapes_;
  }
  static std::vector<FieldShape>* shapes_;
  static FieldModel* model_;
  static FieldTrainingReport* report_;
};
std::vector<FieldShape>* FieldTrainingTest::shapes_ = nullptr;
FieldModel* FieldTrainingTest::model_ = nullptr;
FieldTrainingReport* FieldTrainingTest::report_ = nullptr;

TEST_F(FieldTrainingTest, TrainingLowersTheLossInBothStages) {
  for (int stage : {1, 2}) {
    std::vector<double> losses;
    for (const auto& r : report_->log)
      if (r.stage == stage) losses.push_back(r.sdfLoss);
    ASSERT_GE(losses.size(), 5u);
    EXPECT_LT(losses.back(), 0.6 * losses.front()) << "stage " << stage;
  }
  EXPECT_GT(report_->pointsPerSecond[0], 0);
}

TEST_F(FieldTrainingTest, SavedModelReloadsToIdenticalOutputs) {
  auto dir = tempDir("save");
  saveFieldModel(*model_, dir);
  FieldModel loaded = loadFieldModel(dir);
  ASSERT_EQ(loaded.names, model_->names);
  const auto& pts = (*shapes_)[2].samples.points;
  for (int i = 0; i < 4; ++i) {
    auto a = evaluateField(*model_, instanceFieldCode(*model_, i), pts);
    auto b = evaluateField(loaded, instanceFieldCode(loaded, i), pts);
    ASSERT_EQ(a, b);
  }
  EXPECT_EQ(evaluateField(*model_, categoryTemplateCode(*model_, Category::Can), pts),
            evaluateField(loaded, categoryTemplateCode(loaded, Category::Can), pts));
  std::filesystem::remove_all(dir);
}

TEST_F(FieldTrainingTest, TemplateShapeIsClosedAndNonEmpty) {
  for (Category c : {Category::Bottle, Category::Can}) {
    TriangleMesh mesh = extractFieldMesh(*model_, categoryTemplateCode(*model_, c), {32, true});
    ASSERT_GT(mesh.triangles.size(), 100u) << categoryName(c);
    // Closed: every undirected edge is shared by exactly two triangles.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        int a = t[k], b = t[(k + 1) % 3];
        edges[{std::min(a, b), std::max(a, b)}]++;
      }
    int open = 0;
    for (const auto& [e, n] : edges) open += n != 2;
    EXPECT_EQ(open, 0) << categoryName(c);
  }
}

TEST_F(FieldTrainingTest, TemplateCorrespondsToItselfByTheIdentity) {
  // Fit a deformation code to the template's own SDF: the offsets it needs must be ~0.
  FieldCode templ = categoryTemplateCode(*model_, Category::Bottle);
  TriangleMesh mesh = extractFieldMesh(*model_, templ, {32, true});
  ASSERT_FALSE(mesh.empty());
  CodeFitData data;
  std::mt19937 rng(5);
  std::normal_distribution<float> n(0.f, 0.03f);
  for (const auto& v : mesh.vertices) data.points.push_back(v + Eigen::Vector3f(n(rng), n(rng), n(rng)));
  data.sdf = evaluateField(*model_, templ, data.points);
  CodeFitResult fit = fitCode(*model_, Category::Bottle, FitTarget::DeformationCode, data);
  auto q = templateCoordinates(*model_, fit.code, mesh.vertices);
  double meanOffset = 0;
  for (size_t i = 0; i < q.size(); ++i) meanOffset += (q[i] - mesh.vertices[i]).norm();
  meanOffset /= static_cast<double>(q.size());
  EXPECT_LT(meanOffset, 0.03);  // 3% of the shape diagonal
}

TEST_F(FieldTrainingTest, CodeInferenceRecoversATrainingShape) {
  const FieldShape& target = (*shapes_)[1];  // the larger sphere
  CodeFitResult fit = fitCode(*model_, target.category, FitTarget::DeformationCode, fitDataFromSdfSamples(target.samples));
  TriangleMesh mesh = extractFieldMesh(*model_, fit.code, {32, true});
  ASSERT_FALSE(mesh.empty());
  double cd = chamferDistance(mesh.vertices, target.samples.surfacePoints).total();
  // The other sphere (r 0.25 vs 0.4) is ~0.03 away; the fit must be far closer than that.
  TriangleMesh other = extractFieldMesh(*model_, instanceFieldCode(*model_, 0), {32, true});
  double cdOther = chamferDistance(other.vertices, target.samples.surfacePoints).total();
  EXPECT_LT(cd, 0.25 * cdOther) << "fit " << cd << " other " << cdOther;
  EXPECT_LT(cd, 2e-3);
}

TEST_F(FieldTrainingTest, CodeInferenceLeavesTrainableWeightsTrainable) {
  // A model that is still being trained (fresh weights, every flag on) keeps its flags through a
  // fit, and the fit leaves no gradient in them: only the code is optimised.
  FieldModel fresh = makeFieldModel(loadFieldConfig(tinyConfigPath()), *shapes_);
  const FieldShape& target = (*shapes_)[0];
  fitCode(fresh, target.category, FitTarget::DeformationCode, fitDataFromSdfSamples(target.samples));
  for (const auto& p : fresh.net->named_parameters()) {
    EXPECT_TRUE(p.value().requires_grad()) << p.key();
    EXPECT_FALSE(p.value().grad().defined() && p.value().grad().abs().sum().item<double>() > 0) << p.key();
  }
}

TEST_F(FieldTrainingTest, TrainingResumesFromItsCheckpoint) {
  auto dir = tempDir("resume");
  FieldConfig cfg = model_->net->config;
  cfg.stage1Steps = 60;
  cfg.stage2Steps = 0;
  cfg.checkpointEvery = 20;
  FieldModel first = makeFieldModel(cfg, *shapes_);
  FieldTrainingOptions options;
  options.checkpointDir = dir;
  trainField(first, *shapes_, options);
  // A longer run resumed from it continues at step 60 and keeps the earlier log rows.
  cfg.stage1Steps = 80;
  FieldModel second = makeFieldModel(cfg, *shapes_);
  options.resume = true;
  FieldTrainingReport r = trainField(second, *shapes_, options);
  EXPECT_EQ(r.resumedStage, 1);
  EXPECT_EQ(r.resumedStep, 60);
  ASSERT_FALSE(r.log.empty());
  EXPECT_EQ(r.log.front().step, 10);
  EXPECT_EQ(r.log.back().step, 80);
  std::filesystem::remove_all(dir);
}

// Killed in stage 1, resumed, killed in stage 2, resumed: the same weights, codes and losses as the
// run that was never interrupted (one thread, same seed), because every step's draws are seeded by
// the step and Adam's state is in the checkpoint.
TEST_F(FieldTrainingTest, ResumedRunEqualsTheUninterruptedOne) {
  FieldConfig cfg = model_->net->config;
  cfg.stage1Steps = 30;
  cfg.stage2Steps = 30;
  cfg.checkpointEvery = 10;
  cfg.logEvery = 5;
  FieldModel whole = makeFieldModel(cfg, *shapes_);
  FieldTrainingOptions options;
  options.checkpointDir = tempDir("whole");
  const FieldTrainingReport wholeReport = trainField(whole, *shapes_, options);

  options.checkpointDir = tempDir("parts");
  options.stopAfterStage = 1;
  options.stopAfterStep = 10;
  FieldModel first = makeFieldModel(cfg, *shapes_);
  EXPECT_TRUE(trainField(first, *shapes_, options).stopped);
  options.resume = true;
  options.stopAfterStage = 2;
  options.stopAfterStep = 20;
  FieldModel second = makeFieldModel(cfg, *shapes_);
  const FieldTrainingReport secondReport = trainField(second, *shapes_, options);
  EXPECT_TRUE(secondReport.stopped);
  EXPECT_EQ(secondReport.resumedStage, 1);
  EXPECT_EQ(secondReport.resumedStep, 10);
  options.stopAfterStage = 0;
  FieldModel last = makeFieldModel(cfg, *shapes_);
  const FieldTrainingReport lastReport = trainField(last, *shapes_, options);
  EXPECT_FALSE(lastReport.stopped);
  EXPECT_EQ(lastReport.resumedStage, 2);
  EXPECT_EQ(lastReport.resumedStep, 20);

  expectSameState(*whole.net, *last.net);
  ASSERT_EQ(wholeReport.log.size(), lastReport.log.size());
  for (size_t i = 0; i < wholeReport.log.size(); ++i) {
    EXPECT_EQ(wholeReport.log[i].step, lastReport.log[i].step);
    EXPECT_EQ(wholeReport.log[i].loss, lastReport.log[i].loss) << "log row " << i;
  }
  std::filesystem::remove_all(tempDir("whole"));
  std::filesystem::remove_all(tempDir("parts"));
}

}  // namespace
}  // namespace dtf::nets

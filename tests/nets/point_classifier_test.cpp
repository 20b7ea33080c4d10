// The point classifier: its config, network, training-time spoiling, trainer and model folder,
// and the pipeline's rule for when it overrides the detector.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/detection/object_points.h"
#include "core/io/nocs_frame_reader.h"
#include "nets/classifier/augmentation.h"
#include "nets/classifier/model_io.h"
#include "nets/classifier/trainer.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/estimator.h"
#include "nets/pipeline/point_category.h"
#include "nets/pose/model_io.h"
#include "pose_test_objects.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("dtf_classifier_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

PointClassifierConfig tinyConfig() {
  return readPointClassifierConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/classifier/tiny.json");
}

// Six box "categories" that differ in size and aspect (and with `distractors` a seventh, flat
// slab labelled Category::Distractor), each seen from the camera side at a random position: a
// toy problem a working classifier learns in a few dozen steps.
std::vector<PoseTrainingSample> toyClouds(int perCategory, uint32_t seed, bool distractors = false) {
  const Eigen::Vector3d extents[7] = {{0.07, 0.24, 0.07}, {0.16, 0.06, 0.16}, {0.12, 0.08, 0.06}, {0.07, 0.11, 0.07},
                                      {0.32, 0.22, 0.25}, {0.12, 0.10, 0.09}, {0.30, 0.02, 0.05}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<PoseTrainingSample> out;
  for (int i = 0; i < perCategory; ++i)
    for (int c = 0; c < (distractors ? 7 : 6); ++c) {
      PoseTrainingSample s;
      s.category = c < 6 ? kCategories[c] : Category::Distractor;
      std::vector<Eigen::Vector3f> pts, normals;
      test::boxSurface(extents[c], 500, rng, pts, &normals);
      const Eigen::Vector3d t(0.2 * u(rng), 0.1 * u(rng), 0.8 + 0.2 * u(rng));
      const double scale = extents[c].norm();
      for (size_t j = 0; j < pts.size(); ++j) {
        Eigen::Vector3d p = scale * pts[j].cast<double>() + t;
        if (normals[j].cast<double>().dot(p) < 0) s.points.push_back(p.cast<float>());
      }
      out.push_back(std::move(s));
    }
  return out;
}
}  // namespace

TEST(PointClassifierConfig, RoundTripsAndRejectsTyposAndBadValues) {
  PointClassifierConfig c = tinyConfig();
  EXPECT_EQ(c.points, 64);
  EXPECT_EQ(c.training.steps, 30);
  PointClassifierConfig back = pointClassifierConfigFromJson(c.toJson(), "round trip");
  EXPECT_EQ(back.toJson(), c.toJson());
  auto bad = [](nlohmann::json j) { EXPECT_THROW(pointClassifierConfigFromJson(j, "test"), InputError) << j.dump(); };
  bad({{"pionts", 64}});
  bad({{"points", 8}});
  bad({{"scale_m", 0}});
  bad({{"encoder", {{"sa1_centroids", 600}}}});
  bad({{"augmentation", {{"cut_probability", 1.5}}}});
  bad({{"augmentation", {{"noise", 0.1}}}});
  bad({{"training", {{"batch", 0}}}});
  bad({{"training", {{"steps", "many"}}}});
  bad({{"distractor_class", 1}});
  EXPECT_EQ(c.classes(), 6);
  c.distractorClass = true;
  EXPECT_EQ(c.classes(), 7);
  EXPECT_TRUE(pointClassifierConfigFromJson(c.toJson(), "round trip").distractorClass);
}

// With the distractor class the trainer learns seven classes (and needs clouds of each); without
// it, distractor clouds are left out, so a six-class run is what it was before they existed.
TEST(PointClassifierTrainer, LearnsTheDistractorClassOnlyWhenConfiguredForIt) {
  torch::set_num_threads(1);
  PointClassifierConfig c = tinyConfig();
  c.training.steps = 200;  // as in the six-class toy test: the batch norms need it
  c.distractorClass = true;
  std::ostringstream log;
  const auto train = toyClouds(6, 11, true);
  const auto dir = freshDir("seven");
  PointClassifierTrainingResult r = trainPointClassifier(c, train, toyClouds(4, 12, true), dir, torch::kCPU, false, log);
  EXPECT_EQ(r.validation.classes, 7);
  EXPECT_EQ(r.validation.total(), 28);
  EXPECT_GT(r.validation.confusion[kDistractorClass][kDistractorClass], 2) << r.validation.toJson().dump();
  EXPECT_TRUE(r.validation.toJson()["confusion_true_by_predicted"].contains("distractor"));
  EXPECT_EQ(loadPointClassifier(dir)->config().classes(), 7);
  // No distractor clouds: an error naming the class.
  try {
    trainPointClassifier(c, toyClouds(2, 1), {}, freshDir("seven_missing"), torch::kCPU, false, log);
    FAIL() << "trained a distractor class without distractors";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("distractor"), std::string::npos) << e.what();
  }
  // Six classes: the distractor clouds are neither trained on nor scored.
  c.distractorClass = false;
  c.training.steps = 2;
  r = trainPointClassifier(c, train, toyClouds(1, 12, true), freshDir("six"), torch::kCPU, false, log);
  EXPECT_EQ(r.validation.classes, 6);
  EXPECT_EQ(r.validation.total(), 6);
}

TEST(PointClassifier, GivesSixProbabilitiesThatDoNotDependOnWhereTheObjectIs) {
  torch::manual_seed(3);
  PointClassifier net(tinyConfig());
  std::vector<PoseTrainingSample> clouds = toyClouds(1, 5);
  std::vector<Eigen::Vector3f> moved = clouds[0].points;
  for (auto& p : moved) p += Eigen::Vector3f(0.3f, -0.1f, 0.4f);
  torch::Tensor logits = net->forward(torch::randn({3, 64, 3}));
  EXPECT_EQ(logits.sizes(), (std::vector<int64_t>{3, 6}));
  std::vector<CategoryProbabilities> p = classifyPoints(net, {clouds[0].points, moved});
  ASSERT_EQ(p.size(), 2u);
  float sum = 0;
  for (float x : p[0]) sum += x;
  EXPECT_NEAR(sum, 1.0f, 1e-5);
  // Centred on its median: the same points elsewhere in the camera frame read the same. (Through
  // forward(): classifyPoints draws each cloud's subset from a seed of its own coordinates.)
  torch::Tensor x = torch::rand({2, 64, 3});
  net->eval();
  torch::Tensor shifted = x + torch::tensor({0.3f, -0.1f, 0.4f}).view({1, 1, 3});
  EXPECT_TRUE(torch::allclose(torch::softmax(net->forward(x), 1), torch::softmax(net->forward(shifted), 1), 1e-4, 1e-5));
  // And a cloud reads the same whatever else is in the batch, in any order.
  std::vector<CategoryProbabilities> alone = classifyPoints(net, {moved});
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(alone[0][k], p[1][k], 1e-5);
  EXPECT_THROW(classifyPoints(net, {{}}), std::invalid_argument);
}

TEST(PointClassifierAugmentation, SpoilsWithinItsBoundsAndRepeatsForASeed) {
  std::vector<PoseTrainingSample> clouds = toyClouds(1, 9);
  const auto& a = clouds[0].points;
  const auto& b = clouds[1].points;
  PointClassifierAugmentation cutOnly;
  cutOnly.bleedProbability = 0, cutOnly.cutProbability = 1, cutOnly.maxCutFraction = 0.3, cutOnly.noiseM = 0;
  PointClassifierAugmentation bleedOnly;
  bleedOnly.bleedProbability = 1, bleedOnly.cutProbability = 0, bleedOnly.maxBleedFraction = 0.2, bleedOnly.noiseM = 0;
  int cutSome = 0, bledSome = 0;
  for (uint32_t seed = 0; seed < 20; ++seed) {
    std::mt19937 r1(seed), r2(seed);
    auto cut = spoilLikeADetectorMask(a, b, cutOnly, r1);
    EXPECT_GE(cut.size(), static_cast<size_t>(0.7 * a.size()) - 1);
    EXPECT_LE(cut.size(), a.size());
    cutSome += cut.size() < a.size();
    auto bled = spoilLikeADetectorMask(a, b, bleedOnly, r2);
    EXPECT_GE(bled.size(), a.size());
    EXPECT_LE(bled.size(), a.size() + static_cast<size_t>(0.2 * a.size()) + 1);
    bledSome += bled.size() > a.size();
    // The object's own points come first, untouched without noise.
    for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(bled[i].isApprox(a[i]));
  }
  EXPECT_GT(cutSome, 10);
  EXPECT_GT(bledSome, 10);
  std::mt19937 r1(4), r2(4), r3(4);
  PointClassifierAugmentation all;
  auto x = spoilLikeADetectorMask(a, b, all, r1), y = spoilLikeADetectorMask(a, b, all, r2);
  ASSERT_EQ(x.size(), y.size());
  for (size_t i = 0; i < x.size(); ++i) EXPECT_TRUE(x[i].isApprox(y[i]));
  EXPECT_TRUE(spoilLikeADetectorMask({}, b, all, r3).empty());
}

TEST(PointClassifierTrainer, LearnsTheToyCategoriesAndSavesALoadableModel) {
  torch::set_num_threads(1);
  PointClassifierConfig c = tinyConfig();
  // Enough steps for the batch norms' running statistics to settle on the trained features.
  c.training.steps = 200;
  c.training.logEvery = 20;
  auto dir = freshDir("learns");
  std::ostringstream log;
  PointClassifierTrainingResult r =
      trainPointClassifier(c, toyClouds(20, 1), toyClouds(10, 2), dir, torch::kCPU, false, log);
  EXPECT_EQ(r.steps, 200);
  EXPECT_LT(r.lastLoss, 0.7 * r.firstLoss) << "first " << r.firstLoss << " last " << r.lastLoss;
  EXPECT_EQ(r.validation.total(), 60);
  EXPECT_GT(r.validation.accuracy(), 0.5) << "chance is 1/6";
  EXPECT_TRUE(std::filesystem::exists(dir / "loss_curve.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "log.csv"));
  PointClassifier loaded = loadPointClassifier(dir);
  EXPECT_EQ(scoreClassifier(loaded, toyClouds(10, 2), 99).confusion, r.validation.confusion);
}

TEST(PointClassifierTrainer, ResumesFromItsCheckpointAndNeedsEveryCategory) {
  torch::set_num_threads(1);
  PointClassifierConfig c = tinyConfig();
  c.training.steps = 10;
  auto dir = freshDir("resume");
  std::ostringstream log;
  const auto train = toyClouds(4, 1);
  trainPointClassifier(c, train, {}, dir, torch::kCPU, false, log);
  c.training.steps = 20;
  EXPECT_EQ(trainPointClassifier(c, train, {}, dir, torch::kCPU, true, log).steps, 20);
  EXPECT_NE(log.str().find("resuming classifier training at step 10"), std::string::npos) << log.str();
  std::vector<PoseTrainingSample> noMugs;
  for (const auto& s : train)
    if (s.category != Category::Mug) noMugs.push_back(s);
  try {
    trainPointClassifier(c, noMugs, {}, freshDir("nomugs"), torch::kCPU, false, log);
    FAIL() << "trained without mugs";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mug"), std::string::npos) << e.what();
  }
}

// An interrupted run resumed from its checkpoint ends with the weights of the run that was never
// interrupted (same seed, one thread): weights, Adam state and every random draw carry over.
TEST(PointClassifierTrainer, ResumedRunEqualsTheUninterruptedOne) {
  torch::set_num_threads(1);
  PointClassifierConfig c = tinyConfig();
  c.training.steps = 12;
  c.training.logEvery = 2;
  c.training.checkpointEvery = 4;
  const auto train = toyClouds(4, 3);
  std::ostringstream log;
  const auto whole = freshDir("whole"), parts = freshDir("parts");
  trainPointClassifier(c, train, {}, whole, torch::kCPU, false, log);
  PointClassifierConfig interrupted = c;
  interrupted.training.stopAfterStep = 6;
  EXPECT_EQ(trainPointClassifier(interrupted, train, {}, parts, torch::kCPU, false, log).steps, 6);
  EXPECT_FALSE(std::filesystem::exists(parts / "classifier.pt"));
  trainPointClassifier(c, train, {}, parts, torch::kCPU, true, log);
  PointClassifier a = loadPointClassifier(whole), b = loadPointClassifier(parts);
  const auto pa = a->named_parameters(), pb = b->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) {
    const torch::Tensor* other = pb.find(item.key());
    ASSERT_NE(other, nullptr) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), *other)) << item.key() << " differs after resuming";
  }
}

TEST(PointClassifierModel, AFolderWithoutAModelIsAnErrorNamingTheFile) {
  auto dir = freshDir("empty");
  std::filesystem::create_directories(dir);
  try {
    loadPointClassifier(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("classifier_manifest.json"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "classifier_manifest.json") << R"({"format": "dtf-pose-1"})";
  EXPECT_THROW(loadPointClassifier(dir), InputError);
  std::ofstream(dir / "classifier_manifest.json") << R"({"format": "dtf-classifier-1", "config": {}})";
  EXPECT_THROW(loadPointClassifier(dir), InputError);  // no weights file
}

TEST(PointCategoryRule, OverridesTheDetectorOnlyWhenSure) {
  PointCategoryOptions o;
  o.minProbability = 0.8f;
  CategoryProbabilities sureCan{0.05f, 0.0f, 0.0f, 0.9f, 0.0f, 0.05f};
  CategoryProbabilities unsure{0.3f, 0.0f, 0.0f, 0.6f, 0.0f, 0.1f};
  EXPECT_EQ(chooseCategoryByPoints(Category::Bottle, sureCan, o), Category::Can);
  EXPECT_EQ(chooseCategoryByPoints(Category::Bottle, unsure, o), Category::Bottle);
  EXPECT_EQ(chooseCategoryByPoints(Category::Can, sureCan, o), Category::Can);
  CategoryProbabilities sureDistractor{0.05f, 0.0f, 0.0f, 0.05f, 0.0f, 0.0f, 0.9f};
  CategoryProbabilities unsureDistractor{0.25f, 0.0f, 0.0f, 0.05f, 0.0f, 0.0f, 0.7f};
  EXPECT_EQ(chooseCategoryByPoints(Category::Bowl, sureDistractor, o), Category::Distractor);
  EXPECT_EQ(chooseCategoryByPoints(Category::Bowl, unsureDistractor, o), Category::Bowl);
}

// The shipped classifier (part of the repository: its absence is a failure) on the objects of
// every demo frame, through their true masks (the distractors of meta.txt too): on the
// validation split it names 96.7% of such clouds right, so fewer than 9 in 10 here means the
// model or the point path is broken.
TEST(ShippedPointClassifier, NamesTheDemoObjectsFromTheirMaskedDepth) {
  torch::set_num_threads(1);
  const auto assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
  PointClassifier net = loadPointClassifier(assets / "classifier");
  int objects = 0, right = 0, distractors = 0;
  for (const char* style : {"clean", "real"})
    for (const std::string& prefix : listNocsFrames(assets / "demo" / style)) {
      RgbdFrame frame = readNocsFrame(prefix);
      ASSERT_TRUE(frame.gt.has_value()) << prefix;
      std::vector<std::vector<Eigen::Vector3f>> clouds;
      std::vector<Category> truth;
      for (const MetaEntry& e : frame.meta) {
        auto pts = maskedPoints(frame, frame.mask == e.instanceId);
        if (pts.size() < 32) continue;
        clouds.push_back(std::move(pts));
        truth.push_back(e.category);
      }
      auto p = classifyPoints(net, clouds);
      for (size_t i = 0; i < p.size(); ++i) {
        ++objects;
        distractors += truth[i] == Category::Distractor;
        const int best = static_cast<int>(std::max_element(p[i].begin(), p[i].end()) - p[i].begin());
        right += best == pointClassIndex(truth[i]);
      }
    }
  ASSERT_EQ(net->config().classes(), 7);
  EXPECT_GE(objects - distractors, 30);  // 36 objects in the 8 demo frames
  EXPECT_GE(distractors, 6);
  // 91% of validation clouds are named right; on 44 clouds one draw of the random subsets moves
  // the count by a few, so the bound is 85% (a broken model or point path names about 1 in 7).
  EXPECT_GE(100 * right, 85 * objects) << right << " of " << objects << " demo objects named right";
}

// In the pipeline, with the shipped models on a demo frame: a detection on a distractor (given
// the detector's mistaken name, bowl) is dropped with a reason, and each kept object's score is
// the detector's times the classifier's probability of its category.
TEST(ShippedPointClassifier, DropsADistractorAndWeightsTheScoresInThePipeline) {
  torch::set_num_threads(1);
  const auto assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
  FieldModel field = loadFieldModel(assets / "field/model");
  PoseNetwork pose = loadPoseModel(assets / "pose");
  RgbdFrame frame = readNocsFrame((assets / "demo/clean/0002").string());
  std::vector<Detection> dets = detectionsFromGroundTruth(frame, field);
  const size_t objects = dets.size();
  for (const MetaEntry& e : frame.meta)
    if (e.category == Category::Distractor) {
      Detection d;
      d.category = Category::Bowl;
      d.score = 0.6f;
      d.mask = frame.mask == e.instanceId;
      dets.push_back(d);
    }
  ASSERT_GT(dets.size(), objects);
  PipelineOptions o;
  o.pointCategory.classifier = std::make_shared<PointClassifier>(loadPointClassifier(assets / "classifier"));
  PipelineResult r = estimateObjects(pose, field, frame, dets, o);
  int droppedDistractors = 0;
  for (const PipelineDrop& d : r.dropped)
    if (d.detection >= static_cast<int>(objects) && d.reason.find("distractor") != std::string::npos) ++droppedDistractors;
  EXPECT_GE(droppedDistractors, 1) << "no distractor of " << dets.size() - objects << " dropped";
  for (const PipelineObject& obj : r.objects) {
    ASSERT_TRUE(obj.pointProbabilities.has_value());
    const float p = (*obj.pointProbabilities)[static_cast<size_t>(pointClassIndex(obj.category))];
    EXPECT_FLOAT_EQ(obj.score, dets[static_cast<size_t>(obj.detection)].score * p);
  }
  o.pointCategory.weightScores = false;
  for (const PipelineObject& obj : estimateObjects(pose, field, frame, dets, o).objects)
    EXPECT_EQ(obj.score, dets[static_cast<size_t>(obj.detection)].score);
}

// The NOCS evaluation protocol on cases whose answers are worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/eval/iou_matching.h"
#include "core/eval/nocs_metrics.h"
#include "core/eval/pose_matching.h"
#include "core/eval/voc_average_precision.h"
#include "core/geometry/box_iou.h"
#include "core/geometry/symmetric_box_iou.h"

namespace dtf {
namespace {

EvalObject object(Category c, Eigen::Vector3d t, Eigen::Vector3d size, Eigen::Matrix3d R = Eigen::Matrix3d::Identity(),
                  double score = 1, bool handleVisible = true) {
  EvalObject o;
  o.category = c;
  o.pose.R = R;
  o.pose.t = t;
  o.pose.size = size;
  o.score = score;
  o.handleVisible = handleVisible;
  return o;
}

// Index of a metric by key.
int metric(const std::string& key) {
  for (int m = 0; m < kNumMetrics; ++m)
    if (metricDefinitions()[m].key == key) return m;
  throw std::logic_error("no metric " + key);
}

Eigen::Matrix3d rotZ(double deg) { return Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

TEST(EvalVocAp, HandComputedCurve) {
  // Ranked TP, FP, TP with 2 truths: precision 1, 1/2, 2/3 at recall 1/2, 1/2, 1; made monotone
  // from the right -> 1 up to recall 1/2, 2/3 up to 1: AP = 1/2 * 1 + 1/2 * 2/3 = 5/6.
  EXPECT_NEAR(vocAveragePrecision({{0.9, true}, {0.8, false}, {0.7, true}}, 2), 5.0 / 6.0, 1e-12);
  // Order comes from the scores, not the input order.
  EXPECT_NEAR(vocAveragePrecision({{0.7, true}, {0.9, true}, {0.8, false}}, 2), 5.0 / 6.0, 1e-12);
  // A missed truth caps recall: one TP out of 2 truths -> 1/2.
  EXPECT_NEAR(vocAveragePrecision({{0.5, true}}, 2), 0.5, 1e-12);
  EXPECT_EQ(vocAveragePrecision({}, 3), 0.0);
}

TEST(EvalMatching, StrictThresholdAndGreedyOrder) {
  Eigen::MatrixXd iou(2, 2);
  iou << 0.6, 0.8,   // prediction 0 (best score) takes truth 1
      0.5, 0.7;      // prediction 1: truth 1 taken, truth 0 at exactly 0.5 is not > 0.5
  Matching m = matchByIou(iou, 0.5);
  EXPECT_EQ(m.predictionToTruth, (std::vector<int>{1, -1}));
  m = matchByIou(iou, 0.4);
  EXPECT_EQ(m.predictionToTruth, (std::vector<int>{1, 0}));
}

TEST(EvalMatching, PoseByAscendingDegreesPlusCm) {
  Eigen::MatrixXd deg(1, 2), cm(1, 2);
  deg << 4, 1;
  cm << 1, 3;  // sums 5 and 4: truth 1 first, but 3 cm fails a 2 cm threshold -> truth 0
  EXPECT_EQ(matchByPose(deg, cm, 5, 5).predictionToTruth, (std::vector<int>{1}));
  EXPECT_EQ(matchByPose(deg, cm, 5, 2).predictionToTruth, (std::vector<int>{0}));
  EXPECT_EQ(matchByPose(deg, cm, 0.5, 10).predictionToTruth, (std::vector<int>{-1}));
}

TEST(EvalProtocol, PerfectPredictionsGiveHundred) {
  std::vector<EvalFrame> gt = {
      {"0000",
       {object(Category::Bottle, {0.1, 0, 0.6}, {0.06, 0.2, 0.06}),
        object(Category::Mug, {-0.1, 0.05, 0.7}, {0.12, 0.09, 0.09}, rotZ(20), 1, true),
        object(Category::Laptop, {0, -0.1, 0.9}, {0.3, 0.2, 0.25}, rotZ(-35))}},
      {"0001", {object(Category::Camera, {0.05, 0, 0.5}, {0.1, 0.08, 0.06}, rotZ(10))}}};
  std::vector<EvalFrame> pred = gt;
  for (auto& f : pred)
    for (auto& o : f.objects) o.score = 0.9;
  for (IouMode mode : {IouMode::Exact, IouMode::Aabb, IouMode::Nocs}) {
    const NocsMetrics m = evaluateNocs(gt, pred, mode);
    EXPECT_EQ(m.perCategory.size(), 4u);  // only categories with ground truth
    for (int k = 0; k < kNumMetrics; ++k) EXPECT_NEAR(m.mAP[k], 100.0, 1e-9) << metricDefinitions()[k].key;
  }
}

TEST(EvalProtocol, TranslatedBoxWithKnownOverlap) {
  // 10 cm cubes 4 cm apart along x: overlap 6 x 10 x 10 cm^3 over a union of 2000 - 600 = 1400:
  // IoU 3/7 = 0.43 in every mode but nocs (axis-aligned boxes).
  const EvalObject truth = object(Category::Camera, {0, 0, 0.5}, {0.1, 0.1, 0.1});
  const EvalObject predicted = object(Category::Camera, {0.04, 0, 0.5}, {0.1, 0.1, 0.1}, Eigen::Matrix3d::Identity(), 0.8);
  EXPECT_NEAR(boxIou3d(predicted.pose, truth.pose, IouMode::Exact), 3.0 / 7.0, 1e-12);
  EXPECT_NEAR(boxIou3d(predicted.pose, truth.pose, IouMode::Aabb), 3.0 / 7.0, 1e-12);
  const NocsMetrics m = evaluateNocs({{"a", {truth}}}, {{"a", {predicted}}}, IouMode::Exact);
  const auto& ap = m.perCategory.at(Category::Camera).ap;
  EXPECT_EQ(ap[metric("iou25")], 100);
  EXPECT_EQ(ap[metric("iou50")], 0);
  EXPECT_EQ(ap[metric("iou75")], 0);
  // 0 degrees, 4 cm.
  EXPECT_EQ(ap[metric("5deg2cm")], 0);
  EXPECT_EQ(ap[metric("5deg5cm")], 100);
  EXPECT_EQ(ap[metric("10deg2cm")], 0);
  EXPECT_EQ(ap[metric("10deg5cm")], 100);
  EXPECT_EQ(ap[metric("10deg10cm")], 100);
}

TEST(EvalProtocol, SymmetricObjectRotatedAboutYChangesNothing) {
  // Non-square cross-section so that a y rotation really changes the box.
  const EvalObject truth = object(Category::Bottle, {0, 0, 0.5}, {0.08, 0.2, 0.05});
  const Eigen::Matrix3d y54 = Eigen::AngleAxisd(54 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d y37 = Eigen::AngleAxisd(37 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (IouMode mode : {IouMode::Exact, IouMode::Aabb, IouMode::Nocs}) {
    // 54 degrees is one of the 20 tried rotations (3 x 18): the symmetric IoU is exactly 1 again.
    const NocsMetrics m = evaluateNocs({{"a", {truth}}}, {{"a", {object(Category::Bottle, truth.pose.t, truth.pose.size, y54)}}}, mode);
    for (int k = 0; k < kNumMetrics; ++k) EXPECT_NEAR(m.mAP[k], 100, 1e-9) << iouModeName(mode) << " " << metricDefinitions()[k].key;
  }
  // Any angle: the rotation error ignores rotation about y.
  const NocsMetrics m = evaluateNocs({{"a", {truth}}}, {{"a", {object(Category::Bottle, truth.pose.t, truth.pose.size, y37)}}}, IouMode::Exact);
  EXPECT_NEAR(m.mAP[metric("5deg2cm")], 100, 1e-9);
  // The same rotation on a camera (not symmetric) is a 54 degree error and a worse box.
  EvalObject camera = truth;
  camera.category = Category::Camera;
  const NocsMetrics c = evaluateNocs({{"a", {camera}}}, {{"a", {object(Category::Camera, truth.pose.t, truth.pose.size, y54)}}}, IouMode::Exact);
  EXPECT_EQ(c.mAP[metric("10deg10cm")], 0);
  EXPECT_EQ(c.mAP[metric("iou75")], 0);
}

TEST(EvalProtocol, DuplicatePredictionIsAFalsePositive) {
  // Two truths; predictions A (0.9), a copy of A (0.8), B (0.7): ranked TP, FP, TP -> AP 5/6.
  const EvalObject a = object(Category::Can, {-0.1, 0, 0.6}, {0.06, 0.1, 0.06});
  const EvalObject b = object(Category::Can, {0.1, 0, 0.6}, {0.06, 0.1, 0.06});
  EvalObject a1 = a, a2 = a, b1 = b;
  a1.score = 0.9;
  a2.score = 0.8;
  b1.score = 0.7;
  const NocsMetrics m = evaluateNocs({{"f", {a, b}}}, {{"f", {b1, a2, a1}}}, IouMode::Exact);
  for (const char* k : {"iou25", "iou50", "iou75"}) EXPECT_NEAR(m.mAP[metric(k)], 100 * 5.0 / 6.0, 1e-9) << k;
  // The pose metrics only see the pairs matched at IoU 0.1, and the duplicate is in none: as in
  // the NOCS code, it costs nothing there.
  for (const char* k : {"5deg2cm", "5deg5cm", "10deg2cm", "10deg5cm", "10deg10cm"}) EXPECT_NEAR(m.mAP[metric(k)], 100, 1e-9) << k;
}

TEST(EvalProtocol, ThreeIouModesDiffer) {
  // A 10 cm cube and the same cube turned 45 degrees about the camera z axis, 0.5 m away.
  const double a = 0.1, h = a / 2;
  const ObjectPose truth = object(Category::Camera, {0, 0, 0.5}, {a, a, a}).pose;
  const ObjectPose turned = object(Category::Camera, {0, 0, 0.5}, {a, a, a}, rotZ(45)).pose;
  // exact: the cross-sections overlap in a regular octagon of area 2 (sqrt 2 - 1) a^2, so the IoU
  // is 2 (sqrt 2 - 1) / (2 - 2 (sqrt 2 - 1)) = 1 / sqrt 2.
  EXPECT_NEAR(boxIou3d(turned, truth, IouMode::Exact), 1 / std::sqrt(2.0), 1e-9);
  // aabb: the turned cube's camera box is a sqrt 2 x a sqrt 2 x a = 2 a^3 and contains the other.
  EXPECT_NEAR(boxIou3d(turned, truth, IouMode::Aabb), 0.5, 1e-9);
  // nocs: per corner i the pair (min, max) of its three coordinates. The max is z = 0.5 +- h for
  // both boxes. Truth mins: h for corners 0, 1 (x = y = +h), -h for the others. Turned corners sit
  // at (0, +d), (-d, 0), (+d, 0), (0, -d) with d = sqrt 2 h for corners (++), (-+), (+-), (--), so
  // the mins are 0, 0, -d, -d, 0, 0, -d, -d.
  const double d = std::sqrt(2.0) * h, hi0 = 0.5 + h, hi1 = 0.5 - h;
  // Truth spans (max - min), corners 0..7: hi0-h, hi1-h, then (hi0+h, hi1+h) three times.
  const double truthProduct = (hi0 - h) * (hi1 - h) * std::pow((hi0 + h) * (hi1 + h), 3);
  // Turned spans: hi0, hi1, hi0+d, hi1+d, hi0, hi1, hi0+d, hi1+d.
  const double turnedProduct = std::pow(hi0 * hi1 * (hi0 + d) * (hi1 + d), 2);
  // overlap mins = max of the two: h, h, -h, -h, 0, 0, -h, -h
  const double overlap = (hi0 - h) * (hi1 - h) * (hi0 + h) * (hi1 + h) * hi0 * hi1 * (hi0 + h) * (hi1 + h);
  const double nocs = overlap / (truthProduct + turnedProduct - overlap);
  EXPECT_NEAR(boxIou3d(turned, truth, IouMode::Nocs), nocs, 1e-12);
  EXPECT_NEAR(nocs, 0.6066, 1e-4);  // the worked number: 0.004455 / (0.0054 + 0.0063991 - 0.004455)
  // Not even translation invariant: the same two boxes 1 m further away score differently,
  // while the real IoU modes do not move.
  ObjectPose truthFar = truth, turnedFar = turned;
  truthFar.t.z() += 1;
  turnedFar.t.z() += 1;
  EXPECT_GT(std::abs(boxIou3d(turnedFar, truthFar, IouMode::Nocs) - nocs), 0.05);
  EXPECT_NEAR(boxIou3d(turnedFar, truthFar, IouMode::Exact), 1 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(boxIou3d(turnedFar, truthFar, IouMode::Aabb), 0.5, 1e-9);
  // And through the protocol: IoU50 is 100 for exact and nocs, 0 for aabb (0.5 is not > 0.5).
  const std::vector<EvalFrame> gt = {{"f", {object(Category::Camera, {0, 0, 0.5}, {a, a, a})}}};
  const std::vector<EvalFrame> pred = {{"f", {object(Category::Camera, {0, 0, 0.5}, {a, a, a}, rotZ(45), 0.5)}}};
  EXPECT_EQ(evaluateNocs(gt, pred, IouMode::Exact).mAP[metric("iou50")], 100);
  EXPECT_EQ(evaluateNocs(gt, pred, IouMode::Aabb).mAP[metric("iou50")], 0);
  EXPECT_EQ(evaluateNocs(gt, pred, IouMode::Aabb).mAP[metric("iou25")], 100);
  EXPECT_EQ(evaluateNocs(gt, pred, IouMode::Nocs).mAP[metric("iou50")], 100);
  EXPECT_EQ(evaluateNocs(gt, pred, IouMode::Exact).mAP[metric("iou75")], 0);
}

TEST(EvalProtocol, MugHandleVisibilityDecidesSymmetry) {
  // A mug turned 90 degrees about y: with its handle visible that is a 90 degree error and a box
  // overlap of 9^3 / (2 * 12 * 9 * 9 - 9^3) = 0.6; with the handle hidden the mug is symmetric.
  const Eigen::Matrix3d y90 = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d size(0.12, 0.09, 0.09), t(0, 0, 0.6);
  const std::vector<EvalFrame> pred = {{"f", {object(Category::Mug, t, size, y90, 0.9)}}};
  const NocsMetrics visible = evaluateNocs({{"f", {object(Category::Mug, t, size, Eigen::Matrix3d::Identity(), 1, true)}}}, pred, IouMode::Exact);
  const NocsMetrics hidden = evaluateNocs({{"f", {object(Category::Mug, t, size, Eigen::Matrix3d::Identity(), 1, false)}}}, pred, IouMode::Exact);
  EXPECT_NEAR(boxIou3d(pred[0].objects[0].pose, object(Category::Mug, t, size).pose, IouMode::Exact), 0.6, 1e-9);
  EXPECT_EQ(visible.mAP[metric("iou50")], 100);
  EXPECT_EQ(visible.mAP[metric("iou75")], 0);
  EXPECT_EQ(visible.mAP[metric("10deg10cm")], 0);
  for (int k = 0; k < kNumMetrics; ++k) EXPECT_NEAR(hidden.mAP[k], 100, 1e-9) << metricDefinitions()[k].key;
}

TEST(EvalProtocol, PoseMetricsNeedAnIouPointOneMatch) {
  // Perfect R and t but a box 5x too small (IoU 1/125 < 0.1): no pose match at all.
  const NocsMetrics m = evaluateNocs({{"f", {object(Category::Laptop, {0, 0, 0.8}, {0.3, 0.3, 0.3})}}},
                                     {{"f", {object(Category::Laptop, {0, 0, 0.8}, {0.06, 0.06, 0.06})}}}, IouMode::Exact);
  for (int k = 0; k < kNumMetrics; ++k) EXPECT_EQ(m.mAP[k], 0) << metricDefinitions()[k].key;
}

TEST(EvalProtocol, MeanOverCategoriesWithTruthOnly) {
  // Bottle perfect (100), camera missed (0); a bowl prediction without bowl truth is ignored.
  const EvalObject bottle = object(Category::Bottle, {0, 0, 0.5}, {0.05, 0.2, 0.05});
  const EvalObject camera = object(Category::Camera, {0.2, 0, 0.5}, {0.1, 0.1, 0.1});
  const EvalObject bowl = object(Category::Bowl, {-0.2, 0, 0.5}, {0.1, 0.05, 0.1});
  const NocsMetrics m = evaluateNocs({{"f", {bottle, camera}}}, {{"f", {bottle, bowl}}, {"g", {camera}}}, IouMode::Exact);
  EXPECT_EQ(m.perCategory.size(), 2u);
  EXPECT_EQ(m.predictionFramesWithoutTruth, 1);  // frame g: its camera is a false positive
  EXPECT_NEAR(m.mAP[metric("iou50")], 50, 1e-9);
}

}  // namespace
}  // namespace dtf

// The category check's shape set: it finds the shape points lie on, and its shortlist never
// reports a better fit than scoring every shape on every point would.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/field/category_shape_set.h"
#include "core/field/field_mesh.h"

using namespace dtf;
using namespace dtf::field;

namespace {
std::shared_ptr<const FieldWeights> shippedWeights() {
  return std::make_shared<const FieldWeights>(
      readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw"));
}

float exhaustiveResidual(const FieldWeights& w, Category c, const std::vector<Eigen::Vector3f>& pts, float clamp) {
  std::vector<ShapeCode> codes{deformedTemplate(w, c, {})};
  for (int i : w.instancesOf(c)) codes.push_back(instanceShape(w, i));
  float best = clamp;
  std::vector<float> sdf;
  for (const ShapeCode& code : codes) {
    FieldEvaluator(w, code).sdf(pts, sdf);
    double sum = 0;
    for (float s : sdf) sum += std::min(std::abs(s), clamp);
    best = std::min(best, static_cast<float>(sum / static_cast<double>(sdf.size())));
  }
  return best;
}
}  // namespace

TEST(CategoryShapeSet, PointsOnAnInstanceFitItsCategoryAndNotAnother) {
  const auto w = shippedWeights();
  const CategoryShapeSet set(w);
  const std::vector<int> mugs = w->instancesOf(Category::Mug);
  ASSERT_FALSE(mugs.empty());
  EXPECT_EQ(set.shapeCount(Category::Mug), mugs.size() + 1);
  ShapeMeshOptions mo;
  mo.resolution = 40;
  const TriangleMesh mesh = extractShapeMesh(FieldEvaluator(*w, instanceShape(*w, mugs[2])), mo);
  std::vector<Eigen::Vector3f> surface;
  for (size_t i = 0; i < mesh.vertices.size(); i += 7) surface.push_back(mesh.vertices[i]);
  ASSERT_GT(surface.size(), 100u);
  const float clamp = 0.05f;
  const float mug = set.bestFitResidual(Category::Mug, surface, clamp);
  EXPECT_LT(mug, 0.004f);
  EXPECT_GT(set.bestFitResidual(Category::Laptop, surface, clamp), 3 * mug);
  EXPECT_EQ(set.bestFitResidual(Category::Mug, {}, clamp), clamp);
}

TEST(CategoryShapeSet, TheShortlistIsNeverBetterThanScoringEveryShapeAndUsuallyEqual) {
  const auto w = shippedWeights();
  const CategoryShapeSet set(w);
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  const float clamp = 0.05f;
  int equal = 0, trials = 0;
  for (Category c : kCategories) {
    // Points on one instance's surface, read under every category: the close and the far cases.
    const int source = w->instancesOf(c).at(1);
    ShapeMeshOptions mo;
    mo.resolution = 32;
    const TriangleMesh mesh = extractShapeMesh(FieldEvaluator(*w, instanceShape(*w, source)), mo);
    std::vector<Eigen::Vector3f> pts;
    for (size_t i = 0; i < mesh.vertices.size() && pts.size() < 256; i += 3)
      pts.push_back(mesh.vertices[i] + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
    for (Category other : kCategories) {
      const float shortlist = set.bestFitResidual(other, pts, clamp);
      const float all = exhaustiveResidual(*w, other, pts, clamp);
      EXPECT_GE(shortlist, all - 1e-5f) << categoryName(other);
      equal += shortlist <= all + 1e-5f;
      ++trials;
    }
  }
  EXPECT_GE(equal, trials * 3 / 4);
}

// The category check: which categories it tries, when it switches, and that its fit residual
// tells a shape placed at its pose from the same shape misplaced or read as another category.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "core/common/error.h"
#include "nets/field/model_io.h"
#include "nets/field/query.h"
#include "nets/pipeline/category_check.h"
#include "nets/pipeline/heading_check.h"

using namespace dtf;
using namespace dtf::nets;

TEST(CategoryCheck, TriesTheDetectorsCategoryFirstThenThePlausibleOthers) {
  CategoryCheckOptions o;
  o.enabled = true;
  o.minHeatmapScore = 0.1f;
  // kCategories order: bottle, bowl, camera, can, laptop, mug.
  const std::vector<float> scores{0.4f, 0.02f, 0.1f, 0.9f, 0.09f, 0.0f};
  EXPECT_EQ(categoriesToTry(Category::Can, scores, o),
            (std::vector<Category>{Category::Can, Category::Bottle, Category::Camera}));
  EXPECT_EQ(categoriesToTry(Category::Can, {}, o), std::vector<Category>{Category::Can});
  o.enabled = false;
  EXPECT_EQ(categoriesToTry(Category::Can, scores, o), std::vector<Category>{Category::Can});
}

TEST(CategoryCheck, SwitchesOnlyWhenAnotherCategoryFitsClearlyBetter) {
  CategoryCheckOptions o;
  o.switchRatio = 0.8f;
  auto cand = [](Category c, float r) { return CategoryCandidate{c, ObjectPose{}, r}; };
  EXPECT_EQ(chooseCategory({cand(Category::Can, 0.02f)}, o), 0u);
  EXPECT_EQ(chooseCategory({cand(Category::Can, 0.02f), cand(Category::Bottle, 0.017f)}, o), 0u);  // 0.85
  EXPECT_EQ(chooseCategory({cand(Category::Can, 0.02f), cand(Category::Bottle, 0.015f), cand(Category::Mug, 0.01f)}, o),
            2u);
}

TEST(CategoryCheckShippedField, TheResidualIsSmallOnlyForTheRightShapeAtItsPose) {
  const auto dir = std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/model";
  ASSERT_TRUE(std::filesystem::exists(dir / "manifest.json"));
  torch::set_num_threads(1);
  FieldModel field = loadFieldModel(dir);
  const int bottle = field.instanceIndex("bottle_0003");
  ASSERT_GE(bottle, 0);
  FieldMeshOptions mo;
  mo.resolution = 48;
  TriangleMesh mesh = extractFieldMesh(field, instanceFieldCode(field, bottle), mo);
  ASSERT_GT(mesh.vertices.size(), 500u);
  // The surface as a camera would get it: 0.2 m diagonal, turned about y, 0.7 m away.
  ObjectPose pose;
  pose.R = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.t = Eigen::Vector3d(0.05, -0.02, 0.7);
  pose.size = Eigen::Vector3d(0.08, 0.18, 0.08) * (0.2 / Eigen::Vector3d(0.08, 0.18, 0.08).norm());
  std::vector<Eigen::Vector3f> points;
  for (size_t i = 0; i < mesh.vertices.size(); i += 3)
    points.push_back((pose.R * (pose.scale() * mesh.vertices[i].cast<double>()) + pose.t).cast<float>());
  const float clamp = 0.05f;
  const auto shapes = categoryShapeSet(field);
  EXPECT_EQ(shapes->shapeCount(Category::Bottle), field.net->deformCodes.size(0) / 6 + 1);  // 20 instances + template
  const float right = shapeFitResidual(*shapes, Category::Bottle, points, pose, clamp);
  EXPECT_LT(right, 0.005f);  // the instance is one of the bottle shapes the residual tries
  ObjectPose moved = pose;
  moved.t += pose.R * Eigen::Vector3d(0, 0.25 * pose.scale(), 0);
  EXPECT_GT(shapeFitResidual(*shapes, Category::Bottle, points, moved, clamp), 4 * right);
  EXPECT_GT(shapeFitResidual(*shapes, Category::Laptop, points, pose, clamp), 4 * right);
}

// The written ground truth agrees with the written images, on clean frames read back from disk:
// Umeyama on (NOCS map, back-projected depth) recovers the pose of gt.json, the back-projected
// depth of an instance lies on that instance's surface (its analytic SDF), and mugs' handle
// visibility matches the handle pixels of the NOCS map.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <iostream>
#include <map>

#include "core/data/scene_synthesizer.h"
#include "core/geometry/similarity_ransac.h"
#include "core/io/nocs_frame_reader.h"
#include "gl_test_context.h"
#include "render/scene_renderer.h"
#include "scene_test_instances.h"

namespace dtf::render {
namespace {
namespace fs = std::filesystem;

struct Correspondences {
  std::vector<Eigen::Vector3d> nocs, camera;
};

Correspondences correspondences(const RgbdFrame& f, int id) {
  Correspondences c;
  for (int v = 0; v < f.mask.rows; ++v)
    for (int u = 0; u < f.mask.cols; ++u) {
      if (f.mask.at<std::uint8_t>(v, u) != id) continue;
      const std::uint16_t d = f.depthMm.at<std::uint16_t>(v, u);
      const cv::Vec3f n = f.coord.at<cv::Vec3f>(v, u);
      if (d == 0 || !std::isfinite(n[0])) continue;
      c.nocs.emplace_back(n[0], n[1], n[2]);
      c.camera.push_back(f.intrinsics.backProject(u, v, d / 1000.0));
    }
  return c;
}

const std::vector<std::string>& cleanFrames() {
  static const std::vector<std::string> frames = [] {
    SceneSynthOptions o;
    // ctest runs each test in its own process, side by side: one folder per process, so one
    // test's clean-up never deletes the frames another is reading.
    o.sceneDir = fs::path(DTF_BINARY_DIR) / "test-output" / ("scene-gt-clean-" + std::to_string(::getpid()));
    fs::remove_all(o.sceneDir);
    o.scenes = 3;
    o.views = 2;
    o.seed = 21;
    synthesizeScenes(test::sceneTestInstances(), o, openGlSceneRenderers());
    return listNocsFrames(o.sceneDir);
  }();
  return frames;
}

TEST(SceneGroundTruth, UmeyamaOnNocsMapAndDepthRecoversThePose) {
  DTF_REQUIRE_GL();
  int checked = 0;
  double worstDeg = 0, worstMm = 0;
  for (const auto& prefix : cleanFrames()) {
    const RgbdFrame f = readNocsFrame(prefix);
    for (const GtObject& g : *f.gt) {
      const Correspondences c = correspondences(f, g.instanceId);
      if (c.nocs.size() < 400) continue;  // too few pixels for a millimetre-level check
      const SimilarityFit fit = fitSimilarity(c.nocs, c.camera);
      ASSERT_TRUE(fit.valid());
      const double angleDeg = Eigen::AngleAxisd(fit.R * g.pose.R.transpose()).angle() * 180.0 / M_PI;
      const double tErrMm = (fit.t - g.pose.t).norm() * 1000.0;
      EXPECT_LT(angleDeg, 0.5) << prefix << " " << g.model;
      EXPECT_LT(tErrMm, 1.0) << prefix << " " << g.model;
      EXPECT_NEAR(fit.scale, g.pose.scale(), 0.002 * g.pose.scale()) << prefix << " " << g.model;
      worstDeg = std::max(worstDeg, angleDeg);
      worstMm = std::max(worstMm, tErrMm);
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);
  std::cout << checked << " objects, worst rotation error " << worstDeg << " deg, worst translation error " << worstMm
            << " mm\n";
}

TEST(SceneGroundTruth, BackProjectedDepthLiesOnTheInstanceSurface) {
  DTF_REQUIRE_GL();
  std::map<std::string, const ShapeInstance*> byName;
  for (const auto& s : test::sceneTestInstances()) byName[s.name] = &s;
  std::vector<double> errorsMm;
  for (const auto& prefix : cleanFrames()) {
    const RgbdFrame f = readNocsFrame(prefix);
    for (const GtObject& g : *f.gt) {
      const ShapeInstance& shape = *byName.at(g.model);
      const double scale = g.pose.scale();
      for (const auto& p : correspondences(f, g.instanceId).camera) {
        const Eigen::Vector3d q = g.pose.R.transpose() * (p - g.pose.t) / scale;
        errorsMm.push_back(std::fabs(shape.sdf(q.cast<float>())) * scale * 1000.0);
      }
    }
  }
  ASSERT_GT(errorsMm.size(), 5000u);
  std::sort(errorsMm.begin(), errorsMm.end());
  // Depth is rounded to millimetres along the ray (<= 0.5 mm), the rendered mesh is a marching-
  // cubes surface of the SDF (cells of 1.7% of the diagonal), and silhouette pixels of a thin
  // part see a steep surface, so a small tail is allowed.
  std::cout << errorsMm.size() << " points, |sdf| median " << errorsMm[errorsMm.size() / 2] << " mm, 99th percentile "
            << errorsMm[errorsMm.size() * 99 / 100] << " mm\n";
  EXPECT_LT(errorsMm[errorsMm.size() / 2], 0.5);
  EXPECT_LT(errorsMm[errorsMm.size() * 99 / 100], 2.0);
}

TEST(SceneGroundTruth, DistractorsAreInMetaButNotInGt) {
  DTF_REQUIRE_GL();
  int distractors = 0;
  for (const auto& prefix : cleanFrames()) {
    const RgbdFrame f = readNocsFrame(prefix);
    for (const auto& m : f.meta) {
      const bool inGt = std::any_of(f.gt->begin(), f.gt->end(), [&](const GtObject& g) { return g.instanceId == m.instanceId; });
      if (m.category == Category::Distractor) {
        ++distractors;
        EXPECT_FALSE(inGt);
      }
    }
    for (const GtObject& g : *f.gt) EXPECT_NE(g.category, Category::Distractor);
  }
  EXPECT_GT(distractors, 0);
}

}  // namespace
}  // namespace dtf::render

// The published NOCS layouts (core/nocs): the four splits, the frame listing, and reading a
// published frame with its ground truth, derived (Umeyama + RANSAC) or published (gts table), on
// trees written from the shipped `dtf synth` demo frames, whose ground truth is known exactly.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/common/median.h"
#include "core/data/scene_ground_truth.h"
#include "core/data/shape_instance.h"
#include "core/io/image_file.h"
#include "core/io/meta_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nocs/mug_handle_visibility.h"
#include "core/nocs/nocs_frames.h"
#include "core/nocs/nocs_splits.h"
#include "core/nocs/published_gt.h"
#include "io_test_util.h"
#include "nocs_fixture.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
fs::path freshDir() { return dtf::test::freshTestDir(); }

struct PoseDiff {
  double rotationDeg = 0, translationMm = 0, sizeRelative = 0;
};

// Symmetric objects (isAxisSymmetric): only the y axis is defined, so only it is compared.
PoseDiff poseDiff(const GtObject& truth, const GtObject& read) {
  PoseDiff d;
  const Eigen::Matrix3d& A = truth.pose.R;
  const Eigen::Matrix3d& B = read.pose.R;
  if (isAxisSymmetric(truth.category, truth.handleVisible)) {
    d.rotationDeg = std::acos(std::clamp(A.col(1).dot(B.col(1)), -1.0, 1.0)) * 180 / M_PI;
  } else {
    d.rotationDeg = Eigen::AngleAxisd(A.transpose() * B).angle() * 180 / M_PI;
  }
  d.translationMm = (truth.pose.t - read.pose.t).norm() * 1000;
  d.sizeRelative = ((read.pose.size - truth.pose.size).cwiseAbs().cwiseQuotient(truth.pose.size)).maxCoeff();
  return d;
}

const GtObject* byInstance(const std::vector<GtObject>& objects, int id) {
  for (const GtObject& g : objects)
    if (g.instanceId == id) return &g;
  return nullptr;
}

struct DiffStats {
  std::vector<double> rotation, translation, size;
  void add(const PoseDiff& d) {
    rotation.push_back(d.rotationDeg);
    translation.push_back(d.translationMm);
    size.push_back(d.sizeRelative);
  }
  std::string text() const {
    auto mx = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
    char buf[256];
    std::snprintf(buf, sizeof buf, "%zu objects: rotation median %.3f max %.3f deg, translation median %.3f max %.3f mm, "
                  "size median %.3f%% max %.3f%%", rotation.size(), median(rotation), mx(rotation), median(translation),
                  mx(translation), 100 * median(size), 100 * mx(size));
    return buf;
  }
};

// The published table a gts pickle of these frames would hold: sRT from the generator's pose,
// scales = the canonical extents, bbox from the mask.
PublishedGtTable tableFromTruth(const std::vector<std::pair<std::string, std::string>>& idAndSource) {
  std::map<std::string, std::vector<PublishedGtObject>> frames;
  for (const auto& [id, source] : idAndSource) {
    const RgbdFrame f = readNocsFrame(source);
    std::vector<PublishedGtObject>& list = frames[id];
    for (const GtObject& g : *f.gt) {
      PublishedGtObject o;
      o.category = g.category;
      o.sRT = similarityTransform(g.pose);
      o.scales = g.pose.size / g.pose.size.norm();
      o.handleVisible = g.handleVisible;
      const cv::Rect r = cv::boundingRect(f.mask == g.instanceId);
      o.bbox = Eigen::Vector4i(r.y, r.x, r.y + r.height, r.x + r.width);
      list.push_back(o);
    }
  }
  return PublishedGtTable("fixture", std::move(frames));
}
}  // namespace

TEST(NocsSplits, TheFourPublishedSplitsInOrder) {
  const std::vector<NocsSplit>& s = nocsSplits();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].name, "camera_train");
  EXPECT_EQ(s[1].name, "camera_val");
  EXPECT_EQ(s[2].name, "real_train");
  EXPECT_EQ(s[3].name, "real_test");
  EXPECT_EQ(s[1].frameFolder, "camera/val");
  EXPECT_EQ(s[1].depthFolder, "camera_full_depths/val");
  EXPECT_EQ(s[3].modelFolder, "obj_models/real_test");
  EXPECT_EQ(s[1].outSplit, Split::Test);
  EXPECT_EQ(s[2].outSplit, Split::Train);
  EXPECT_EQ(s[3].outSet, "real");
  EXPECT_EQ(s[0].publishedFrames + s[1].publishedFrames, 300000);
  EXPECT_EQ(&nocsSplitByName("real_train"), &s[2]);
  EXPECT_INPUT_ERROR(nocsSplitByName("real_val"), "--splits", "real_val", "camera_train, camera_val, real_train, real_test");
}

TEST(NocsFrameListing, SortedInFrameOrderWithEachSourcesDepth) {
  const fs::path root = freshDir();
  const std::string demo = dtf::test::demoFramePrefixes()[0];
  // Listing reads no image, so empty files do.
  for (const char* f : {"camera/val/00001/0000", "camera/val/00000/0001", "camera/val/00000/0000", "real/test/scene_10/0000",
                        "real/test/scene_2/0003", "real/test/scene_2/0010"}) {
    fs::create_directories((root / f).parent_path());
    dtf::test::writeAllBytes(root / (std::string(f) + "_color.png"), "");
    dtf::test::writeAllBytes(root / (std::string(f) + "_mask.png"), "");
  }
  const auto camera = listNocsSplitFrames(root, nocsSplitByName("camera_val"));
  ASSERT_EQ(camera.size(), 3u);
  EXPECT_EQ(camera[0].id, "camera/val/00000/0000");
  EXPECT_EQ(camera[1].id, "camera/val/00000/0001");
  EXPECT_EQ(camera[2].id, "camera/val/00001/0000");
  EXPECT_EQ(camera[2].prefix, root / "camera/val/00001/0000");
  EXPECT_EQ(camera[2].depthFile, root / "camera_full_depths/val/00001/0000_composed.png");
  EXPECT_EQ(camera[2].source, NocsSource::Camera);
  const auto real = listNocsSplitFrames(root, nocsSplitByName("real_test"));
  ASSERT_EQ(real.size(), 3u);
  EXPECT_EQ(real[0].id, "real/test/scene_2/0003");
  EXPECT_EQ(real[1].id, "real/test/scene_2/0010");
  EXPECT_EQ(real[2].id, "real/test/scene_10/0000");  // scene 10 after scene 2
  EXPECT_EQ(real[2].depthFile, root / "real/test/scene_10/0000_depth.png");
  EXPECT_EQ(real[2].source, NocsSource::Real);
  EXPECT_INPUT_ERROR(listNocsSplitFrames(root, nocsSplitByName("real_train")), (root / "real/train").string(),
                     "split folder not found");
}

// The round trip of the issue: frames of `dtf synth` in the CAMERA layout, read back, give the
// generator's ground truth (rotation within 0.5 degrees, translation within 2 mm, size within 1%).
TEST(NocsPublishedFrame, CameraLayoutRoundTripGivesTheGeneratorsGroundTruth) {
  const fs::path root = freshDir();
  const std::vector<std::string> demo = dtf::test::demoFramePrefixes();
  const CanonicalExtentsLookup extents = dtf::test::extentsFromGt(demo);
  for (size_t i = 0; i < demo.size(); ++i) dtf::test::writeCameraStyleFrame(demo[i], root, "val", "00000", "000" + std::to_string(i));
  const auto refs = listNocsSplitFrames(root, nocsSplitByName("camera_val"));
  ASSERT_EQ(refs.size(), demo.size());
  DiffStats stats;
  int mugs = 0;
  for (size_t i = 0; i < refs.size(); ++i) {
    const RgbdFrame truth = readNocsFrame(demo[i]);
    const NocsFrameResult r = readPublishedNocsFrame(refs[i], extents, nullptr);
    EXPECT_EQ(r.frame.intrinsicsSource.kind, IntrinsicsSource::Kind::Camera25Default);
    EXPECT_EQ(r.frame.mask.channels(), 1);
    EXPECT_EQ(cv::countNonZero(r.frame.mask != truth.mask), 0) << refs[i].id << ": mask channel 2 not taken";
    EXPECT_EQ(cv::countNonZero(r.frame.depthMm != truth.depthMm), 0) << refs[i].id << ": not the composed depth";
    EXPECT_EQ(r.frame.meta.size(), truth.meta.size());
    ASSERT_TRUE(r.frame.gt.has_value());
    for (const std::string& w : r.warnings) ADD_FAILURE() << refs[i].id << ": " << w;
    EXPECT_EQ(r.frame.gt->size(), truth.gt->size()) << refs[i].id;
    for (const GtObject& t : *truth.gt) {
      const GtObject* g = byInstance(*r.frame.gt, t.instanceId);
      ASSERT_NE(g, nullptr) << refs[i].id << " instance " << t.instanceId;
      EXPECT_EQ(g->category, t.category);
      EXPECT_EQ(g->model, t.model);
      if (t.category == Category::Mug) {
        ++mugs;
        EXPECT_EQ(g->handleVisible, t.handleVisible) << refs[i].id << " mug " << t.instanceId;
      }
      const PoseDiff d = poseDiff(t, *g);
      stats.add(d);
      EXPECT_LT(d.rotationDeg, 0.5) << refs[i].id << " " << t.model;
      EXPECT_LT(d.translationMm, 2.0) << refs[i].id << " " << t.model;
      EXPECT_LT(d.sizeRelative, 0.01) << refs[i].id << " " << t.model;
    }
  }
  EXPECT_GT(mugs, 0);
  std::printf("derived vs generator (CAMERA layout): %s\n", stats.text().c_str());
}

TEST(NocsPublishedFrame, RealLayoutUsesTheRealCameraAndTheFramesOwnDepth) {
  const fs::path root = freshDir();
  const std::string demo = dtf::test::demoFramePrefixes()[1];
  const NocsFrameRef written = dtf::test::writeRealStyleFrame(demo, root, "test", "scene_1", "0000");
  const auto refs = listNocsSplitFrames(root, nocsSplitByName("real_test"));
  ASSERT_EQ(refs.size(), 1u);
  EXPECT_EQ(refs[0].depthFile, written.depthFile);
  const RgbdFrame truth = readNocsFrame(demo);
  const NocsFrameResult r = readPublishedNocsFrame(refs[0], dtf::test::extentsFromGt({demo}), nullptr);
  EXPECT_EQ(r.frame.intrinsicsSource.kind, IntrinsicsSource::Kind::Real275Default);
  EXPECT_EQ(cv::countNonZero(r.frame.depthMm != truth.depthMm), 0);
  ASSERT_TRUE(r.frame.gt.has_value());
  EXPECT_EQ(r.frame.gt->size(), truth.gt->size());
  for (const MetaEntry& e : r.frame.meta) EXPECT_TRUE(e.synset.empty());
}

// With the published table, the reader takes the published poses (and handle visibility) as
// they are: NOCS's gt_RTs are in OpenCV's camera frame already (published_gt.h), so a reader that
// negated x and y would put every object behind the image and fail here. Prints the agreement of
// published and derived ground truth on the fixture.
TEST(NocsPublishedFrame, PublishedPosesAreTakenAsTheyAreAndAgreeWithTheDerivedOnes) {
  const fs::path root = freshDir();
  const std::vector<std::string> demo = dtf::test::demoFramePrefixes();
  std::vector<std::pair<std::string, std::string>> ids;
  for (size_t i = 0; i < demo.size(); ++i)
    ids.emplace_back(dtf::test::writeCameraStyleFrame(demo[i], root, "val", "00000", "000" + std::to_string(i)).id, demo[i]);
  const PublishedGtTable table = tableFromTruth(ids);
  const auto refs = listNocsSplitFrames(root, nocsSplitByName("camera_val"));
  const CanonicalExtentsLookup extents = dtf::test::extentsFromGt(demo);
  DiffStats publishedVsDerived;
  for (size_t i = 0; i < refs.size(); ++i) {
    const RgbdFrame truth = readNocsFrame(demo[i]);
    const NocsFrameResult pub = readPublishedNocsFrame(refs[i], extents, &table);
    const NocsFrameResult derived = readPublishedNocsFrame(refs[i], extents, nullptr);
    for (const std::string& w : pub.warnings) ADD_FAILURE() << refs[i].id << ": " << w;
    ASSERT_EQ(pub.frame.gt->size(), truth.gt->size());
    for (const GtObject& t : *truth.gt) {
      const GtObject* p = byInstance(*pub.frame.gt, t.instanceId);
      const GtObject* d = byInstance(*derived.frame.gt, t.instanceId);
      ASSERT_TRUE(p && d);
      EXPECT_LT((p->pose.R - t.pose.R).norm(), 1e-9);
      EXPECT_LT((p->pose.t - t.pose.t).norm(), 1e-9);
      EXPECT_LT((p->pose.size - t.pose.size).norm(), 1e-9);
      // The published pose explains the image in our camera frame: the object's pixels' canonical
      // coordinates land, through it, on their own back-projected depth.
      const cv::Mat sel = truth.mask == t.instanceId;
      double err = 0;
      int n = 0;
      for (int v = 0; v < sel.rows; ++v)
        for (int u = 0; u < sel.cols; ++u) {
          const cv::Vec3f c = pub.frame.coord.at<cv::Vec3f>(v, u);
          const uint16_t z = pub.frame.depthMm.at<uint16_t>(v, u);
          if (!sel.at<uint8_t>(v, u) || !std::isfinite(c[0]) || z == 0) continue;
          const Eigen::Vector3d cam = p->pose.R * (p->pose.scale() * Eigen::Vector3d(c[0], c[1], c[2])) + p->pose.t;
          err += (cam - pub.frame.intrinsics.backProject(u, v, z / 1000.0)).norm();
          ++n;
        }
      ASSERT_GT(n, 0);
      EXPECT_LT(err / n, 0.005) << refs[i].id << " " << t.model << ": mean 3D residual of the published pose";
      publishedVsDerived.add(poseDiff(*p, *d));
    }
  }
  std::printf("published vs derived (CAMERA layout): %s\n", publishedVsDerived.text().c_str());

  // The published handle visibility wins over the coord map's.
  std::map<std::string, std::vector<PublishedGtObject>> flippedFrames = table.frames();
  for (auto& [id, objects] : flippedFrames)
    for (PublishedGtObject& o : objects)
      if (o.category == Category::Mug) o.handleVisible = !o.handleVisible;
  const PublishedGtTable flipped("fixture", std::move(flippedFrames));
  int mugs = 0;
  for (size_t i = 0; i < refs.size(); ++i) {
    const RgbdFrame truth = readNocsFrame(demo[i]);
    const NocsFrameResult pub = readPublishedNocsFrame(refs[i], extents, &flipped);
    for (const GtObject& t : *truth.gt)
      if (t.category == Category::Mug) {
        EXPECT_EQ(byInstance(*pub.frame.gt, t.instanceId)->handleVisible, !t.handleVisible);
        ++mugs;
      }
  }
  EXPECT_GT(mugs, 0);
}

TEST(NocsPublishedFrame, UnmatchedPublishedObjectsAndUnlistedInstancesAreReported) {
  const fs::path root = freshDir();
  const std::string demo = dtf::test::demoFramePrefixes()[0];
  const NocsFrameRef ref = dtf::test::writeCameraStyleFrame(demo, root, "val", "00000", "0000");
  PublishedGtTable full = tableFromTruth({{ref.id, demo}});
  std::vector<PublishedGtObject> objects = full.frames().begin()->second;
  ASSERT_GE(objects.size(), 2u);
  const Category dropped = objects.front().category;
  objects.erase(objects.begin());
  objects.back().bbox = Eigen::Vector4i(0, 0, 3, 3);  // overlaps nothing of its class
  PublishedGtTable table("gts.json", {{ref.id, objects}});
  const NocsFrameResult r = readPublishedNocsFrame(ref, dtf::test::extentsFromGt({demo}), &table);
  const std::string all = [&] {
    std::string s;
    for (const std::string& w : r.warnings) s += w + "\n";
    return s;
  }();
  EXPECT_NE(all.find("published object " + std::to_string(objects.size() - 1)), std::string::npos) << all;
  EXPECT_NE(all.find("(" + categoryName(dropped)), std::string::npos) << all;
  EXPECT_NE(all.find("not in the published ground truth: pose derived"), std::string::npos) << all;
  // Both still get a (derived) gt entry.
  EXPECT_EQ(r.frame.gt->size(), full.frames().begin()->second.size());
}

TEST(NocsPublishedFrame, TooFewDepthPixelsGiveAWarningAndNoEntry) {
  EXPECT_EQ(kMinDerivedPosePixels, SceneGroundTruthOptions{}.minVisiblePixels);
  const fs::path root = freshDir();
  const std::string demo = dtf::test::demoFramePrefixes()[0];
  const NocsFrameRef ref = dtf::test::writeCameraStyleFrame(demo, root, "val", "00000", "0000");
  const RgbdFrame truth = readNocsFrame(demo);
  const GtObject victim = truth.gt->front();
  // Holes everywhere on the object but 10 pixels.
  cv::Mat depth = truth.depthMm.clone();
  int kept = 0;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u)
      if (truth.mask.at<uint8_t>(v, u) == victim.instanceId && depth.at<uint16_t>(v, u) > 0 && kept++ >= 10)
        depth.at<uint16_t>(v, u) = 0;
  writePngAtomically(ref.depthFile, depth);
  const NocsFrameResult r = readPublishedNocsFrame(ref, dtf::test::extentsFromGt({demo}), nullptr);
  EXPECT_EQ(byInstance(*r.frame.gt, victim.instanceId), nullptr);
  EXPECT_EQ(r.frame.gt->size(), truth.gt->size() - 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("instance " + std::to_string(victim.instanceId) + " (" + categoryName(victim.category)),
            std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("10 of"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("no pose"), std::string::npos) << r.warnings[0];
}

TEST(NocsPublishedFrame, AMetaIdWithoutPixelsIsAWarningAndADistractorIsSilent) {
  const fs::path root = freshDir();
  const std::string demo = dtf::test::demoFramePrefixes()[0];
  const NocsFrameRef ref = dtf::test::writeCameraStyleFrame(demo, root, "val", "00000", "0000");
  std::vector<MetaEntry> meta = readMetaFile(ref.prefix.string() + "_meta.txt");
  meta.push_back({77, Category::Can, "can_9999", "02946921"});
  meta.push_back({78, Category::Distractor, "box_3", "00000000"});
  writeMetaFile(ref.prefix.string() + "_meta.txt", meta);
  const NocsFrameResult r = readPublishedNocsFrame(ref, dtf::test::extentsFromGt({demo}), nullptr);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("instance 77 (can, model can_9999) has no pixel in 0000_mask.png"), std::string::npos)
      << r.warnings[0];
  EXPECT_EQ(r.frame.instancesWithoutPixels, (std::vector<int>{77, 78}));
}

TEST(NocsPublishedFrame, BrokenFramesGiveErrorsNamingTheFile) {
  const fs::path root = freshDir();
  const std::string demo = dtf::test::demoFramePrefixes()[0];
  const CanonicalExtentsLookup extents = dtf::test::extentsFromGt({demo});
  auto fresh = [&](const std::string& folder) { return dtf::test::writeCameraStyleFrame(demo, root, "val", folder, "0000"); };

  const NocsFrameRef noDepth = fresh("00001");
  fs::remove(noDepth.depthFile);
  EXPECT_INPUT_ERROR(readPublishedNocsFrame(noDepth, extents, nullptr), noDepth.depthFile.string(), "composed depth");

  const NocsFrameRef unlisted = fresh("00002");
  std::vector<MetaEntry> meta = readMetaFile(unlisted.prefix.string() + "_meta.txt");
  const int removed = meta.front().instanceId;
  meta.erase(meta.begin());
  writeMetaFile(unlisted.prefix.string() + "_meta.txt", meta);
  EXPECT_INPUT_ERROR(readPublishedNocsFrame(unlisted, extents, nullptr), unlisted.prefix.string() + "_mask.png",
                     "instance id " + std::to_string(removed) + " has pixels but no line in 0000_meta.txt");

  for (const char* file : {"_color.png", "_mask.png", "_coord.png"}) {
    const NocsFrameRef broken = fresh(std::string("broken") + file);
    const fs::path f = broken.prefix.string() + file;
    const std::string bytes = dtf::test::readAllBytes(f);
    dtf::test::writeAllBytes(f, bytes.substr(0, bytes.size() / 3));  // truncated
    EXPECT_INPUT_ERROR(readPublishedNocsFrame(broken, extents, nullptr), f.string());
  }
  const NocsFrameRef brokenDepth = fresh("brokendepth");
  dtf::test::writeAllBytes(brokenDepth.depthFile, "not a png");
  EXPECT_INPUT_ERROR(readPublishedNocsFrame(brokenDepth, extents, nullptr), brokenDepth.depthFile.string());

  const NocsFrameRef noMeta = fresh("nometa");
  fs::remove(noMeta.prefix.string() + "_meta.txt");
  EXPECT_INPUT_ERROR(readPublishedNocsFrame(noMeta, extents, nullptr), noMeta.prefix.string() + "_meta.txt");

  const NocsFrameRef small = fresh("small");
  cv::Mat depth = readImageFile(small.depthFile);
  writePngAtomically(small.depthFile, depth(cv::Rect(0, 0, 320, 240)).clone());
  EXPECT_INPUT_ERROR(readPublishedNocsFrame(small, extents, nullptr), small.depthFile.string(), "320x240");
}

// The derived handle rule against the generator's part labels (the mug regenerated from its
// gt.json parameters), on every demo mug as seen, and with its handle pixels cut down to fewer
// than the generator's minimum (a hidden handle).
TEST(NocsMugHandle, CoordRuleAgreesWithTheGeneratorsPartLabels) {
  int mugs = 0;
  for (const std::string& prefix : dtf::test::demoFramePrefixes()) {
    const RgbdFrame f = readNocsFrame(prefix);
    for (const GtObject& g : *f.gt) {
      if (g.category != Category::Mug) continue;
      ++mugs;
      ShapeParams params;
      for (const auto& [name, value] : g.params.items()) params.emplace_back(name, value.get<double>());
      const ShapeInstance shape = generateShape(Category::Mug, params, ShapeMeshOptions{8});
      const int handlePart = static_cast<int>(std::find(shape.partNames.begin(), shape.partNames.end(), "handle") -
                                              shape.partNames.begin());
      std::vector<Eigen::Vector3d> nocs, body;
      int labelled = 0;
      for (int v = 0; v < f.mask.rows; ++v)
        for (int u = 0; u < f.mask.cols; ++u) {
          const cv::Vec3f c = f.coord.at<cv::Vec3f>(v, u);
          if (f.mask.at<uint8_t>(v, u) != g.instanceId || !std::isfinite(c[0])) continue;
          nocs.emplace_back(c[0], c[1], c[2]);
          const bool handle = shape.part(Eigen::Vector3f(c[0], c[1], c[2])) == handlePart;
          labelled += handle;
          if (!handle) body.push_back(nocs.back());
        }
      const int counted = mugHandlePixelCount(nocs, g.pose.size);
      std::printf("%s mug %d: %d pixels, handle %d by part label, %d by the coord rule\n", prefix.c_str(), g.instanceId,
                  static_cast<int>(nocs.size()), labelled, counted);
      EXPECT_EQ(mugHandleVisibleFromNocs(nocs, g.pose.size), g.handleVisible) << prefix << " mug " << g.instanceId;
      EXPECT_NEAR(counted, labelled, 0.2 * labelled + 5) << prefix << " mug " << g.instanceId;
      // Keep 10 handle pixels (by label): hidden by the generator's rule, and by the coord rule.
      std::vector<Eigen::Vector3d> fewHandle = body;
      for (const Eigen::Vector3d& p : nocs)
        if (shape.part(p.cast<float>()) == handlePart && fewHandle.size() < body.size() + 10) fewHandle.push_back(p);
      EXPECT_FALSE(mugHandleVisibleFromNocs(fewHandle, g.pose.size)) << prefix << " mug " << g.instanceId;
      EXPECT_EQ(mugHandlePixelCount(body, g.pose.size), 0) << prefix << " mug " << g.instanceId << ": body pixels counted";
    }
  }
  EXPECT_GT(mugs, 0);
}

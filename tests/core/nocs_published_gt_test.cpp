// The published NOCS ground truth: a gts pickle as the NOCS code writes it -> scripts/
// nocs_gts_to_json.py -> readPublishedGtTable, and the table reader's bad inputs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nocs/nocs_frames.h"
#include "core/nocs/published_gt.h"
#include "io_test_util.h"
#include "nocs_fixture.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
// Debian's interpreter, which has python3-numpy (scripts/debian-packages.txt); a python3 earlier on
// PATH (pyenv, a virtualenv) may not.
std::string python() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string converter() { return std::string(DTF_SOURCE_DIR) + "/scripts/nocs_gts_to_json.py"; }

// A known pose: a turn of 30 degrees about z and 60 about y, at (0.1, -0.05, 0.8) m, scale 0.25.
Eigen::Matrix4d knownSRT() {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitY())).toRotationMatrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = 0.25 * R;
  m.topRightCorner<3, 1>() = Eigen::Vector3d(0.1, -0.05, 0.8);
  return m;
}

std::string pyMatrix(const Eigen::Matrix4d& m) {
  std::string s = "[";
  for (int r = 0; r < 4; ++r) {
    s += "[";
    for (int c = 0; c < 4; ++c) s += std::to_string(m(r, c)) + (c < 3 ? "," : "");
    s += r < 3 ? "]," : "]";
  }
  return s + "]";
}

void writeFile(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }

std::string errorOf(const fs::path& file) {
  try {
    readPublishedGtTable(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(NocsPublishedGt, PickleThroughTheConverterGivesTheTable) {
  const fs::path dir = dtf::test::freshTestDir();
  fs::create_directories(dir / "gts/real_test");
  fs::create_directories(dir / "gts/val");
  const Eigen::Matrix4d m = knownSRT();
  // Two frames as the NOCS result pickles hold them (plus a prediction field to be ignored),
  // protocol 2 as Python 2 wrote them.
  writeFile(dir / "make.py",
            "import numpy as np, pickle\n"
            "def save(path, d):\n"
            "    with open(path, 'wb') as f: pickle.dump(d, f, protocol=2)\n"
            "save('" + (dir / "gts/real_test/results_real_test_scene_1_0000.pkl").string() + "', {\n"
            "  'image_path': 'data/real/test/scene_1/0000',\n"
            "  'gt_class_ids': np.array([6, 1], dtype=np.int32),\n"
            "  'gt_bboxes': np.array([[10, 20, 110, 140], [200, 300, 260, 330]], dtype=np.int32),\n"
            "  'gt_RTs': np.array([" + pyMatrix(m) + ", np.eye(4).tolist()], dtype=np.float32),\n"
            "  'gt_scales': np.array([[0.6, 0.5, 0.62], [0.3, 0.9, 0.3]], dtype=np.float32),\n"
            "  'gt_handle_visibility': np.array([0, 1], dtype=np.int32),\n"
            "  'pred_class_ids': np.array([6])})\n"
            "save('" + (dir / "gts/val/results_val_00000_0003.pkl").string() + "', {\n"
            "  'image_path': '/data/nocs/camera/val/00000/0003',\n"
            "  'gt_class_ids': np.array([5]), 'gt_bboxes': np.array([[0, 0, 5, 5]]),\n"
            "  'gt_RTs': np.array([np.eye(4)]), 'gt_scales': np.array([[0.7, 0.1, 0.7]]),\n"
            "  'gt_handle_visibility': np.array([1])})\n");
  ASSERT_EQ(run(python() + " " + (dir / "make.py").string()), 0) << "python3 with numpy (python3-numpy) is needed";
  const fs::path json = dir / "gts.json";
  ASSERT_EQ(run(python() + " " + converter() + " --out " + json.string() + " " + (dir / "gts").string()), 0);

  const PublishedGtTable table = readPublishedGtTable(json);
  EXPECT_EQ(table.frameCount(), 2u);
  EXPECT_EQ(table.find("real/test/scene_1/0001"), nullptr);
  const auto* real = table.find("real/test/scene_1/0000");
  ASSERT_NE(real, nullptr);
  ASSERT_EQ(real->size(), 2u);
  const PublishedGtObject& mug = (*real)[0];
  EXPECT_EQ(mug.category, Category::Mug);
  EXPECT_EQ(mug.bbox, Eigen::Vector4i(10, 20, 110, 140));
  EXPECT_FALSE(mug.handleVisible);
  EXPECT_TRUE((*real)[1].handleVisible);
  // The pose as it is (OpenCV camera frame, no x/y negation): R, t and size = s * scales.
  const ObjectPose pose = mug.pose();
  EXPECT_LT((pose.R - m.topLeftCorner<3, 3>() / 0.25).norm(), 1e-5);
  EXPECT_LT((pose.t - Eigen::Vector3d(0.1, -0.05, 0.8)).norm(), 1e-6);
  EXPECT_LT((pose.size - 0.25 * Eigen::Vector3d(0.6, 0.5, 0.62)).norm(), 1e-6);
  const auto* camera = table.find("camera/val/00000/0003");
  ASSERT_NE(camera, nullptr);
  EXPECT_EQ((*camera)[0].category, Category::Laptop);
}

TEST(NocsPublishedGt, ConverterErrorsNameThePickle) {
  const fs::path dir = dtf::test::freshTestDir();
  const fs::path out = dir / "gts.json";
  auto convert = [&](const fs::path& input) {
    return run(python() + " " + converter() + " --out " + out.string() + " " + input.string() + " 2> " +
               (dir / "err.txt").string());
  };
  const fs::path broken = dir / "results_val_00000_0000.pkl";
  dtf::test::writeAllBytes(broken, "not a pickle");
  EXPECT_EQ(convert(broken), 1);
  EXPECT_NE(dtf::test::readAllBytes(dir / "err.txt").find(broken.string() + ": not a readable pickle"), std::string::npos);
  writeFile(dir / "make.py", "import numpy as np, pickle\npickle.dump({'image_path': 'data/camera/val/00000/0000', "
                             "'gt_class_ids': np.array([0])}, open('" + broken.string() + "', 'wb'), protocol=2)\n");
  ASSERT_EQ(run(python() + " " + (dir / "make.py").string()), 0);
  EXPECT_EQ(convert(broken), 1);
  EXPECT_NE(dtf::test::readAllBytes(dir / "err.txt").find(broken.string() + ": missing field 'gt_bboxes'"), std::string::npos)
      << dtf::test::readAllBytes(dir / "err.txt");
  fs::create_directories(dir / "empty");
  EXPECT_EQ(convert(dir / "empty"), 1);
  EXPECT_NE(dtf::test::readAllBytes(dir / "err.txt").find("no results_*.pkl"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST(NocsPublishedGt, BadTablesNameTheFileFrameAndObject) {
  const fs::path dir = dtf::test::freshTestDir();
  const std::string head = R"({"format": "dtf-nocs-gts", "version": 1, "frames": {"real/test/scene_1/0000": [)";
  const std::string good = R"({"class_id": 2, "bbox": [0, 0, 4, 4], "sRT": [1,0,0,0, 0,1,0,0, 0,0,1,1, 0,0,0,1], "scales": [0.6, 0.3, 0.6]})";
  writeFile(dir / "good.json", head + good + "]}}");
  EXPECT_EQ(readPublishedGtTable(dir / "good.json").frameCount(), 1u);
  struct Case { const char* name; std::string text; std::string expect; };
  const std::vector<Case> cases = {
      {"format.json", R"({"frames": {}})", "not a published ground-truth table"},
      {"version.json", R"({"format": "dtf-nocs-gts", "version": 7, "frames": {}})", "version 7"},
      {"class.json", head + R"({"class_id": 0, "bbox": [0,0,1,1], "sRT": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1], "scales": [1,1,1]}]}})",
       "frame real/test/scene_1/0000 object 0 field class_id"},
      {"srt.json", head + R"({"class_id": 1, "bbox": [0,0,1,1], "sRT": [1,0,0,0,0,1,0,0,0,0,1,0], "scales": [1,1,1]}]}})",
       "object 0 field sRT: must be an array of 16 numbers"},
      {"shear.json", head + R"({"class_id": 1, "bbox": [0,0,1,1], "sRT": [1,0.5,0,0,0,1,0,0,0,0,1,0,0,0,0,1], "scales": [1,1,1]}]}})",
       "not a uniform scale times a rotation"},
      {"mirror.json", head + R"({"class_id": 1, "bbox": [0,0,1,1], "sRT": [-1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1], "scales": [1,1,1]}]}})",
       "not a scaled rotation"},
      {"mug.json", head + R"({"class_id": 6, "bbox": [0,0,1,1], "sRT": [1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1], "scales": [1,1,1]}]}})",
       "mug without \"handle_visible\""},
      {"json.json", "{", "not valid JSON"},
  };
  for (const Case& c : cases) {
    writeFile(dir / c.name, c.text);
    const std::string e = errorOf(dir / c.name);
    EXPECT_NE(e.find((dir / c.name).string()), std::string::npos) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.name << ": " << e;
  }
  EXPECT_NE(errorOf(dir / "missing.json").find((dir / "missing.json").string()), std::string::npos);
}

// The whole chain on a frame whose pose is known: the generator's ground truth of a demo frame,
// written as the gts pickle of its CAMERA-layout copy (as NOCS would: sRT in OpenCV's frame,
// boxes from the mask, handle flags), converted, and read back with the frame.
TEST(NocsPublishedGt, FixtureFramePickleGivesTheFramesGroundTruth) {
  const fs::path dir = dtf::test::freshTestDir();
  const std::string demo = dtf::test::demoFramePrefixes()[1];
  const NocsFrameRef ref = dtf::test::writeCameraStyleFrame(demo, dir / "NOCS", "val", "00000", "0001");
  const RgbdFrame truth = readNocsFrame(demo);
  std::string ids, boxes, rts, scales, handles;
  for (const GtObject& g : *truth.gt) {
    const cv::Rect r = cv::boundingRect(truth.mask == g.instanceId);
    const Eigen::Vector3d e = g.pose.size / g.pose.size.norm();
    ids += std::to_string(categoryId(g.category)) + ",";
    boxes += "[" + std::to_string(r.y) + "," + std::to_string(r.x) + "," + std::to_string(r.y + r.height) + "," +
             std::to_string(r.x + r.width) + "],";
    char buf[64];
    std::string m = "[";
    const Eigen::Matrix4d sRT = similarityTransform(g.pose);
    for (int i = 0; i < 4; ++i) {
      m += "[";
      for (int j = 0; j < 4; ++j) {
        std::snprintf(buf, sizeof buf, "%.17g%s", sRT(i, j), j < 3 ? "," : "");
        m += buf;
      }
      m += i < 3 ? "]," : "]";
    }
    rts += m + "],";
    std::snprintf(buf, sizeof buf, "[%.17g,%.17g,%.17g],", e.x(), e.y(), e.z());
    scales += buf;
    handles += std::string(g.handleVisible ? "1" : "0") + ",";
  }
  fs::create_directories(dir / "NOCS/gts/val");
  writeFile(dir / "make.py", "import numpy as np, pickle\n"
                             "pickle.dump({'image_path': 'data/camera/val/00000/0001',\n"
                             "  'gt_class_ids': np.array([" + ids + "]), 'gt_bboxes': np.array([" + boxes + "]),\n"
                             "  'gt_RTs': np.array([" + rts + "]), 'gt_scales': np.array([" + scales + "]),\n"
                             "  'gt_handle_visibility': np.array([" + handles + "])},\n"
                             "  open('" + (dir / "NOCS/gts/val/results_val_00000_0001.pkl").string() + "', 'wb'), protocol=2)\n");
  ASSERT_EQ(run(python() + " " + (dir / "make.py").string()), 0);
  const fs::path json = dir / "gts.json";
  ASSERT_EQ(run(python() + " " + converter() + " --out " + json.string() + " " + (dir / "NOCS/gts").string()), 0);
  const PublishedGtTable table = readPublishedGtTable(json);
  ASSERT_NE(table.find(ref.id), nullptr);
  // No model extents: with the published table they are not needed.
  const NocsFrameResult r = readPublishedNocsFrame(ref, CanonicalExtentsLookup{}, &table);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  ASSERT_EQ(r.frame.gt->size(), truth.gt->size());
  for (const GtObject& t : *truth.gt) {
    const auto it = std::find_if(r.frame.gt->begin(), r.frame.gt->end(),
                                 [&](const GtObject& g) { return g.instanceId == t.instanceId; });
    ASSERT_NE(it, r.frame.gt->end());
    EXPECT_LT((it->pose.R - t.pose.R).norm(), 1e-9) << t.model;
    EXPECT_LT((it->pose.t - t.pose.t).norm(), 1e-9) << t.model;
    EXPECT_LT((it->pose.size - t.pose.size).norm(), 1e-9) << t.model;
    EXPECT_EQ(it->handleVisible, t.handleVisible) << t.model;
    EXPECT_EQ(it->model, t.model);
  }
}

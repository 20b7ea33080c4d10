// Ground truth that parses but cannot be true: an instance id that is negative or given twice, an
// object at or behind the camera. Both ground-truth readers (NNNN_gt.json and the `dtf metrics`
// object files) refuse it, naming the file and the object; the same output and input file is
// refused before a command starts.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/common/same_file.h"
#include "core/eval/eval_file.h"
#include "core/io/gt_file.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;
using dtf::test::freshTestDir;

namespace {
std::string can(const std::string& t, const std::string& extra = "") {
  return R"({"category": "can", "R": [1,0,0, 0,1,0, 0,0,1], "t": )" + t + R"(, "size": [0.1,0.1,0.1])" + extra + "}";
}
std::string gtJson(const std::string& a, const std::string& b) { return R"({"objects": [)" + a + ", " + b + "]}"; }
std::string metricsJson(const std::string& a, const std::string& b) {
  return R"({"frames": [{"frame": "0001", "objects": [)" + a + ", " + b + "]}]}";
}
const std::string kScore = R"(, "score": 0.5)";
}  // namespace

TEST(IoGroundTruthIds, GtFileRefusesNegativeAndDuplicateIds) {
  const fs::path file = freshTestDir() / "0000_gt.json";
  dtf::test::writeAllBytes(file, gtJson(can("[0,0,1]", R"(, "instance_id": 1)"), can("[0.1,0,1]", R"(, "instance_id": -3)")));
  EXPECT_INPUT_ERROR(readGtFile(file), file.string() + " object 1 field instance_id", "-3");
  dtf::test::writeAllBytes(file, gtJson(can("[0,0,1]", R"(, "instance_id": 4)"), can("[0.1,0,1]", R"(, "instance_id": 4)")));
  EXPECT_INPUT_ERROR(readGtFile(file), file.string() + " object 1 field instance_id", "also object 0");
  dtf::test::writeAllBytes(file, gtJson(can("[0,0,1]", R"(, "instance_id": 4)"), can("[0.1,0,1]", R"(, "instance_id": 5)")));
  EXPECT_EQ(readGtFile(file).size(), 2u);
  // Objects without ids (ids not given) are not duplicates of each other.
  dtf::test::writeAllBytes(file, gtJson(can("[0,0,1]"), can("[0.1,0,1]")));
  EXPECT_EQ(readGtFile(file).size(), 2u);
}

TEST(IoGroundTruthIds, GtFileRefusesObjectsBehindTheCamera) {
  const fs::path file = freshTestDir() / "0000_gt.json";
  for (const char* t : {"[0,0,-0.4]", "[0.2,0.1,0]"}) {
    dtf::test::writeAllBytes(file, gtJson(can("[0,0,1]"), can(t)));
    EXPECT_INPUT_ERROR(readGtFile(file), file.string() + " object 1 field t", "behind the camera");
  }
}

TEST(IoGroundTruthIds, MetricsGroundTruthRefusesBehindTheCameraAndBadIds) {
  const fs::path file = freshTestDir() / "gt.json";
  dtf::test::writeAllBytes(file, metricsJson(can("[0,0,1]"), can("[0,0,-1]")));
  EXPECT_INPUT_ERROR(readEvalFile(file, EvalFileKind::GroundTruth), file.string() + " frame 0001 object 1", "behind the camera");
  dtf::test::writeAllBytes(file, metricsJson(can("[0,0,1]", R"(, "instance_id": 2)"), can("[0,0,2]", R"(, "instance_id": 2)")));
  EXPECT_INPUT_ERROR(readEvalFile(file, EvalFileKind::GroundTruth), file.string() + " frame 0001 object 1", "also object 0");
  dtf::test::writeAllBytes(file, metricsJson(can("[0,0,1]", R"(, "instance_id": -1)"), can("[0,0,2]")));
  EXPECT_INPUT_ERROR(readEvalFile(file, EvalFileKind::GroundTruth), file.string() + " frame 0001 object 0", "non-negative");
  dtf::test::writeAllBytes(file, metricsJson(can("[0,0,1]", R"(, "instance_id": 1)"), can("[0,0,2]", R"(, "instance_id": 2)")));
  EXPECT_EQ(readEvalFile(file, EvalFileKind::GroundTruth).at(0).objects.size(), 2u);
}

// A prediction behind the camera is a wrong answer to be scored, not bad input.
TEST(IoGroundTruthIds, PredictionBehindTheCameraIsScoredNotRefused) {
  const fs::path file = freshTestDir() / "pred.json";
  dtf::test::writeAllBytes(file, metricsJson(can("[0,0,1]", kScore), can("[0,0,-1]", kScore)));
  EXPECT_EQ(readEvalFile(file, EvalFileKind::Prediction).at(0).objects.size(), 2u);
}

TEST(IoGroundTruthIds, OutputThatIsAnInputIsRefused) {
  const fs::path d = freshTestDir();
  const fs::path pred = d / "pred.json";
  dtf::test::writeAllBytes(pred, "{}");
  fs::create_directories(d / "sub");
  fs::create_symlink(pred, d / "link.json");
  fs::create_hard_link(pred, d / "hard.json");
  for (const fs::path& out : {pred, d / "sub" / ".." / "pred.json", d / "link.json", d / "hard.json"}) {
    EXPECT_TRUE(sameFile(out, pred)) << out;
    EXPECT_INPUT_ERROR(requireOutputIsNotInput(out, "--out", pred, "--pred"), "--out " + out.string(), "--pred",
                       "overwrite");
  }
  EXPECT_FALSE(sameFile(d / "metrics.json", pred));
  EXPECT_NO_THROW(requireOutputIsNotInput(d / "metrics.json", "--out", pred, "--pred"));
  EXPECT_NO_THROW(requireOutputIsNotInput("", "--out", pred, "--pred"));
  // Not yet written, spelt two ways.
  EXPECT_TRUE(sameFile(d / "new.json", d / "sub" / ".." / "new.json"));
}

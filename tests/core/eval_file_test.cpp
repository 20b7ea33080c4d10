// Reading the gt/pred object files: round trip, and refusal of malformed input with the file,
// frame and object named.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "core/common/error.h"
#include "core/eval/eval_file.h"

namespace dtf {
namespace {

const char* kObject = R"({"category": "mug", "R": [1,0,0, 0,1,0, 0,0,1], "t": [0.1, 0, 0.5], "size": [0.1, 0.08, 0.09], "handle_visible": false, "score": 0.7})";

std::string file(const std::string& objects) { return R"({"frames": [{"frame": "0001", "objects": [)" + std::string(kObject) + ", " + objects + "]}]}"; }

// The error message for `text` read as `kind`, or "" when it is accepted.
std::string refusal(const std::string& text, EvalFileKind kind = EvalFileKind::Prediction) {
  try {
    parseEvalJson(text, "pred.json", kind);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EvalFile, ReadsAndRoundTrips) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::string rJson;
  for (int i = 0; i < 9; ++i) rJson += (i ? "," : "") + std::to_string(r(i / 3, i % 3));
  const auto frames = parseEvalJson(file(R"({"category": "laptop", "R": [)" + rJson + R"(], "t": [0, 0, 1], "size": [0.3, 0.2, 0.25], "score": 0.5})"),
                                    "pred.json", EvalFileKind::Prediction);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].objects.size(), 2u);
  EXPECT_EQ(frames[0].id, "0001");
  EXPECT_EQ(frames[0].objects[0].category, Category::Mug);
  EXPECT_FALSE(frames[0].objects[0].handleVisible);
  EXPECT_DOUBLE_EQ(frames[0].objects[0].score, 0.7);
  EXPECT_TRUE(frames[0].objects[1].pose.R.isApprox(r, 1e-5));
  // The rotation is re-orthonormalised after the check.
  EXPECT_NEAR((frames[0].objects[1].pose.R * frames[0].objects[1].pose.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  const auto again = parseEvalJson(evalJsonString(frames, EvalFileKind::Prediction), "x.json", EvalFileKind::Prediction);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_TRUE(again[0].objects[1].pose.t.isApprox(frames[0].objects[1].pose.t));
  EXPECT_TRUE(again[0].objects[1].pose.size.isApprox(frames[0].objects[1].pose.size));
  EXPECT_EQ(again[0].objects[0].handleVisible, false);
}

TEST(EvalFile, RefusesMalformedInputNamingFileFrameObject) {
  auto expectNamed = [](const std::string& message, const std::string& what) {
    EXPECT_NE(message.find("pred.json frame 0001 object 1"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  };
  expectNamed(refusal(file(R"({"category": "teapot", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1], "score": 1})")), "unknown category");
  expectNamed(refusal(file(R"({"category": "can", "R": [2,0,0,0,2,0,0,0,2], "t": [0,0,1], "size": [1,1,1], "score": 1})")), "not a rotation");
  expectNamed(refusal(file(R"({"category": "can", "R": [-1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1], "score": 1})")), "not a rotation");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0.1,1], "t": [0,0,1], "size": [1,1,1], "score": 1})")), "not a rotation");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,-1,1], "score": 1})")), "size");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,0,1], "score": 1})")), "size");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "size": [1,1,1], "score": 1})")), "\"t\"");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0], "t": [0,0,1], "size": [1,1,1], "score": 1})")), "\"R\"");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1]})")), "score");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1], "score": 1.5})")), "score");
  expectNamed(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1], "score": "high"})")),
              "\"score\" must be a number in 0..1, got a string");
  // Ground-truth mugs must say whether the handle is visible; predictions need no score there.
  expectNamed(refusal(file(R"({"category": "mug", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1]})"), EvalFileKind::GroundTruth), "handle_visible");
  EXPECT_EQ(refusal(file(R"({"category": "can", "R": [1,0,0,0,1,0,0,0,1], "t": [0,0,1], "size": [1,1,1]})"), EvalFileKind::GroundTruth), "");

  const std::string badJson = refusal(R"({"frames": [)");
  EXPECT_NE(badJson.find("pred.json"), std::string::npos);
  EXPECT_NE(badJson.find("bad JSON"), std::string::npos);
  EXPECT_NE(refusal(R"({"frame": []})").find("pred.json"), std::string::npos);
  EXPECT_NE(refusal(R"({"frames": [{"frame": "7", "objects": []}, {"frame": "7", "objects": []}]})").find("frame 7"), std::string::npos);
}

TEST(EvalFile, MissingFileIsNamed) {
  try {
    readEvalFile("/nonexistent/gt.json", EvalFileKind::GroundTruth);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gt.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("file not found"), std::string::npos) << e.what();
  }
  // A folder opens as a stream on Linux and reads as nothing: it must be named as a folder, not
  // reported as JSON that ends early.
  const auto folder = std::filesystem::temp_directory_path();
  try {
    readEvalFile(folder, EvalFileKind::Prediction);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not a file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dtf

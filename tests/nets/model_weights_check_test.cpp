// Weights that load (names and shapes fit) but cannot be a model: a NaN or an infinity in any
// tensor, or every weight zero. Every loader refuses them, naming the file (and the tensor).
#include <gtest/gtest.h>
#include <unistd.h>

#include <limits>

#include "core/common/error.h"
#include "nets/detector/config.h"
#include "nets/detector/model.h"
#include "nets/field/model_io.h"
#include "nets/field/trainer.h"
#include "nets/pose/model_io.h"
#include "field_test_shapes.h"

namespace fs = std::filesystem;

namespace dtf::nets {
namespace {

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("dtf_weights_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The message of the InputError `call` throws, or "" when it throws none.
template <typename F>
std::string refusal(F&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void setOne(torch::nn::Module& module, const std::string& name, float value) {
  torch::NoGradGuard noGrad;
  torch::Tensor* p = module.named_parameters().find(name);
  ASSERT_NE(p, nullptr) << name;
  p->view(-1)[p->numel() / 2] = value;
}

void zeroAll(torch::nn::Module& module) {
  torch::NoGradGuard noGrad;
  for (torch::Tensor& p : module.parameters()) p.zero_();
}

FieldModel tinyField() {
  const FieldConfig config = loadFieldConfig(fs::path(DTF_SOURCE_DIR) / "assets/field/tiny.json");
  return makeFieldModel(config, test::analyticShapes(20));
}

std::string firstParameterName(torch::nn::Module& module) { return module.named_parameters().begin()->key(); }

}  // namespace

TEST(ModelWeightsCheck, FieldWithNanOrInfinityIsRefusedNamingTheTensor) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    const fs::path dir = freshDir("field_nan");
    FieldModel model = tinyField();
    const std::string name = firstParameterName(*model.net);
    setOne(*model.net, name, bad);
    saveFieldModel(model, dir);
    const std::string message = refusal([&] { loadFieldModel(dir); });
    EXPECT_NE(message.find((dir / "field.pt").string()), std::string::npos) << message;
    EXPECT_NE(message.find("tensor '" + name + "' holds 1 non-finite value"), std::string::npos) << message;
    fs::remove_all(dir);
  }
}

TEST(ModelWeightsCheck, AllZeroFieldIsRefused) {
  const fs::path dir = freshDir("field_zero");
  FieldModel model = tinyField();
  saveFieldModel(model, dir);
  EXPECT_EQ(refusal([&] { loadFieldModel(dir); }), "");  // the untouched model loads
  zeroAll(*model.net);
  saveFieldModel(model, dir);
  const std::string message = refusal([&] { loadFieldModel(dir); });
  EXPECT_NE(message.find((dir / "field.pt").string()), std::string::npos) << message;
  EXPECT_NE(message.find("every weight is zero"), std::string::npos) << message;
  fs::remove_all(dir);
}

TEST(ModelWeightsCheck, DetectorWithNanOrAllZeroIsRefused) {
  const DetectorConfig config = readDetectorConfig(fs::path(DTF_SOURCE_DIR) / "assets/detector/detector_config.json");
  const fs::path dir = freshDir("detector");
  DetectorModel model(config, torch::kCPU);
  model.save(dir);
  EXPECT_EQ(refusal([&] { DetectorModel::load(dir, torch::kCPU); }), "");
  const auto params = model.net->named_parameters();
  const std::string name = params[params.size() - 1].key();  // the last head's bias
  setOne(*model.net, name, std::numeric_limits<float>::quiet_NaN());
  model.save(dir);
  std::string message = refusal([&] { DetectorModel::load(dir, torch::kCPU); });
  EXPECT_NE(message.find((dir / "detector.pt").string()), std::string::npos) << message;
  EXPECT_NE(message.find("tensor '" + name + "'"), std::string::npos) << message;
  zeroAll(*model.net);
  model.save(dir);
  message = refusal([&] { DetectorModel::load(dir, torch::kCPU); });
  EXPECT_NE(message.find("every weight is zero"), std::string::npos) << message;
  fs::remove_all(dir);
}

TEST(ModelWeightsCheck, NonFiniteBufferIsRefused) {
  // A batch norm's running variance of NaN poisons every output in eval mode like a weight does.
  const fs::path dir = freshDir("pose_buffer");
  PoseNetwork net = loadPoseModel(fs::path(DTF_SOURCE_DIR) / "assets/pose");
  std::string buffer;
  for (const auto& b : net->named_buffers())
    if (b.value().is_floating_point()) {
      buffer = b.key();
      torch::NoGradGuard noGrad;
      b.value().view(-1)[0] = std::numeric_limits<float>::quiet_NaN();
      break;
    }
  ASSERT_FALSE(buffer.empty());
  savePoseModel(net, dir, nullptr);
  const std::string message = refusal([&] { loadPoseModel(dir); });
  EXPECT_NE(message.find((dir / "pose.pt").string()), std::string::npos) << message;
  EXPECT_NE(message.find("tensor '" + buffer + "'"), std::string::npos) << message;
  fs::remove_all(dir);
}

}  // namespace dtf::nets

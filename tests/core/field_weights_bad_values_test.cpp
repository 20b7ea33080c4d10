// The viewer's .dtfw reader refuses weights that parse but cannot be a field: a NaN or an
// infinity in any layer or code table (named), and a template network of zeros.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>

#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/field/field_weights.h"

namespace dtf::field {
namespace {

const std::string kFile = std::string(DTF_SOURCE_DIR) + "/assets/field/field.dtfw";

size_t payloadStart(const std::string& bytes) {
  uint32_t header = 0;
  std::memcpy(&header, bytes.data() + 8, 4);
  return 12 + header;
}

void putFloat(std::string& bytes, size_t offset, float value) { std::memcpy(&bytes[offset], &value, sizeof value); }

std::string refusal(const std::string& bytes) {
  try {
    parseFieldWeights(bytes, "edited.dtfw");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FieldWeightsBadValues, ShippedFileLoads) { EXPECT_EQ(refusal(readWholeFile(kFile)), ""); }

TEST(FieldWeightsBadValues, NonFiniteLayerIsNamed) {
  std::string bytes = readWholeFile(kFile);
  putFloat(bytes, payloadStart(bytes) + 4 * 5, std::numeric_limits<float>::quiet_NaN());
  const std::string message = refusal(bytes);
  EXPECT_NE(message.find("edited.dtfw"), std::string::npos) << message;
  EXPECT_NE(message.find("template network layer 0 weight holds 1 non-finite value"), std::string::npos) << message;
}

TEST(FieldWeightsBadValues, NonFiniteCodeIsNamed) {
  std::string bytes = readWholeFile(kFile);
  // The deformation codes v are the file's last tensor.
  putFloat(bytes, bytes.size() - 4, std::numeric_limits<float>::infinity());
  const std::string message = refusal(bytes);
  EXPECT_NE(message.find("edited.dtfw"), std::string::npos) << message;
  EXPECT_NE(message.find("deformation codes v holds 1 non-finite value"), std::string::npos) << message;
}

TEST(FieldWeightsBadValues, AllZeroTemplateNetworkIsRefused) {
  std::string bytes = readWholeFile(kFile);
  const FieldWeights good = parseFieldWeights(bytes, kFile);
  size_t floats = 0;
  for (size_t i = 0; i < good.templateNet.weights.size(); ++i)
    floats += good.templateNet.weights[i].size() + good.templateNet.biases[i].size();
  std::memset(&bytes[payloadStart(bytes)], 0, 4 * floats);
  const std::string message = refusal(bytes);
  EXPECT_NE(message.find("edited.dtfw"), std::string::npos) << message;
  EXPECT_NE(message.find("every weight of the template network is zero"), std::string::npos) << message;
}

}  // namespace dtf::field

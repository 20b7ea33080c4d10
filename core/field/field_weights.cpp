#include "core/field/field_weights.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf::field {
namespace {

constexpr char kMagic[8] = {'D', 'T', 'F', 'F', 'L', 'D', '0', '1'};

// Reads consecutive float arrays out of the file's payload, checking that each fits.
class FloatReader {
 public:
  FloatReader(const std::string& bytes, size_t offset, std::string where)
      : bytes_(bytes), offset_(offset), where_(std::move(where)) {}
  void read(float* out, size_t count, const std::string& what) {
    const size_t need = count * sizeof(float);
    if (offset_ + need > bytes_.size())
      throw InputError(where_, "truncated: " + what + " needs " + std::to_string(need) + " bytes at offset " +
                                   std::to_string(offset_) + ", the file has " + std::to_string(bytes_.size()));
    std::memcpy(out, bytes_.data() + offset_, need);
    offset_ += need;
  }
  size_t remaining() const { return bytes_.size() - offset_; }

 private:
  const std::string& bytes_;
  size_t offset_;
  std::string where_;
};

// A NaN or an infinity anywhere turns every distance the field gives into NaN.
template <typename Matrix>
void requireFinite(const Matrix& m, const std::string& where, const std::string& what) {
  if (m.allFinite()) return;
  const long bad = static_cast<long>(m.size() - m.array().isFinite().count());
  throw InputError(where, what + " holds " + std::to_string(bad) + " non-finite value(s) (NaN or infinity) of " +
                              std::to_string(m.size()) + ": the weights are corrupt");
}

MlpWeights readMlp(const nlohmann::json& net, FloatReader& floats, const std::string& where, const std::string& name) {
  MlpWeights mlp;
  mlp.codeDim = net.at("code_dim").get<int>();
  mlp.skipLayer = net.at("skip_layer").get<int>();
  if (net.value("activation", "relu") != "relu") throw InputError(where, name + ": only relu activations are supported");
  const auto& layers = net.at("layers");
  if (!layers.is_array() || layers.size() < 2) throw InputError(where, name + ": needs at least two layers");
  const int inDim = 3 + mlp.codeDim;
  int previous = inDim;
  for (size_t i = 0; i < layers.size(); ++i) {
    const int in = layers[i].at("in").get<int>(), out = layers[i].at("out").get<int>();
    const bool last = i + 1 == layers.size();
    const int expected = i == 0 ? inDim : previous + (!last && static_cast<int>(i) == mlp.skipLayer ? inDim : 0);
    if (in != expected || out <= 0 || out > 4096)
      throw InputError(where, name + " layer " + std::to_string(i) + ": shape " + std::to_string(out) + "x" +
                                  std::to_string(in) + " does not follow from the previous layer (expected input " +
                                  std::to_string(expected) + ")");
    RowMatrix w(out, in);
    Eigen::VectorXf b(out);
    floats.read(w.data(), static_cast<size_t>(w.size()), name + " layer " + std::to_string(i) + " weight");
    floats.read(b.data(), static_cast<size_t>(b.size()), name + " layer " + std::to_string(i) + " bias");
    requireFinite(w, where, name + " layer " + std::to_string(i) + " weight");
    requireFinite(b, where, name + " layer " + std::to_string(i) + " bias");
    mlp.weights.push_back(std::move(w));
    mlp.biases.push_back(std::move(b));
    previous = out;
  }
  return mlp;
}

RowMatrix readCodes(FloatReader& floats, long rows, long cols, const std::string& what, const std::string& where) {
  RowMatrix m(rows, cols);
  floats.read(m.data(), static_cast<size_t>(m.size()), what);
  requireFinite(m, where, what);
  return m;
}

bool allZero(const MlpWeights& mlp) {
  for (size_t i = 0; i < mlp.weights.size(); ++i)
    if (!mlp.weights[i].isZero(0) || !mlp.biases[i].isZero(0)) return false;
  return true;
}

}  // namespace

int FieldWeights::instanceIndex(const std::string& name) const {
  for (size_t i = 0; i < instanceNames.size(); ++i)
    if (instanceNames[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> FieldWeights::instancesOf(Category category) const {
  std::vector<int> out;
  for (size_t i = 0; i < instanceCategories.size(); ++i)
    if (instanceCategories[i] == category) out.push_back(static_cast<int>(i));
  return out;
}

FieldWeights readFieldWeights(const std::filesystem::path& file) {
  return parseFieldWeights(readWholeFile(file), file.string());
}

FieldWeights parseFieldWeights(const std::string& bytes, const std::string& where) {
  if (bytes.size() < 12 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw InputError(where, "not a field weights file (no DTFFLD01 signature; write one with `dtf field export`)");
  uint32_t headerBytes = 0;
  std::memcpy(&headerBytes, bytes.data() + 8, 4);
  if (12 + static_cast<size_t>(headerBytes) > bytes.size())
    throw InputError(where, "truncated: the header length " + std::to_string(headerBytes) + " runs past the end of the file");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.substr(12, headerBytes));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("header is not valid JSON: ") + e.what());
  }
  FieldWeights w;
  FloatReader floats(bytes, 12 + headerBytes, where);
  try {
    if (header.value("format", "") != "dtf-field-weights-1")
      throw InputError(where, "unknown format '" + header.value("format", "") + "' (expected dtf-field-weights-1)");
    w.templateNet = readMlp(header.at("template"), floats, where, "template network");
    w.deformNet = readMlp(header.at("deformation"), floats, where, "deformation network");
    if (w.templateNet.outputDim() != 1) throw InputError(where, "the template network must output 1 value");
    if (w.deformNet.outputDim() != 4) throw InputError(where, "the deformation network must output 4 values (o, ds)");
    w.instanceNames = header.at("instances").get<std::vector<std::string>>();
    for (const std::string& c : header.at("instance_categories").get<std::vector<std::string>>()) {
      auto cat = categoryFromName(c);
      if (!cat || *cat == Category::Distractor) throw InputError(where, "unknown instance category '" + c + "'");
      w.instanceCategories.push_back(*cat);
    }
    if (w.instanceCategories.size() != w.instanceNames.size())
      throw InputError(where, "instances and instance_categories differ in length");
    const auto order = header.at("category_order").get<std::vector<std::string>>();
    for (int i = 0; i < kNumCategories; ++i)
      if (i >= static_cast<int>(order.size()) || order[i] != categoryName(kCategories[i]))
        throw InputError(where, "category_order must list the six NOCS categories in their standard order");
    w.sdfClamp = header.value("sdf_clamp", 0.1f);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("header: ") + e.what());
  }
  const long instances = static_cast<long>(w.instanceNames.size());
  w.categoryCodes = readCodes(floats, kNumCategories, w.templateNet.codeDim, "category codes g", where);
  w.templateCodes = readCodes(floats, instances, w.templateNet.codeDim, "instance codes z", where);
  w.deformCodes = readCodes(floats, instances, w.deformNet.codeDim, "deformation codes v", where);
  if (floats.remaining() != 0)
    throw InputError(where, std::to_string(floats.remaining()) + " bytes after the last tensor: the header does not describe this file");
  // A template network of zeros gives the distance 0 everywhere: no surface, whatever the code.
  if (allZero(w.templateNet))
    throw InputError(where, "every weight of the template network is zero: a blank or wiped model, not a trained one");
  return w;
}

}  // namespace dtf::field

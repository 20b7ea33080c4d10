#include "core/field/shape_code.h"

#include <algorithm>

#include "core/common/error.h"

namespace dtf::field {
namespace {

std::vector<float> row(const RowMatrix& m, int r) { return std::vector<float>(m.row(r).data(), m.row(r).data() + m.cols()); }

std::vector<float> lerp(const std::vector<float>& a, const std::vector<float>& b, float t) {
  std::vector<float> out(std::max(a.size(), b.size()), 0.f);
  for (size_t i = 0; i < out.size(); ++i) {
    const float x = i < a.size() ? a[i] : 0.f, y = i < b.size() ? b[i] : 0.f;
    out[i] = (1 - t) * x + t * y;
  }
  return out;
}

}  // namespace

ShapeCode categoryTemplate(const FieldWeights& w, Category category) {
  ShapeCode c;
  c.category = category;
  c.templateCode = row(w.categoryCodes, categoryIndex(category));
  return c;
}

ShapeCode instanceShape(const FieldWeights& w, int instance) {
  ShapeCode c = categoryTemplate(w, w.instanceCategories.at(static_cast<size_t>(instance)));
  c.deformed = true;
  c.deformCode = row(w.deformCodes, instance);
  return c;
}

ShapeCode instanceDeepSdf(const FieldWeights& w, int instance) {
  ShapeCode c;
  c.category = w.instanceCategories.at(static_cast<size_t>(instance));
  c.templateCode = row(w.templateCodes, instance);
  return c;
}

ShapeCode deformedTemplate(const FieldWeights& w, Category category, const std::vector<float>& v) {
  ShapeCode c = categoryTemplate(w, category);
  c.deformed = true;
  c.deformCode = v;
  c.deformCode.resize(static_cast<size_t>(w.deformNet.codeDim), 0.f);
  return c;
}

ShapeCode blendCodes(const ShapeCode& a, const ShapeCode& b, float t) {
  ShapeCode c;
  c.category = t < 0.5f ? a.category : b.category;
  c.deformed = a.deformed || b.deformed;
  c.templateCode = lerp(a.templateCode, b.templateCode, t);
  if (c.deformed) c.deformCode = lerp(a.deformCode, b.deformCode, t);
  return c;
}

nlohmann::json shapeCodeToJson(const ShapeCode& code) {
  nlohmann::json j{{"category", categoryName(code.category)}, {"deformed", code.deformed}, {"template_code", code.templateCode}};
  if (code.deformed) j["deform_code"] = code.deformCode;
  return j;
}

ShapeCode shapeCodeFromJson(const nlohmann::json& j, int templateCodeDim, int deformCodeDim, const std::string& where) {
  ShapeCode c;
  try {
    const std::string name = j.at("category").get<std::string>();
    auto cat = categoryFromName(name);
    if (!cat || *cat == Category::Distractor) throw InputError(where, "unknown category '" + name + "'");
    c.category = *cat;
    c.deformed = j.value("deformed", false);
    c.templateCode = j.at("template_code").get<std::vector<float>>();
    if (c.deformed) c.deformCode = j.at("deform_code").get<std::vector<float>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("not a shape code: ") + e.what());
  }
  if (static_cast<int>(c.templateCode.size()) != templateCodeDim)
    throw InputError(where, "template_code has " + std::to_string(c.templateCode.size()) + " values, the field expects " +
                                std::to_string(templateCodeDim));
  if (c.deformed && static_cast<int>(c.deformCode.size()) != deformCodeDim)
    throw InputError(where, "deform_code has " + std::to_string(c.deformCode.size()) + " values, the field expects " +
                                std::to_string(deformCodeDim));
  return c;
}

}  // namespace dtf::field

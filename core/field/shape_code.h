// Which shape of the field to evaluate: a category template g_i, an instance of the full field
// (g_i deformed by v), a DeepSDF-style code z, or a blend of two of these. The libtorch-free twin
// of the whole project: nets::FieldCode is this type, so the JSON form
// ({"category", "deformed", "template_code", "deform_code"}) and the blend exist once.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/field/field_weights.h"

namespace dtf::field {

struct ShapeCode {
  Category category = Category::Bottle;
  bool deformed = false;            // SDF(p) = T(p + o(p, v), templateCode) + ds, else T(p, templateCode)
  std::vector<float> templateCode;  // g_i or z
  std::vector<float> deformCode;    // v (deformed only)
};

ShapeCode categoryTemplate(const FieldWeights& w, Category category);
ShapeCode instanceShape(const FieldWeights& w, int instance);     // g of its category + its v
ShapeCode instanceDeepSdf(const FieldWeights& w, int instance);   // its stage-1 z
// The category template g with a given v (the pose pipeline's prediction).
ShapeCode deformedTemplate(const FieldWeights& w, Category category, const std::vector<float>& v);
// (1 - t) a + t b, code by code; deformed when either is (a missing v counts as zero). The
// category is a's for t < 0.5, else b's.
ShapeCode blendCodes(const ShapeCode& a, const ShapeCode& b, float t);

nlohmann::json shapeCodeToJson(const ShapeCode& code);
// Throws InputError naming `where` on bad content or code lengths other than the given ones.
ShapeCode shapeCodeFromJson(const nlohmann::json& j, int templateCodeDim, int deformCodeDim, const std::string& where);
inline ShapeCode shapeCodeFromJson(const nlohmann::json& j, const FieldWeights& w, const std::string& where) {
  return shapeCodeFromJson(j, w.templateNet.codeDim, w.deformNet.codeDim, where);
}

}  // namespace dtf::field

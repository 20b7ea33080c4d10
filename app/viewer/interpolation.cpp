#include "app/viewer/interpolation.h"

#include <algorithm>

#include "core/common/error.h"

namespace dtf::viewer {

std::vector<CodeEndpoint> endpointChoices(const field::FieldWeights& weights, const std::vector<PredictedObject>& predictions) {
  std::vector<CodeEndpoint> out;
  for (Category c : kCategories) out.push_back({categoryName(c) + " template", field::categoryTemplate(weights, c)});
  for (size_t k = 0; k < predictions.size(); ++k)
    out.push_back({"object " + std::to_string(k) + " (" + categoryName(predictions[k].category) + ")",
                   field::deformedTemplate(weights, predictions[k].category, predictions[k].deformCode)});
  for (size_t i = 0; i < weights.instanceNames.size(); ++i)
    out.push_back({weights.instanceNames[i], field::instanceShape(weights, static_cast<int>(i))});
  return out;
}

CodeEndpoint resolveEndpoint(const std::string& text, const field::FieldWeights& weights,
                             const std::vector<PredictedObject>& predictions) {
  if (auto c = categoryFromName(text); c && *c != Category::Distractor)
    return {text + " template", field::categoryTemplate(weights, *c)};
  if (text.rfind("object:", 0) == 0) {
    const std::string k = text.substr(7);
    const bool digits = !k.empty() && std::all_of(k.begin(), k.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    const size_t index = digits ? std::stoul(k) : predictions.size();
    if (index >= predictions.size())
      throw InputError("--interp " + text, "no detected object " + k + " (the frame has " +
                                               std::to_string(predictions.size()) + "; run Detect first)");
    const PredictedObject& p = predictions[index];
    return {"object " + k, field::deformedTemplate(weights, p.category, p.deformCode)};
  }
  const int i = weights.instanceIndex(text);
  if (i < 0)
    throw InputError("--interp " + text, "not a category, a training instance of the field (e.g. " +
                                             (weights.instanceNames.empty() ? std::string("mug_0000") : weights.instanceNames[0]) +
                                             ") or object:K");
  return {text, field::instanceShape(weights, i)};
}

void Interpolation::setEndpoints(CodeEndpoint a, CodeEndpoint b) {
  a_ = std::move(a);
  b_ = std::move(b);
  ready_ = true;
  shape.setCode(codeAt(t_));
}

void Interpolation::setT(float t) {
  t_ = std::clamp(t, 0.f, 1.f);
  if (ready_) shape.setCode(codeAt(t_));
}

void Interpolation::advance(float seconds) {
  if (!playing || !ready_) return;
  float t = t_ + direction_ * speed * seconds;
  if (t > 1.f) t = 2.f - t, direction_ = -1.f;
  if (t < 0.f) t = -t, direction_ = 1.f;
  setT(t);
}

}  // namespace dtf::viewer

#include "app/viewer/code_editor.h"

namespace dtf::viewer {

void CodeEditor::begin(const field::FieldWeights& weights, Category category, const std::vector<float>& v, int prediction) {
  weights_ = &weights;
  active_ = true;
  prediction_ = prediction;
  category_ = templateCategory_ = category;
  pca_ = categoryCodePca(weights, category);
  // A free shape starts at the category's mean training code (all sliders at 0), not at v = 0:
  // D(p, 0) is no particular shape, while the mean code is a typical instance of the category.
  start_ = v.empty() ? std::vector<float>(pca_.mean.data(), pca_.mean.data() + pca_.mean.size()) : v;
  start_.resize(static_cast<size_t>(weights.deformNet.codeDim), 0.f);
  code_ = start_;
  shape.setCode(shapeCode());
}

void CodeEditor::setCoefficient(int k, float value) {
  if (!active_ || k < 0 || k >= pca_.components()) return;
  const float delta = value - coefficients()[static_cast<size_t>(k)];
  for (size_t i = 0; i < code_.size(); ++i) code_[i] += pca_.directions(static_cast<long>(i), k) * pca_.stddev[k] * delta;
  shape.setCode(shapeCode());
}

void CodeEditor::setValue(int i, float value) {
  if (!active_ || i < 0 || i >= static_cast<int>(code_.size())) return;
  code_[static_cast<size_t>(i)] = value;
  shape.setCode(shapeCode());
}

void CodeEditor::setTemplateCategory(Category c) {
  if (!active_) return;
  templateCategory_ = c;
  shape.setCode(shapeCode());
}

void CodeEditor::reset() {
  if (!active_) return;
  code_ = start_;
  templateCategory_ = category_;
  shape.setCode(shapeCode());
}

void CodeEditor::restore(const std::vector<float>& code, Category templateCategory) {
  if (!active_ || code.size() != code_.size()) return;
  if (code == code_ && templateCategory == templateCategory_) return;  // no re-mesh for nothing
  code_ = code;
  templateCategory_ = templateCategory;
  shape.setCode(shapeCode());
}

field::ShapeCode CodeEditor::shapeCode() const {
  if (!weights_) return {};
  return field::deformedTemplate(*weights_, templateCategory_, code_);
}

}  // namespace dtf::viewer

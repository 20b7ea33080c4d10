// The latent-code editor's logic (its panel is shape_panels.h): the deformation code v of one
// object (a detection, or a free shape on a category template), moved along the category's PCA
// directions or edited value by value, with a reset to the code it started from and a switch of
// the category template g. The mesh follows through a LiveShape.
#pragma once
#include <string>
#include <vector>

#include "app/viewer/code_pca.h"
#include "app/viewer/live_shape.h"

namespace dtf::viewer {

class CodeEditor {
 public:
  // Starts editing v on category `category`'s template, from `v` (empty: the category's mean
  // training code); `prediction` is the detection it belongs to (-1: a free shape).
  void begin(const field::FieldWeights& weights, Category category, const std::vector<float>& v, int prediction);
  bool active() const { return active_; }
  int prediction() const { return prediction_; }
  Category category() const { return category_; }
  Category templateCategory() const { return templateCategory_; }

  // Slider k of the PCA: moves v along direction k so that its coefficient becomes `value`.
  void setCoefficient(int k, float value);
  void setValue(int i, float value);            // raw v[i]
  void setTemplateCategory(Category c);         // the template g the code deforms (the PCA stays)
  void reset();                                 // the starting code and template
  // The code and template an undo brings back (the object, start code and PCA stay).
  void restore(const std::vector<float>& code, Category templateCategory);

  const std::vector<float>& code() const { return code_; }
  const std::vector<float>& startCode() const { return start_; }
  std::vector<float> coefficients() const { return pca_.coefficients(code_); }
  const CodePca& pca() const { return pca_; }
  field::ShapeCode shapeCode() const;  // g of the template category deformed by v

  LiveShape shape;

 private:
  const field::FieldWeights* weights_ = nullptr;
  bool active_ = false;
  int prediction_ = -1;
  Category category_ = Category::Bottle, templateCategory_ = Category::Bottle;
  CodePca pca_;
  std::vector<float> code_, start_;
};

}  // namespace dtf::viewer

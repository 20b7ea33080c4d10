// The continuous parameters that define one procedural shape, and their ranges per category.
// A shape's parameters are drawn independently and uniformly from these ranges (every combination
// in range gives a valid, watertight shape), so two seeds give two different instances.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/common/category.h"
#include "core/data/random.h"

namespace dtf {

// Named values, in the order of the category's ranges (so files list them the same way).
using ShapeParams = std::vector<std::pair<std::string, double>>;

struct ParamRange {
  std::string name;
  double lo, hi;
  std::string meaning;  // unit and effect, for docs and the index file
};

// The parameter table of a category (not Distractor: throws std::invalid_argument).
const std::vector<ParamRange>& shapeParamRanges(Category category);

// One uniform draw per parameter, in table order.
ShapeParams sampleShapeParams(Category category, Rng& rng);

// Value of `name`; throws InputError("shape parameters", ...) when it is missing.
double shapeParam(const ShapeParams& params, const std::string& name);

}  // namespace dtf

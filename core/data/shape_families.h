// Which procedural shape families the instances are drawn from. Classic is the original set
// (shape_params.h's ranges, one uniform draw per parameter). Wide reaches further towards what a
// kitchen holds: each category first draws a kind (e.g. for mugs: mug, short wide cup, tall
// tapered cup, espresso cup; for bottles: wine, medicine, squeeze, handled jug), then its
// parameters from that kind's ranges, and adds a few parts the classic shapes lack (a jug handle,
// a bowl's foot ring and flared rim, a can's side ribs). A wide parameter set lists the classic
// names first, in the classic order, then the extra ones; the builders read an extra parameter
// only when it is present, and its absence means the classic shape, so classic instances are
// built exactly as before. docs/SHAPES.md lists the kinds and ranges.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/random.h"
#include "core/data/shape_instance.h"
#include "core/data/shape_params.h"

namespace dtf {

enum class ShapeFamilies { Classic, Wide };

const std::string& shapeFamiliesName(ShapeFamilies families);  // "classic", "wide"
std::optional<ShapeFamilies> shapeFamiliesFromName(const std::string& name);

// The parameter table of a category in the given families: for Wide, the classic names (with
// ranges that hold every wide kind) followed by the wide-only ones. Not Distractor
// (std::invalid_argument).
const std::vector<ParamRange>& shapeParamRanges(Category category, ShapeFamilies families);

// One draw of a category's parameters (table order). Classic: sampleShapeParams.
ShapeParams sampleShapeParams(Category category, ShapeFamilies families, Rng& rng);

// Draws the parameters from `seed` (the same stream as generateShape(category, seed)) and builds
// the instance; Classic is exactly generateShape(category, seed, options).
ShapeInstance generateShape(Category category, uint64_t seed, ShapeFamilies families, const ShapeMeshOptions& options = {});

// Value of `name`, or `fallback` when the parameters do not have it (a classic set lacks the
// wide-only parameters).
double shapeParamOr(const ShapeParams& params, const std::string& name, double fallback);

}  // namespace dtf

// A category shape in metres, before normalisation to the canonical frame: its signed distance,
// its exact tight bounding box, and (for colouring) which named part is nearest to a point.
// Each category's builder lives in its own file (bottle_shape.cpp, ...); orientation conventions
// are in docs/SHAPES.md: y up, mug handle towards +x, laptop hinge along x at the back (-z) with
// the screen facing +z, camera lens towards +z.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/shape_params.h"

namespace dtf {

struct MetricShape {
  // Signed distance in metres (negative inside). When part is not null it receives the index into
  // partNames of the part nearest to the point.
  std::function<float(const Eigen::Vector3f& p, int* part)> eval;
  Eigen::AlignedBox3f bounds;  // tight box of the surface
  std::vector<std::string> partNames;
};

MetricShape buildBottle(const ShapeParams& params);
MetricShape buildBowl(const ShapeParams& params);
MetricShape buildCamera(const ShapeParams& params);
MetricShape buildCan(const ShapeParams& params);
MetricShape buildLaptop(const ShapeParams& params);
MetricShape buildMug(const ShapeParams& params);

// Dispatches on the category; throws std::invalid_argument for Distractor.
MetricShape buildMetricShape(Category category, const ShapeParams& params);

}  // namespace dtf

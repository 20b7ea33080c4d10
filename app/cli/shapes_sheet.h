// The contact sheet of the procedural category shapes: one row per category, `perCategory`
// instances each, drawn lit with each part (body, handle, lid, lens, ...) in its own colour, seen
// from the front right and above (so a mug's +x handle points right, a camera's +z lens and a
// laptop's +z screen face the viewer).
#pragma once
#include <cstdint>
#include <opencv2/core.hpp>

#include "core/data/shape_families.h"

namespace dtf::cli {

// Needs no current context (it makes its own offscreen one). cellPx: size of one square picture.
cv::Mat renderShapeSheet(int perCategory, uint64_t seed, int cellPx, ShapeFamilies families = ShapeFamilies::Classic);

}  // namespace dtf::cli

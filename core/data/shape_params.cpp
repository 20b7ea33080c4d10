#include "core/data/shape_params.h"

#include <map>
#include <stdexcept>

#include "core/common/error.h"

namespace dtf {

namespace {

// Lengths in metres, angles in degrees, everything else a ratio. The ranges were chosen from
// typical product dimensions (a 330 ml can is 6.6 x 11.5 cm, a mug 8-12 cm tall, a 13-15" laptop
// 30-36 cm wide) and widened to cover the unusual end of each class.
std::map<Category, std::vector<ParamRange>> makeTables() {
  std::map<Category, std::vector<ParamRange>> t;
  t[Category::Bottle] = {
      {"height", 0.16, 0.32, "m, total height including the cap"},
      {"radius_ratio", 0.11, 0.21, "body radius / height"},
      {"shoulder_fraction", 0.08, 0.25, "height of the shoulder / height"},
      {"neck_fraction", 0.05, 0.28, "height of the neck / height"},
      {"cap_fraction", 0.03, 0.08, "height of the cap / height"},
      {"shoulder_roundness", 0.7, 3.0, "superellipse exponent: <1 concave, 1 cone, 2 round, 3 square"},
      {"neck_ratio", 0.22, 0.5, "neck radius / body radius"},
      {"cap_flare", 1.04, 1.25, "cap radius / neck radius"},
      {"bulge", -0.10, 0.12, "body radius change at the bulge / body radius (<0: waist)"},
      {"bulge_position", 0.3, 0.7, "height of the bulge / body height"},
      {"bottom_rounding", 0.08, 0.35, "bottom edge radius / body radius"},
  };
  t[Category::Bowl] = {
      {"rim_radius", 0.06, 0.11, "m, outer radius at the rim"},
      {"depth_ratio", 0.3, 0.85, "height / rim radius"},
      {"wall_thickness", 0.004, 0.009, "m"},
      {"profile_exponent", 1.6, 4.0, "superellipse exponent of the wall: 2 round, 4 flat-bottomed"},
      {"foot_radius_fraction", 0.3, 0.6, "foot radius / rim radius"},
      {"foot_height_fraction", 0.0, 0.15, "foot height / height"},
  };
  t[Category::Camera] = {
      {"body_width", 0.095, 0.145, "m, along x"},
      {"body_height_ratio", 0.52, 0.78, "body height / width"},
      {"body_depth_ratio", 0.22, 0.5, "body depth / width"},
      {"body_rounding", 0.08, 0.3, "edge radius / half the smaller of height and depth"},
      {"lens_radius_ratio", 0.22, 0.4, "lens radius / body height"},
      {"lens_length", 0.012, 0.085, "m, lens length in front of the body"},
      {"lens_offset_x", -0.12, 0.12, "lens centre x / width (+x: away from the grip)"},
      {"lens_offset_y", -0.08, 0.05, "lens centre y / height"},
      {"lens_front_ratio", 0.85, 1.15, "front barrel radius / lens radius"},
      {"focus_ring_ratio", 1.0, 1.12, "focus ring radius / lens radius"},
      {"lens_recess", 0.002, 0.008, "m, depth of the front glass recess"},
      {"viewfinder_height", 0.0, 0.32, "viewfinder hump height / body height (0: none)"},
      {"viewfinder_width_ratio", 0.28, 0.45, "viewfinder width / body width"},
      {"grip_depth", 0.0, 0.028, "m, how far the grip stands out of the front (0: none)"},
      {"grip_width_ratio", 0.18, 0.28, "grip width / body width"},
      {"shutter_radius", 0.004, 0.007, "m"},
  };
  t[Category::Can] = {
      {"radius", 0.026, 0.05, "m"},
      {"aspect", 0.5, 2.2, "height / diameter"},
      {"neck_fraction", 0.0, 0.1, "height of the top taper / height"},
      {"neck_inset", 0.0, 0.14, "radius lost in the top taper / radius"},
      {"base_inset", 0.03, 0.2, "radius lost in the bottom taper / radius"},
      {"base_taper_fraction", 0.02, 0.08, "height of the bottom taper / height"},
      {"rim_bead", 0.0012, 0.0022, "m, radius of the rolled rim"},
      {"lid_recess", 0.002, 0.007, "m, depth of the lid below the rim"},
      {"bottom_dome", 0.002, 0.01, "m, depth of the domed bottom"},
  };
  t[Category::Laptop] = {
      {"width", 0.28, 0.40, "m, along x (hinge axis)"},
      {"depth_ratio", 0.62, 0.76, "base depth / width"},
      {"base_thickness", 0.012, 0.024, "m"},
      {"lid_thickness", 0.006, 0.011, "m"},
      {"lid_depth_ratio", 0.93, 1.0, "lid length / base depth"},
      {"opening_angle", 70.0, 135.0, "degrees between keyboard base and screen"},
      {"corner_radius", 0.004, 0.016, "m, corner radius seen from above"},
  };
  t[Category::Mug] = {
      {"radius", 0.035, 0.05, "m, outer radius at the bottom"},
      {"height", 0.075, 0.125, "m"},
      {"taper", -0.12, 0.18, "top radius / bottom radius - 1"},
      {"bulge", 0.0, 0.08, "barrel bulge at mid height / radius"},
      {"wall_thickness", 0.003, 0.0065, "m"},
      {"bottom_thickness", 0.005, 0.012, "m"},
      {"bottom_rounding", 0.002, 0.008, "m, outer bottom edge radius"},
      {"handle_top", 0.68, 0.88, "upper handle joint height / height"},
      {"handle_bottom", 0.12, 0.4, "lower handle joint height / height"},
      {"handle_reach", 0.018, 0.04, "m, how far the handle's centre line stands off the wall"},
      {"handle_roundness", 1.5, 4.0, "superellipse exponent: 2 round, 4 squared D"},
      {"handle_skew", -0.35, 0.35, "handle reach change from bottom to top / reach"},
      {"handle_radius", 0.0035, 0.007, "m, radius of the handle's cross-section"},
      {"handle_flat", 0.0, 0.006, "m, extra half width of a flat handle along z"},
  };
  return t;
}

const std::map<Category, std::vector<ParamRange>>& tables() {
  static const auto t = makeTables();
  return t;
}

}  // namespace

const std::vector<ParamRange>& shapeParamRanges(Category category) {
  auto it = tables().find(category);
  if (it == tables().end()) throw std::invalid_argument("shapeParamRanges: no shapes for " + categoryName(category));
  return it->second;
}

ShapeParams sampleShapeParams(Category category, Rng& rng) {
  ShapeParams out;
  for (const auto& r : shapeParamRanges(category)) out.emplace_back(r.name, rng.uniform(r.lo, r.hi));
  return out;
}

double shapeParam(const ShapeParams& params, const std::string& name) {
  for (const auto& [n, v] : params)
    if (n == name) return v;
  throw InputError("shape parameters", "missing parameter '" + name + "'");
}

}  // namespace dtf

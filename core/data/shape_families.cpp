#include "core/data/shape_families.h"

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>

namespace dtf {

namespace {

// The wide tables: the classic names first (ranges that hold every kind below), then the
// wide-only parts. Lengths in metres, angles in degrees, everything else a ratio.
std::map<Category, std::vector<ParamRange>> makeWideTables() {
  std::map<Category, std::vector<ParamRange>> t;
  t[Category::Bottle] = {
      {"height", 0.07, 0.34, "m, total height including the cap"},
      {"radius_ratio", 0.10, 0.30, "body radius / height"},
      {"shoulder_fraction", 0.05, 0.30, "height of the shoulder / height"},
      {"neck_fraction", 0.03, 0.33, "height of the neck / height"},
      {"cap_fraction", 0.03, 0.24, "height of the cap / height"},
      {"shoulder_roundness", 0.7, 3.5, "superellipse exponent: <1 concave, 1 cone, 2 round, 3 square"},
      {"neck_ratio", 0.22, 0.80, "neck radius / body radius"},
      {"cap_flare", 1.02, 1.6, "cap radius / neck radius"},
      {"bulge", -0.12, 0.12, "body radius change at the bulge / body radius (<0: waist)"},
      {"bulge_position", 0.3, 0.7, "height of the bulge / body height"},
      {"bottom_rounding", 0.05, 0.35, "bottom edge radius / body radius"},
      {"handle_reach", 0.0, 0.05, "m, how far a jug handle's centre line stands off the body (0: no handle)"},
      {"handle_radius", 0.006, 0.012, "m, radius of the jug handle's cross-section"},
      {"handle_bottom", 0.35, 0.75, "lower handle joint height / body height"},
      {"handle_top", 0.3, 0.65, "upper handle joint height within the shoulder (0 bottom, 1 neck)"},
      {"oval_ratio", 0.5, 1.0, "body depth along z / width along x below the shoulder (1: round)"},
  };
  t[Category::Bowl] = {
      {"rim_radius", 0.05, 0.13, "m, outer radius at the rim"},
      {"depth_ratio", 0.2, 1.05, "height / rim radius"},
      {"wall_thickness", 0.003, 0.01, "m"},
      {"profile_exponent", 1.4, 4.5, "superellipse exponent of the wall: 2 round, 4 flat-bottomed"},
      {"foot_radius_fraction", 0.3, 0.6, "foot radius / rim radius"},
      {"foot_height_fraction", 0.0, 0.2, "foot height / height"},
      {"foot_ring_width", 0.0, 0.008, "m, width of a foot ring (0: a solid foot)"},
      {"foot_recess", 0.5, 0.95, "depth of the recess inside the foot ring / foot height"},
      {"rim_flare", 0.0, 0.2, "radius the rim flares out by / rim radius (0: none)"},
      {"flare_fraction", 0.2, 0.45, "height over which the flare rises / height"},
  };
  t[Category::Camera] = {
      {"body_width", 0.09, 0.15, "m, along x"},
      {"body_height_ratio", 0.52, 0.82, "body height / width"},
      {"body_depth_ratio", 0.18, 0.7, "body depth / width"},
      {"body_rounding", 0.08, 0.45, "edge radius / half the smaller of height and depth"},
      {"lens_radius_ratio", 0.22, 0.4, "lens radius / body height"},
      {"lens_length", 0.005, 0.11, "m, lens length in front of the body"},
      {"lens_offset_x", -0.12, 0.2, "lens centre x / width (+x: away from the grip)"},
      {"lens_offset_y", -0.08, 0.1, "lens centre y / height"},
      {"lens_front_ratio", 0.85, 1.15, "front barrel radius / lens radius"},
      {"focus_ring_ratio", 1.0, 1.12, "focus ring radius / lens radius"},
      {"lens_recess", 0.002, 0.008, "m, depth of the front glass recess"},
      {"viewfinder_height", 0.0, 0.38, "viewfinder hump height / body height (0: none)"},
      {"viewfinder_width_ratio", 0.28, 0.45, "viewfinder width / body width"},
      {"grip_depth", 0.0, 0.035, "m, how far the grip stands out of the front (0: none)"},
      {"grip_width_ratio", 0.12, 0.28, "grip width / body width"},
      {"shutter_radius", 0.003, 0.008, "m"},
  };
  t[Category::Can] = {
      {"radius", 0.026, 0.055, "m"},
      {"aspect", 0.22, 3.0, "height / diameter"},
      {"neck_fraction", 0.0, 0.1, "height of the top taper / height"},
      {"neck_inset", 0.0, 0.15, "radius lost in the top taper / radius"},
      {"base_inset", 0.01, 0.2, "radius lost in the bottom taper / radius"},
      {"base_taper_fraction", 0.02, 0.1, "height of the bottom taper / height"},
      {"rim_bead", 0.0012, 0.003, "m, radius of the rolled rim"},
      {"lid_recess", 0.002, 0.007, "m, depth of the lid below the rim"},
      {"bottom_dome", 0.001, 0.01, "m, depth of the domed bottom"},
      {"rib_count", 0.0, 8.99, "side ribs (whole part; below 1: none)"},
      {"rib_depth", 0.0005, 0.0015, "m, how deep the ribs press into the wall"},
  };
  t[Category::Laptop] = {
      {"width", 0.24, 0.42, "m, along x (hinge axis)"},
      {"depth_ratio", 0.6, 0.78, "base depth / width"},
      {"base_thickness", 0.008, 0.035, "m"},
      {"lid_thickness", 0.004, 0.014, "m"},
      {"lid_depth_ratio", 0.9, 1.0, "lid length / base depth"},
      {"opening_angle", 20.0, 160.0, "degrees between keyboard base and screen"},
      {"corner_radius", 0.003, 0.02, "m, corner radius seen from above"},
  };
  t[Category::Mug] = {
      {"radius", 0.026, 0.055, "m, outer radius at the bottom"},
      {"height", 0.045, 0.15, "m"},
      {"taper", -0.2, 0.45, "top radius / bottom radius - 1"},
      {"bulge", 0.0, 0.08, "barrel bulge at mid height / radius"},
      {"wall_thickness", 0.0025, 0.009, "m"},
      {"bottom_thickness", 0.004, 0.014, "m"},
      {"bottom_rounding", 0.001, 0.01, "m, outer bottom edge radius"},
      {"handle_top", 0.5, 0.92, "upper handle joint height / height"},
      {"handle_bottom", 0.05, 0.8, "lower handle joint height / height"},
      {"handle_reach", 0.008, 0.045, "m, how far the handle's centre line stands off the wall"},
      {"handle_roundness", 1.5, 7.0, "superellipse exponent: 2 round, 4 squared D"},
      {"handle_skew", -0.4, 0.4, "handle reach change from bottom to top / reach"},
      {"handle_radius", 0.0015, 0.01, "m, radius of the handle's cross-section"},
      {"handle_flat", 0.0, 0.01, "m, extra half width of a flat handle along z"},
  };
  return t;
}

const std::map<Category, std::vector<ParamRange>>& wideTables() {
  static const auto t = makeWideTables();
  return t;
}

// Collects a draw by name and hands it back in the table's order.
class WideDraw {
 public:
  WideDraw(Category category, Rng& rng) : table_(shapeParamRanges(category, ShapeFamilies::Wide)), rng_(rng) {}
  double draw(const std::string& name, double lo, double hi) { return values_[name] = rng_.uniform(lo, hi); }
  double set(const std::string& name, double value) { return values_[name] = value; }
  double get(const std::string& name) const { return values_.at(name); }
  // Index in [0, weights.size()) with the given odds.
  size_t pick(const std::vector<double>& weights) {
    double total = 0;
    for (double w : weights) total += w;
    double u = rng_.uniform() * total;
    for (size_t i = 0; i + 1 < weights.size(); ++i) {
      if (u < weights[i]) return i;
      u -= weights[i];
    }
    return weights.size() - 1;
  }
  double uniform(double lo, double hi) { return rng_.uniform(lo, hi); }
  ShapeParams params() const {
    ShapeParams out;
    for (const auto& r : table_) {
      auto it = values_.find(r.name);
      if (it == values_.end()) throw std::logic_error("wide shape draw: no value for '" + r.name + "'");
      out.emplace_back(r.name, it->second);
    }
    return out;
  }

 private:
  const std::vector<ParamRange>& table_;
  Rng& rng_;
  std::map<std::string, double> values_;
};

// Kinds: mug, short wide cup, tall (tapered) cup, espresso cup; handles round, D / square, thin
// wire, thick, small finger loop or flat ribbon, at any height.
ShapeParams wideMug(Rng& rng) {
  WideDraw d(Category::Mug, rng);
  double R = 0, H = 0;
  switch (d.pick({0.3, 0.25, 0.2, 0.25})) {
    case 0:  // mug
      R = d.draw("radius", 0.035, 0.05), H = d.draw("height", 0.075, 0.125);
      d.draw("taper", -0.12, 0.18);
      d.draw("bulge", 0.0, 0.08);
      break;
    case 1:  // short wide cup
      R = d.draw("radius", 0.038, 0.055), H = d.draw("height", 0.05, 0.08);
      d.draw("taper", 0.0, 0.35);
      d.draw("bulge", 0.0, 0.06);
      break;
    case 2:  // tall cup, flaring or narrowing towards the rim
      R = d.draw("radius", 0.03, 0.042), H = d.draw("height", 0.1, 0.15);
      d.draw("taper", -0.2, 0.45);
      d.draw("bulge", 0.0, 0.04);
      break;
    default:  // espresso cup
      R = d.draw("radius", 0.026, 0.036), H = d.draw("height", 0.045, 0.07);
      d.draw("taper", -0.05, 0.3);
      d.draw("bulge", 0.0, 0.06);
      break;
  }
  d.draw("wall_thickness", 0.0025, std::min(0.009, 0.2 * R));
  d.draw("bottom_thickness", 0.004, std::min(0.014, 0.15 * H));
  d.draw("bottom_rounding", 0.001, 0.01);
  double hr = 0, reach = 0;
  size_t style = d.pick({0.25, 0.2, 0.12, 0.13, 0.15, 0.15});
  if (style == 3 && H < 0.075) style = 0;  // a thick handle needs a tall enough cup
  const bool loop = style == 4;
  switch (style) {
    case 0:  // round
      d.draw("handle_roundness", 1.7, 2.5), hr = d.draw("handle_radius", 0.0035, 0.007);
      d.set("handle_flat", 0), reach = d.uniform(0.015, 0.04);
      break;
    case 1:  // D or square
      d.draw("handle_roundness", 3.5, 7.0), hr = d.draw("handle_radius", 0.003, 0.007);
      d.draw("handle_flat", 0.0, 0.004), reach = d.uniform(0.015, 0.035);
      break;
    case 2:  // thin wire
      d.draw("handle_roundness", 1.5, 4.0), hr = d.draw("handle_radius", 0.0015, 0.0028);
      d.set("handle_flat", 0), reach = d.uniform(0.012, 0.035);
      break;
    case 3:  // thick
      d.draw("handle_roundness", 1.8, 4.0), hr = d.draw("handle_radius", 0.007, 0.01);
      d.draw("handle_flat", 0.0, 0.004), reach = d.uniform(0.025, 0.045);
      break;
    case 4:  // small finger loop
      d.draw("handle_roundness", 1.6, 3.0), hr = d.draw("handle_radius", 0.0028, 0.005);
      d.set("handle_flat", 0), reach = 2 * hr + d.uniform(0.005, 0.01);
      break;
    default:  // flat ribbon
      d.draw("handle_roundness", 1.8, 4.5), hr = d.draw("handle_radius", 0.0022, 0.0035);
      d.draw("handle_flat", 0.004, 0.01), reach = d.uniform(0.015, 0.035);
      break;
  }
  // The hole must stay open: the centre line stands at least a tube diameter and 5 mm off.
  d.set("handle_reach", std::clamp(std::max(reach, 2 * hr + 0.005), 0.008, 0.045));
  d.draw("handle_skew", -0.4, 0.4);
  // Joints anywhere up the wall, at least 2.5 tube radii and 1.2 cm apart (a small loop sits
  // high, a long handle runs nearly the whole height).
  const double top = d.draw("handle_top", 0.5, 0.92);
  const double minSpan = (2.5 * hr + 0.012) / H;
  const double longest = std::max(minSpan, top - 0.05);
  const double span = loop ? std::min(longest, minSpan + d.uniform(0.0, 0.08))
                                               : d.uniform(std::min(longest, std::max(minSpan, 0.3)), longest);
  d.set("handle_bottom", std::clamp(top - span, 0.05, 0.8));
  return d.params();
}

// Kinds: bottle (the classic ranges), wine bottle, short medicine bottle, squeeze or detergent
// bottle (wide, big caps), jug with a handle.
ShapeParams wideBottle(Rng& rng) {
  WideDraw d(Category::Bottle, rng);
  bool handle = false, oval = false;
  switch (d.pick({0.25, 0.15, 0.15, 0.25, 0.2})) {
    case 0:  // bottle
      d.draw("height", 0.16, 0.32), d.draw("radius_ratio", 0.11, 0.21), d.draw("shoulder_fraction", 0.08, 0.25);
      d.draw("neck_fraction", 0.05, 0.28), d.draw("cap_fraction", 0.03, 0.08), d.draw("shoulder_roundness", 0.7, 3.0);
      d.draw("neck_ratio", 0.22, 0.5), d.draw("cap_flare", 1.04, 1.25), d.draw("bulge", -0.10, 0.12);
      d.draw("bottom_rounding", 0.08, 0.35);
      break;
    case 1:  // wine
      d.draw("height", 0.25, 0.34), d.draw("radius_ratio", 0.10, 0.125), d.draw("shoulder_fraction", 0.08, 0.16);
      d.draw("neck_fraction", 0.25, 0.33), d.draw("cap_fraction", 0.03, 0.05), d.draw("shoulder_roundness", 1.6, 2.6);
      d.draw("neck_ratio", 0.28, 0.36), d.draw("cap_flare", 1.02, 1.1), d.draw("bulge", -0.02, 0.02);
      d.draw("bottom_rounding", 0.05, 0.15);
      break;
    case 2:  // medicine / vitamins: short, wide mouth, tall cap
      d.draw("height", 0.07, 0.13), d.draw("radius_ratio", 0.2, 0.3), d.draw("shoulder_fraction", 0.05, 0.12);
      d.draw("neck_fraction", 0.03, 0.08), d.draw("cap_fraction", 0.14, 0.24), d.draw("shoulder_roundness", 1.8, 3.5);
      d.draw("neck_ratio", 0.55, 0.8), d.draw("cap_flare", 1.05, 1.25), d.draw("bulge", -0.03, 0.03);
      d.draw("bottom_rounding", 0.08, 0.25);
      break;
    case 3:  // squeeze / detergent: wide body, big flip or screw cap
      d.draw("height", 0.15, 0.3), d.draw("radius_ratio", 0.15, 0.27), d.draw("shoulder_fraction", 0.1, 0.28);
      d.draw("neck_fraction", 0.03, 0.1), d.draw("cap_fraction", 0.06, 0.14), d.draw("shoulder_roundness", 0.9, 3.0);
      d.draw("neck_ratio", 0.3, 0.6), d.draw("cap_flare", 1.1, 1.6), d.draw("bulge", -0.12, 0.1);
      d.draw("bottom_rounding", 0.08, 0.3);
      oval = true;
      break;
    default:  // jug (bleach, milk): wide body, handle from the body up to the shoulder
      d.draw("height", 0.2, 0.32), d.draw("radius_ratio", 0.17, 0.26), d.draw("shoulder_fraction", 0.15, 0.3);
      d.draw("neck_fraction", 0.05, 0.1), d.draw("cap_fraction", 0.05, 0.09), d.draw("shoulder_roundness", 1.3, 3.0);
      d.draw("neck_ratio", 0.3, 0.45), d.draw("cap_flare", 1.05, 1.3), d.draw("bulge", -0.05, 0.05);
      d.draw("bottom_rounding", 0.08, 0.25);
      handle = true, oval = true;
      break;
  }
  d.draw("bulge_position", 0.3, 0.7);
  d.set("handle_reach", handle ? d.uniform(0.03, 0.05) : 0.0);
  d.draw("handle_radius", 0.006, 0.012);
  d.draw("handle_bottom", 0.35, 0.75);
  d.draw("handle_top", 0.3, 0.65);
  // Squeeze bottles and jugs are mostly oval, never thinner than their round neck.
  const double minOval = std::min(0.9, 1.15 * d.get("neck_ratio") + 0.05);
  d.set("oval_ratio", oval && d.uniform(0, 1) < 0.75 ? d.uniform(std::max(0.5, minOval), 0.9) : 1.0);
  return d.params();
}

// Kinds: bowl (classic), shallow (plates, pasta), deep (cereal, mixing), footed (rice bowl with a
// foot ring); any of them may flare out at the rim.
ShapeParams wideBowl(Rng& rng) {
  WideDraw d(Category::Bowl, rng);
  bool ring = false;
  switch (d.pick({0.3, 0.2, 0.2, 0.3})) {
    case 0:
      d.draw("rim_radius", 0.06, 0.11), d.draw("depth_ratio", 0.3, 0.85), d.draw("profile_exponent", 1.6, 4.0);
      d.draw("foot_radius_fraction", 0.3, 0.6), d.draw("foot_height_fraction", 0.0, 0.15);
      break;
    case 1:  // shallow
      d.draw("rim_radius", 0.07, 0.13), d.draw("depth_ratio", 0.2, 0.4), d.draw("profile_exponent", 1.4, 3.0);
      d.draw("foot_radius_fraction", 0.35, 0.6), d.draw("foot_height_fraction", 0.0, 0.12);
      break;
    case 2:  // deep
      d.draw("rim_radius", 0.05, 0.09), d.draw("depth_ratio", 0.75, 1.05), d.draw("profile_exponent", 1.6, 4.5);
      d.draw("foot_radius_fraction", 0.3, 0.55), d.draw("foot_height_fraction", 0.0, 0.12);
      break;
    default:  // footed
      d.draw("rim_radius", 0.055, 0.1), d.draw("depth_ratio", 0.45, 0.85), d.draw("profile_exponent", 1.6, 3.5);
      d.draw("foot_radius_fraction", 0.35, 0.55), d.draw("foot_height_fraction", 0.1, 0.2);
      ring = true;
      break;
  }
  // Walls of at least 1.5 marching-cubes cells at the default 128 (thinner ones break into slits).
  d.draw("wall_thickness", std::max(0.003, 0.03 * d.get("rim_radius")), 0.01);
  d.set("foot_ring_width", ring ? d.uniform(0.003, 0.008) : 0.0);
  d.draw("foot_recess", 0.5, 0.95);
  // The flare moves both walls out alike at a height, so the wall thins across as it leans out:
  // its slope at the rim, 2 flare R / (flare_fraction h), stays below 0.8.
  const double flareFraction = d.draw("flare_fraction", 0.2, 0.45);
  const double flareCap = std::min(0.2, 0.4 * flareFraction * d.get("depth_ratio"));
  const bool flared = d.uniform(0, 1) < 0.35;
  d.set("rim_flare", flared && flareCap > 0.04 ? d.uniform(0.04, flareCap) : 0.0);
  return d.params();
}

// Kinds: drink can (classic), short tin (tuna, shoe polish), tall thin can, ribbed food tin.
ShapeParams wideCan(Rng& rng) {
  WideDraw d(Category::Can, rng);
  bool ribs = false;
  switch (d.pick({0.35, 0.25, 0.2, 0.2})) {
    case 0:
      d.draw("radius", 0.026, 0.05), d.draw("aspect", 0.5, 2.2), d.draw("neck_fraction", 0.0, 0.1);
      d.draw("neck_inset", 0.0, 0.14), d.draw("base_inset", 0.03, 0.2), d.draw("base_taper_fraction", 0.02, 0.08);
      d.draw("rim_bead", 0.0012, 0.0022), d.draw("lid_recess", 0.002, 0.007), d.draw("bottom_dome", 0.002, 0.01);
      break;
    case 1:  // short tin
      d.draw("radius", 0.04, 0.055), d.draw("aspect", 0.22, 0.45), d.draw("neck_fraction", 0.0, 0.05);
      d.draw("neck_inset", 0.0, 0.05), d.draw("base_inset", 0.01, 0.06), d.draw("base_taper_fraction", 0.03, 0.1);
      d.draw("rim_bead", 0.0015, 0.003), d.draw("lid_recess", 0.002, 0.005), d.draw("bottom_dome", 0.001, 0.004);
      break;
    case 2:  // tall thin
      d.draw("radius", 0.026, 0.034), d.draw("aspect", 1.9, 3.0), d.draw("neck_fraction", 0.03, 0.1);
      d.draw("neck_inset", 0.05, 0.15), d.draw("base_inset", 0.05, 0.2), d.draw("base_taper_fraction", 0.02, 0.06);
      d.draw("rim_bead", 0.0012, 0.002), d.draw("lid_recess", 0.002, 0.006), d.draw("bottom_dome", 0.002, 0.008);
      break;
    default:  // food tin with side ribs
      d.draw("radius", 0.035, 0.055), d.draw("aspect", 0.5, 1.3), d.draw("neck_fraction", 0.0, 0.04);
      d.draw("neck_inset", 0.0, 0.05), d.draw("base_inset", 0.01, 0.05), d.draw("base_taper_fraction", 0.02, 0.06);
      d.draw("rim_bead", 0.0015, 0.003), d.draw("lid_recess", 0.002, 0.005), d.draw("bottom_dome", 0.001, 0.004);
      ribs = true;
      break;
  }
  d.set("rib_count", ribs ? d.uniform(3.0, 8.99) : 0.0);
  d.draw("rib_depth", 0.0005, 0.0015);
  return d.params();
}

// Kinds: thin (ultrabook), ordinary, thick (older or gaming); any screen angle from 20 to 160.
ShapeParams wideLaptop(Rng& rng) {
  WideDraw d(Category::Laptop, rng);
  const double W = d.draw("width", 0.24, 0.42);
  // A lid of at least 1.7 marching-cubes cells at the default 128 when the box diagonal is at its
  // largest (1.6 widths, wide open): 2.3% of the width. A thinner one breaks into slits.
  const double minLid = 0.023 * W;
  switch (d.pick({0.35, 0.4, 0.25})) {
    case 0: d.draw("base_thickness", 0.008, 0.014), d.set("lid_thickness", std::max(minLid, d.uniform(0.004, 0.006))); break;
    case 1: d.draw("base_thickness", 0.012, 0.024), d.draw("lid_thickness", std::max(minLid, 0.006), 0.011); break;
    default: d.draw("base_thickness", 0.022, 0.035), d.draw("lid_thickness", 0.009, 0.014); break;
  }
  d.draw("depth_ratio", 0.6, 0.78), d.draw("lid_depth_ratio", 0.9, 1.0);
  d.draw("opening_angle", 20.0, 160.0), d.draw("corner_radius", 0.003, 0.02);
  return d.params();
}

// Kinds: classic, compact (thin, short lens, no hump), DSLR-like (deep body, big grip, big long
// lens, viewfinder hump).
ShapeParams wideCamera(Rng& rng) {
  WideDraw d(Category::Camera, rng);
  switch (d.pick({0.3, 0.35, 0.35})) {
    case 0:
      d.draw("body_width", 0.095, 0.145), d.draw("body_height_ratio", 0.52, 0.78), d.draw("body_depth_ratio", 0.22, 0.5);
      d.draw("body_rounding", 0.08, 0.3), d.draw("lens_radius_ratio", 0.22, 0.4), d.draw("lens_length", 0.012, 0.085);
      d.draw("lens_offset_x", -0.12, 0.12), d.draw("lens_offset_y", -0.08, 0.05), d.draw("viewfinder_height", 0.0, 0.32);
      d.draw("grip_depth", 0.0, 0.028), d.draw("grip_width_ratio", 0.18, 0.28);
      break;
    case 1:  // compact
      d.draw("body_width", 0.09, 0.115), d.draw("body_height_ratio", 0.52, 0.66), d.draw("body_depth_ratio", 0.18, 0.3);
      d.draw("body_rounding", 0.2, 0.45), d.draw("lens_radius_ratio", 0.24, 0.36), d.draw("lens_length", 0.005, 0.025);
      d.draw("lens_offset_x", 0.0, 0.2), d.draw("lens_offset_y", -0.05, 0.1), d.set("viewfinder_height", 0.0);
      d.draw("grip_depth", 0.0, 0.007), d.draw("grip_width_ratio", 0.12, 0.2);
      break;
    default:  // DSLR
      d.draw("body_width", 0.125, 0.15), d.draw("body_height_ratio", 0.66, 0.82), d.draw("body_depth_ratio", 0.45, 0.7);
      d.draw("body_rounding", 0.1, 0.3), d.draw("lens_radius_ratio", 0.3, 0.4), d.draw("lens_length", 0.05, 0.11);
      d.draw("lens_offset_x", -0.05, 0.08), d.draw("lens_offset_y", -0.08, 0.0), d.draw("viewfinder_height", 0.2, 0.38);
      d.draw("grip_depth", 0.022, 0.035), d.draw("grip_width_ratio", 0.2, 0.28);
      break;
  }
  d.draw("lens_front_ratio", 0.85, 1.15), d.draw("focus_ring_ratio", 1.0, 1.12), d.draw("lens_recess", 0.002, 0.008);
  d.draw("viewfinder_width_ratio", 0.28, 0.45), d.draw("shutter_radius", 0.003, 0.008);
  return d.params();
}

}  // namespace

const std::string& shapeFamiliesName(ShapeFamilies families) {
  static const std::array<std::string, 2> names = {"classic", "wide"};
  return names.at(static_cast<size_t>(families));
}

std::optional<ShapeFamilies> shapeFamiliesFromName(const std::string& name) {
  for (ShapeFamilies f : {ShapeFamilies::Classic, ShapeFamilies::Wide})
    if (shapeFamiliesName(f) == name) return f;
  return std::nullopt;
}

const std::vector<ParamRange>& shapeParamRanges(Category category, ShapeFamilies families) {
  if (families == ShapeFamilies::Classic) return shapeParamRanges(category);
  auto it = wideTables().find(category);
  if (it == wideTables().end()) throw std::invalid_argument("shapeParamRanges: no shapes for " + categoryName(category));
  return it->second;
}

ShapeParams sampleShapeParams(Category category, ShapeFamilies families, Rng& rng) {
  if (families == ShapeFamilies::Classic) return sampleShapeParams(category, rng);
  switch (category) {
    case Category::Bottle: return wideBottle(rng);
    case Category::Bowl: return wideBowl(rng);
    case Category::Camera: return wideCamera(rng);
    case Category::Can: return wideCan(rng);
    case Category::Laptop: return wideLaptop(rng);
    case Category::Mug: return wideMug(rng);
    default: throw std::invalid_argument("sampleShapeParams: no shapes for " + categoryName(category));
  }
}

ShapeInstance generateShape(Category category, uint64_t seed, ShapeFamilies families, const ShapeMeshOptions& options) {
  if (families == ShapeFamilies::Classic) return generateShape(category, seed, options);
  Rng rng(hashSeeds(seed, 0x5ba9e5ULL));  // the stream generateShape(category, seed) draws from
  return generateShape(category, sampleShapeParams(category, families, rng), options);
}

double shapeParamOr(const ShapeParams& params, const std::string& name, double fallback) {
  for (const auto& [n, v] : params)
    if (n == name) return v;
  return fallback;
}

}  // namespace dtf

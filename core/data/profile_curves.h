// Building blocks for the 2D cross-sections of the revolved shapes: fillets, arcs, subdivision.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace dtf {

// A polyline through `corners` (first and last kept sharp) with every interior corner i replaced by
// a circular fillet of radius radii[i] (0 keeps it sharp), each arc sampled every `maxAngle` radians.
// Radii shrink where the neighbouring segments are too short for them.
std::vector<Eigen::Vector2f> filletPolyline(const std::vector<Eigen::Vector2f>& corners,
                                            const std::vector<float>& radii, float maxAngle = 0.2f);

// Appends the arc of `centre` and `radius` from angle a0 to a1 (radians, counter-clockwise when
// a1 > a0), both ends included, one point every `maxAngle` at most.
void appendArc(std::vector<Eigen::Vector2f>& out, const Eigen::Vector2f& centre, float radius, float a0, float a1,
               float maxAngle = 0.2f);

// Inserts points so that no segment is longer than maxLength.
std::vector<Eigen::Vector2f> subdividePolyline(const std::vector<Eigen::Vector2f>& pts, float maxLength);

// Sign-preserving power: sign(x) |x|^e.
float signedPow(float x, float e);

}  // namespace dtf

// Ground-truth clouds made to look like what the detector's masks give at test time, for
// training the point classifier: the detector's masks are coarse (a quarter of the input
// resolution), so their edges take in table and neighbouring objects and miss parts of thin ones.
#pragma once
#include <Eigen/Core>
#include <random>
#include <vector>

#include "nets/classifier/config.h"

namespace dtf::nets {

// `points` spoiled by the options' chances: some replaced by `neighbour`'s points (another
// object, moved to touch this one's side), the points beyond a random plane dropped (never more
// than maxCutFraction, never below half), and every point jittered. Either cloud may be empty
// (nothing is mixed in; an empty `points` stays empty).
std::vector<Eigen::Vector3f> spoilLikeADetectorMask(const std::vector<Eigen::Vector3f>& points,
                                                    const std::vector<Eigen::Vector3f>& neighbour,
                                                    const PointClassifierAugmentation& options, std::mt19937& rng);

}  // namespace dtf::nets

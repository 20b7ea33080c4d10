// The JSON keys of a PointNet++ encoder section, shared by the pose and the point-classifier
// configs (each adds the key of its own last layer), and the check that ties the centroid counts
// to the points fed in.
#pragma once
#include <cstdint>
#include <limits>
#include <string>

#include "core/common/error.h"
#include "core/training/config_fields.h"

namespace dtf::nets {

template <typename E>
ConfigFields<E> setAbstractionFields() {
  constexpr double kMax = static_cast<double>(std::numeric_limits<int64_t>::max());
  ConfigFields<E> f;
  f.field("sa1_centroids", &E::sa1Centroids)
      .field("sa2_centroids", &E::sa2Centroids)
      .field("neighbours", &E::neighbours, 1, kMax)
      .field("sa1_radius", &E::sa1Radius)
      .field("sa2_radius", &E::sa2Radius)
      .field("width", &E::width, 1, kMax)
      .check([](const E& e, const std::string& where) {
        if (!(e.sa1Radius > 0) || !(e.sa2Radius > 0)) throw InputError(where, "sa1_radius and sa2_radius must be > 0");
      });
  return f;
}

inline void checkEncoderCentroids(int64_t points, int64_t sa1Centroids, int64_t sa2Centroids,
                                  const std::string& where) {
  if (points < 16) throw InputError(where, "points must be at least 16");
  if (sa1Centroids > points || sa2Centroids > sa1Centroids || sa2Centroids < 1)
    throw InputError(where, "encoder centroids must satisfy 1 <= sa2_centroids <= sa1_centroids <= points");
}

}  // namespace dtf::nets

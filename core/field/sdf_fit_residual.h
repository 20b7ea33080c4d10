// How well a shape explains points: the mean of min(|SDF|, clamp) over the points' SDF values.
// The clamp keeps a few points off the shape (mask bleed, another object) from deciding. Shared
// by the category check's shape set and the heading search.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace dtf::field {

// Empty: clamp (nothing is explained).
inline float clampedMeanAbs(const std::vector<float>& sdf, float clamp) {
  double sum = 0;
  for (float s : sdf) sum += std::min(std::abs(s), clamp);
  return sdf.empty() ? clamp : static_cast<float>(sum / static_cast<double>(sdf.size()));
}

}  // namespace dtf::field

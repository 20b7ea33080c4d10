// The median of measured values (timings above all): the middle one, or the mean of the two
// middle ones for an even count; 0 for none. One definition, so that every printed median means
// the same.
#pragma once
#include <algorithm>
#include <vector>

namespace dtf {

inline double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace dtf

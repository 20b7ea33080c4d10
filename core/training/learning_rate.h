// The learning rates a training config may hold. Adam moves every weight by about the rate at each
// step, so a rate above 1 can only diverge; NaN, infinite or absurd rates are refused when the
// config is read instead of training to the end on NaN weights.
#pragma once
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/common/error.h"

namespace dtf {

constexpr double kMaxLearningRate = 1.0;

// lr finite and in (0, kMaxLearningRate]; 0 is allowed too where zeroAllowed (a final rate, or a
// fine-tuning rate that 0 turns off). Throws InputError(where, "field 'key' ...").
inline void checkLearningRate(double lr, const std::string& key, const std::string& where, bool zeroAllowed = false) {
  const bool ok = std::isfinite(lr) && lr <= kMaxLearningRate && (lr > 0 || (zeroAllowed && lr == 0));
  if (ok) return;
  std::ostringstream s;
  s << "field '" << key << "' is " << lr << ": a learning rate must be in " << (zeroAllowed ? "[0, 1]" : "(0, 1]")
    << " (Adam moves each weight by about the rate at every step)";
  throw InputError(where, s.str());
}

// The schedule every trainer uses: from lr at step 0 down to lrFinal at step steps - 1 along half a
// cosine (lr throughout when steps <= 1).
inline double cosineLearningRate(double lr, double lrFinal, int64_t steps, int64_t step) {
  if (steps <= 1) return lr;
  const double a = static_cast<double>(step) / static_cast<double>(steps - 1);
  return lrFinal + 0.5 * (lr - lrFinal) * (1 + std::cos(M_PI * a));
}

}  // namespace dtf

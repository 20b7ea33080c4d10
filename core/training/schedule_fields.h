// The JSON "training" section that the pose and point-classifier configs share: a cosine-decayed
// Adam schedule, its logging and checkpoints. Any options struct with these members reads it.
#pragma once
#include <cstdint>
#include <limits>
#include <string>

#include "core/training/config_fields.h"
#include "core/training/learning_rate.h"

namespace dtf {

template <typename T>
ConfigFields<T> trainingScheduleFields() {
  constexpr double kMax = static_cast<double>(std::numeric_limits<int64_t>::max());
  ConfigFields<T> f;
  f.field("steps", &T::steps, 0, kMax)
      .field("batch", &T::batch, 1, kMax)
      .field("lr", &T::learningRate)
      .field("lr_final", &T::learningRateFinal)
      .field("min_points", &T::minPoints)
      .field("log_every", &T::logEvery, 1, kMax)
      .field("checkpoint_every", &T::checkpointEvery, 1, kMax)
      .field("seed", &T::seed)
      .check([](const T& t, const std::string& where) {
        checkLearningRate(t.learningRate, "lr", where);
        checkLearningRate(t.learningRateFinal, "lr_final", where, true);
      });
  return f;
}

}  // namespace dtf

// A training loss that turns NaN or infinite (NaN in the training data, a learning rate far too
// high) stops the run at that step instead of training on to the end with NaN weights. Each
// trainer reads its loss terms before the optimiser step, so the weights and checkpoints it
// leaves behind are those of the last finite step.
#pragma once
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dtf {

class TrainingDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws TrainingDiverged("<when>: <name> loss is NaN; <hint>") for the first non-finite term in
// order (list the parts before the total, so that the message names the one that went wrong).
inline void checkLossFinite(const std::string& when, const std::vector<std::pair<std::string, double>>& terms,
                            const std::string& hint) {
  for (const auto& [name, value] : terms) {
    if (std::isfinite(value)) continue;
    const char* what = std::isnan(value) ? "NaN" : "infinite";
    throw TrainingDiverged(when + ": " + name + " loss is " + what + (hint.empty() ? "" : "; " + hint));
  }
}

// The hint every trainer gives: the learning rate in use and where the last checkpoint is (empty:
// none yet).
inline std::string divergenceHint(double learningRate, const std::string& checkpoint) {
  std::ostringstream s;
  s.precision(3);
  s << "training stopped (learning rate " << learningRate << "; NaN in the training data, or too high a rate, "
    << "makes the loss diverge)";
  if (!checkpoint.empty()) s << "; the last checkpoint is in " << checkpoint;
  return s.str();
}

}  // namespace dtf

#include "nets/training/weights_check.h"

#include "core/common/error.h"

namespace dtf::nets {

void requireUsableWeights(torch::nn::Module& module, const std::filesystem::path& file) {
  torch::NoGradGuard noGrad;
  auto requireFinite = [&](const std::string& name, const torch::Tensor& t) {
    if (!t.defined() || !t.is_floating_point() || t.numel() == 0) return;
    const int64_t bad = (~torch::isfinite(t)).sum().item<int64_t>();
    if (bad > 0)
      throw InputError(file.string(), "tensor '" + name + "' holds " + std::to_string(bad) + " non-finite value(s) (NaN or " +
                                          "infinity) of " + std::to_string(t.numel()) + ": the weights are corrupt");
  };
  int64_t parameters = 0, values = 0, nonzero = 0;
  for (const auto& p : module.named_parameters()) {
    requireFinite(p.key(), p.value());
    ++parameters;
    values += p.value().numel();
    if (nonzero == 0) nonzero = p.value().count_nonzero().item<int64_t>();
  }
  for (const auto& b : module.named_buffers()) requireFinite(b.key(), b.value());
  if (parameters > 0 && nonzero == 0)
    throw InputError(file.string(), "every weight is zero (" + std::to_string(parameters) + " tensors, " +
                                        std::to_string(values) + " values): a blank or wiped model, not a trained one");
}

}  // namespace dtf::nets

#include "nets/field/code_inference.h"

#include "nets/training/frozen_weights.h"

#include <chrono>
#include <random>

namespace dtf::nets {

CodeFitData fitDataFromSdfSamples(const SdfSamples& samples, float surfaceFraction) {
  CodeFitData d;
  d.points = samples.points;
  d.sdf = samples.sdf;
  if (!samples.surfacePoints.empty() && surfaceFraction > 0 && surfaceFraction < 1) {
    size_t want = static_cast<size_t>(samples.points.size() * surfaceFraction / (1 - surfaceFraction));
    size_t step = std::max<size_t>(1, samples.surfacePoints.size() / std::max<size_t>(1, want));
    for (size_t i = 0; i < samples.surfacePoints.size(); i += step) {
      d.points.push_back(samples.surfacePoints[i]);
      d.sdf.push_back(0.f);
    }
  }
  return d;
}

CodeFitData fitDataFromObservedPoints(const std::vector<Eigen::Vector3f>& points,
                                      const std::optional<Eigen::Vector3f>& viewDirection, uint32_t seed) {
  CodeFitData d;
  d.points = points;
  d.sdf.assign(points.size(), 0.f);
  if (viewDirection) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.005f, 0.05f);
    for (const auto& p : points) d.outsidePoints.push_back(p - u(rng) * *viewDirection);
  }
  return d;
}

CodeFitResult fitCode(FieldModel& model, Category category, FitTarget target, const CodeFitData& data,
                      torch::Device device, uint32_t seed, const CodeFitProgress& progress) {
  if (data.points.empty()) throw std::invalid_argument("fitCode: no points to fit");
  auto start = std::chrono::steady_clock::now();
  const FieldConfig& cfg = model.net->config;
  DeformableTemplateFieldImpl& net = *model.net;
  net.to(device);
  net.eval();
  // Only the code is optimised; the field's weights are constant for this fit and trainable again
  // after it (a caller that goes on training the model is not left with a frozen one).
  FrozenWeights frozen(net);
  torch::manual_seed(seed);
  auto toTensor = [&](const std::vector<Eigen::Vector3f>& v) {
    return torch::from_blob(const_cast<float*>(v.data()->data()), {static_cast<long>(v.size()), 3}).clone().to(device);
  };
  torch::Tensor pts = toTensor(data.points);
  torch::Tensor sdf = torch::tensor(data.sdf).to(device);
  torch::Tensor outside = data.outsidePoints.empty() ? torch::Tensor() : toTensor(data.outsidePoints);
  torch::Tensor g = net.categoryCodes[categoryIndex(category)].unsqueeze(0).clone();
  torch::Tensor code = target == FitTarget::DeformationCode ? torch::zeros({1, cfg.deformCodeDim}, g.options())
                                                            : g.clone();
  code.set_requires_grad(true);
  torch::optim::Adam optimizer({code}, torch::optim::AdamOptions(cfg.inferenceLr));
  const long n = pts.size(0), batch = std::min<long>(n, cfg.inferencePoints);
  auto predict = [&](const torch::Tensor& p) {
    return target == FitTarget::DeformationCode ? net.deformedSdf(p, code, g).sdf : net.templateSdf(p, code);
  };
  double last = 0;
  for (int step = 0; step < cfg.inferenceSteps; ++step) {
    torch::Tensor idx = torch::randint(n, {batch}, torch::TensorOptions().dtype(torch::kInt64).device(device));
    optimizer.zero_grad();
    torch::Tensor dataLoss = clampedL1(predict(pts.index_select(0, idx)), sdf.index_select(0, idx), cfg.sdfClamp);
    torch::Tensor loss = dataLoss + cfg.inferenceCodeRegularization * code.pow(2).sum();
    if (outside.defined()) {
      long m = std::min<long>(outside.size(0), batch / 2);
      torch::Tensor oi = torch::randint(outside.size(0), {m}, idx.options());
      loss = loss + torch::relu(-predict(outside.index_select(0, oi))).mean();
    }
    loss.backward();
    optimizer.step();
    last = dataLoss.item<double>();
    if (progress) progress(step + 1, cfg.inferenceSteps);
  }
  CodeFitResult r;
  torch::Tensor c = code.detach().to(torch::kCPU).contiguous().reshape({-1});
  std::vector<float> values(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  torch::Tensor gc = g.to(torch::kCPU).contiguous().reshape({-1});
  std::vector<float> gv(gc.data_ptr<float>(), gc.data_ptr<float>() + gc.numel());
  if (target == FitTarget::DeformationCode)
    r.code = {category, true, gv, values};
  else
    r.code = {category, false, values, {}};
  r.finalLoss = last;
  r.steps = cfg.inferenceSteps;
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

CodeFitResult fitCodeAnyCategory(FieldModel& model, FitTarget target, const CodeFitData& data, torch::Device device,
                                 uint32_t seed, const CodeFitProgress& progress) {
  CodeFitResult best;
  bool have = false;
  double ms = 0;
  const int steps = model.net->config.inferenceSteps, all = steps * static_cast<int>(kCategories.size());
  for (size_t k = 0; k < kCategories.size(); ++k) {
    const Category c = kCategories[k];
    CodeFitProgress each;
    if (progress) each = [&](int done, int) { progress(static_cast<int>(k) * steps + done, all); };
    CodeFitResult r = fitCode(model, c, target, data, device, seed, each);
    ms += r.milliseconds;
    if (!have || r.finalLoss < best.finalLoss) best = r, have = true;
  }
  best.milliseconds = ms;
  return best;
}

}  // namespace dtf::nets

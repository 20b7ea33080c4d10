#include "core/nets/field_trainer.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/nets/field_batch_sampler.h"
#include "core/nets/field_model_io.h"

namespace dtf::nets {
namespace {

using Clock = std::chrono::steady_clock;

double lrFactor(int step, int steps) {
  double t = static_cast<double>(step) / std::max(1, steps);
  return t < 0.6 ? 1.0 : t < 0.85 ? 0.3 : 0.1;
}

struct Checkpoint {
  std::filesystem::path dir;
  std::filesystem::path model() const { return dir / "checkpoint_model.pt"; }
  std::filesystem::path optimizer() const { return dir / "checkpoint_optimizer.pt"; }
  std::filesystem::path state() const { return dir / "checkpoint.json"; }
};

nlohmann::json logToJson(const std::vector<LossRow>& log) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : log) a.push_back({r.stage, r.step, r.seconds, r.loss, r.sdfLoss});
  return a;
}

std::vector<LossRow> logFromJson(const nlohmann::json& a) {
  std::vector<LossRow> log;
  for (const auto& r : a) log.push_back({r[0].get<int>(), r[1].get<int>(), r[2].get<double>(), r[3].get<double>(), r[4].get<double>()});
  return log;
}

class StageRunner {
 public:
  StageRunner(FieldModel& model, const FieldBatchSampler& sampler, const FieldTrainingOptions& options,
              FieldTrainingReport& report)
      : model_(model), net_(*model.net), cfg_(model.net->config), sampler_(sampler), options_(options), report_(report) {}

  bool stopped() const { return stopped_; }

  void run(int stage, int startStep) {
    const int steps = stage == 1 ? cfg_.stage1Steps : cfg_.stage2Steps;
    if (stopped_ || startStep >= steps) return;
    auto optimizer = makeOptimizer(stage);
    Checkpoint ck{options_.checkpointDir};
    if (startStep > 0) {
      try {
        torch::serialize::InputArchive archive;
        archive.load_from(ck.optimizer().string(), options_.device);
        optimizer->load(archive);
      } catch (const c10::Error& e) {
        throw InputError(ck.optimizer().string(), "cannot read optimizer checkpoint: " +
                                                      std::string(e.what_without_backtrace()).substr(0, 200));
      }
    }
    std::vector<double> baseLr;
    for (auto& g : optimizer->param_groups()) baseLr.push_back(static_cast<torch::optim::AdamOptions&>(g.options()).lr());
    // Per-instance g for stage 2 (fixed while D trains unless T is fine-tuned; g stays the mean of z).
    torch::Tensor catIdx = torch::tensor(model_.categoryIndices(), torch::kInt64).to(options_.device);
    const int64_t pointsPerStep = static_cast<int64_t>(cfg_.instancesPerStep) * cfg_.pointsPerInstance;
    const double previous = report_.stageSeconds[stage - 1];
    auto start = Clock::now();
    double windowLoss = 0, windowSdf = 0;
    int windowCount = 0;
    net_.train();
    for (int step = startStep + 1; step <= steps; ++step) {
      for (size_t g = 0; g < baseLr.size(); ++g)
        static_cast<torch::optim::AdamOptions&>(optimizer->param_groups()[g].options()).lr(baseLr[g] * lrFactor(step - 1, steps));
      // Every random draw of a step (batch, smoothness directions) seeded by the step, so that a
      // resumed run trains exactly as the uninterrupted one would have.
      torch::manual_seed(static_cast<uint64_t>(cfg_.seed) * 1000003u + static_cast<uint64_t>(stage) * 100003u +
                         static_cast<uint64_t>(step));
      FieldBatch batch = sampler_.sample(cfg_.instancesPerStep, cfg_.pointsPerInstance, cfg_.surfaceFraction);
      optimizer->zero_grad();
      torch::Tensor sdfLoss, loss;
      if (stage == 1) {
        torch::Tensor z = net_.templateCodes.index_select(0, batch.instance);
        sdfLoss = clampedL1(net_.templateSdf(batch.points, z), batch.sdf, cfg_.sdfClamp);
        torch::Tensor reg = net_.templateCodes.index_select(0, batch.batchInstances).pow(2).sum(1).mean();
        loss = sdfLoss + cfg_.codeRegularization * reg;
      } else {
        torch::Tensor g = net_.categoryCodes.index_select(0, catIdx.index_select(0, batch.instance));
        torch::Tensor v = net_.deformCodes.index_select(0, batch.instance);
        DeformedSdf out = net_.deformedSdf(batch.points, v, g);
        sdfLoss = clampedL1(out.sdf, batch.sdf, cfg_.sdfClamp);
        torch::Tensor reg = net_.deformCodes.index_select(0, batch.batchInstances).pow(2).sum(1).mean();
        loss = sdfLoss + cfg_.codeRegularization * reg + cfg_.correctionWeight * out.correction.abs().mean() +
               cfg_.offsetWeight * out.offset.pow(2).sum(1).mean();
        if (cfg_.smoothnessWeight > 0) {
          // Offsets of nearby points should agree: a finite-difference estimate of |J_o|^2 on a
          // quarter of the batch (the full Jacobian would need three extra backward passes).
          const int64_t m = std::max<int64_t>(1, batch.points.size(0) / 4);
          torch::Tensor e = torch::randn({m, 3}, batch.points.options());
          e = e / e.norm(2, 1, true).clamp_min(1e-6) * cfg_.smoothnessStep;
          torch::Tensor o2 = net_.deformNet->forward(batch.points.slice(0, 0, m) + e, v.slice(0, 0, m)).slice(1, 0, 3);
          torch::Tensor diff = (o2 - out.offset.slice(0, 0, m)).pow(2).sum(1).mean() /
                               (cfg_.smoothnessStep * cfg_.smoothnessStep);
          loss = loss + cfg_.smoothnessWeight * diff;
        }
      }
      loss.backward();
      optimizer->step();
      double l = loss.item<double>(), s = sdfLoss.item<double>();
      windowLoss += l;
      windowSdf += s;
      ++windowCount;
      double seconds = previous + std::chrono::duration<double>(Clock::now() - start).count();
      report_.stageSeconds[stage - 1] = seconds;
      report_.pointsPerSecond[stage - 1] = pointsPerStep * (step - startStep) /
                                           std::max(1e-9, seconds - previous);
      if (step % std::max(1, cfg_.logEvery) == 0 || step == steps) {
        report_.log.push_back({stage, step, seconds, windowLoss / windowCount, windowSdf / windowCount});
        windowLoss = windowSdf = 0;
        windowCount = 0;
      }
      if (options_.onStep) options_.onStep({stage, step, steps, l, report_.pointsPerSecond[stage - 1]});
      if (!options_.checkpointDir.empty() && cfg_.checkpointEvery > 0 && step % cfg_.checkpointEvery == 0 && step < steps)
        writeCheckpoint(stage, step, *optimizer);
      if (stage == options_.stopAfterStage && step == options_.stopAfterStep) {
        stopped_ = true;
        return;
      }
    }
    if (stage == 1) net_.updateCategoryCodes(model_.categoryIndices());
    if (!options_.checkpointDir.empty()) writeCheckpoint(stage, steps, *optimizer);
  }

 private:
  std::unique_ptr<torch::optim::Adam> makeOptimizer(int stage) {
    std::vector<torch::optim::OptimizerParamGroup> groups;
    auto group = [&](std::vector<torch::Tensor> params, double lr) {
      for (auto& p : params) p.set_requires_grad(true);
      groups.emplace_back(params, std::make_unique<torch::optim::AdamOptions>(lr));
    };
    auto freeze = [](std::vector<torch::Tensor> params) {
      for (auto& p : params) p.set_requires_grad(false);
    };
    if (stage == 1) {
      freeze(net_.deformNet->parameters());
      freeze({net_.deformCodes});
      group(net_.templateNet->parameters(), cfg_.stage1NetLr);
      group({net_.templateCodes}, cfg_.stage1CodeLr);
    } else {
      freeze({net_.templateCodes});
      if (cfg_.templateFineTuneLr > 0)
        group(net_.templateNet->parameters(), cfg_.templateFineTuneLr);
      else
        freeze(net_.templateNet->parameters());
      group(net_.deformNet->parameters(), cfg_.stage2NetLr);
      group({net_.deformCodes}, cfg_.stage2CodeLr);
    }
    return std::make_unique<torch::optim::Adam>(std::move(groups));
  }

  void writeCheckpoint(int stage, int step, torch::optim::Adam& optimizer) {
    Checkpoint ck{options_.checkpointDir};
    std::filesystem::create_directories(ck.dir);
    saveModuleState(net_, ck.model());
    writeFileAtomically(ck.optimizer(), [&](const std::filesystem::path& tmp) {
      torch::serialize::OutputArchive archive;
      optimizer.save(archive);
      archive.save_to(tmp.string());
    });
    nlohmann::json j{{"stage", stage},
                     {"step", step},
                     {"stage_seconds", {report_.stageSeconds[0], report_.stageSeconds[1]}},
                     {"config", fieldConfigToJson(cfg_)},
                     {"instances", model_.names},
                     {"log", logToJson(report_.log)}};
    // Written last: the json is what says a checkpoint exists.
    writeBytesAtomically(ck.state(), j.dump() + "\n");
  }

  FieldModel& model_;
  DeformableTemplateFieldImpl& net_;
  const FieldConfig& cfg_;
  const FieldBatchSampler& sampler_;
  const FieldTrainingOptions& options_;
  FieldTrainingReport& report_;
  bool stopped_ = false;
};

}  // namespace

nlohmann::json FieldTrainingReport::toJson() const {
  return {{"stage1_seconds", stageSeconds[0]},
          {"stage2_seconds", stageSeconds[1]},
          {"stage1_points_per_second", pointsPerSecond[0]},
          {"stage2_points_per_second", pointsPerSecond[1]}};
}

FieldModel makeFieldModel(const FieldConfig& config, const std::vector<FieldShape>& shapes) {
  torch::manual_seed(config.seed);
  std::vector<std::string> names;
  std::vector<Category> categories;
  for (const auto& s : shapes) {
    names.push_back(s.name);
    categories.push_back(s.category);
  }
  return FieldModel(config, names, categories);
}

FieldTrainingReport trainField(FieldModel& model, const std::vector<FieldShape>& shapes,
                               const FieldTrainingOptions& options) {
  if (shapes.size() != model.names.size()) throw std::invalid_argument("trainField: model and shapes differ in count");
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name != model.names[i]) throw std::invalid_argument("trainField: instance order differs at " + shapes[i].name);
  FieldTrainingReport report;
  int startStage = 1, startStep = 0;
  Checkpoint ck{options.checkpointDir};
  model.net->to(options.device);
  if (options.resume && !ck.dir.empty() && std::filesystem::exists(ck.state())) {
    std::ifstream in(ck.state());
    nlohmann::json j;
    try {
      in >> j;
      startStage = j.at("stage").get<int>();
      startStep = j.at("step").get<int>();
      report.stageSeconds[0] = j.at("stage_seconds")[0].get<double>();
      report.stageSeconds[1] = j.at("stage_seconds")[1].get<double>();
      report.log = logFromJson(j.at("log"));
      if (j.at("instances").get<std::vector<std::string>>() != model.names)
        throw InputError(ck.state().string(), "checkpoint was trained on other instances than --data holds");
      if (!sameArchitecture(fieldConfigFromJson(j.at("config"), ck.state().string()), model.net->config))
        throw InputError(ck.state().string(), "checkpoint's network sizes differ from the config");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(ck.state().string(), std::string("bad checkpoint: ") + e.what());
    }
    loadModuleState(*model.net, ck.model(), options.device);
    report.resumedStage = startStage;
    report.resumedStep = startStep;
    // A finished stage 1 resumes as the start of stage 2.
    int s1 = model.net->config.stage1Steps;
    if (startStage == 1 && startStep >= s1) {
      startStage = 2;
      startStep = 0;
    }
  }
  FieldBatchSampler sampler(shapes, options.device);
  StageRunner runner(model, sampler, options, report);
  if (startStage == 1) runner.run(1, startStep);
  runner.run(2, startStage == 2 ? startStep : 0);
  report.stopped = runner.stopped();
  for (auto& p : model.net->parameters()) p.set_requires_grad(false);
  model.net->eval();
  return report;
}

void writeLossCsv(const std::filesystem::path& file, const std::vector<LossRow>& log) {
  std::ostringstream s;
  s << "stage,step,seconds,loss,sdf_loss\n";
  for (const auto& r : log) s << r.stage << "," << r.step << "," << r.seconds << "," << r.loss << "," << r.sdfLoss << "\n";
  writeBytesAtomically(file, s.str());
}

}  // namespace dtf::nets

#include "nets/field/trainer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/number_format.h"
#include "core/common/text_file.h"
#include "core/training/interrupt.h"
#include "core/training/loss_plot.h"
#include "nets/field/batch_sampler.h"
#include "nets/field/model_io.h"
#include "nets/training/module_state.h"
#include "nets/training/training_loop.h"

namespace dtf::nets {
namespace {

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
  bool interrupted() const { return interrupted_; }
  int stoppedStage() const { return stoppedStage_; }
  int stoppedStep() const { return stoppedStep_; }
  // The log window (loss and SDF sums, count) the resumed stage continues.
  void resumeWindow(const std::vector<double>& w) { window_ = w; }

  void run(int stage, int startStep) {
    const int steps = stage == 1 ? cfg_.stage1Steps : cfg_.stage2Steps;
    if (stopped_ || startStep >= steps) return;
    if (trainingInterruptRequested()) {  // arrived at the end of the previous stage
      stopped_ = interrupted_ = true;
      stoppedStage_ = stage == 2 && startStep == 0 ? 1 : stage;
      stoppedStep_ = stage == 2 && startStep == 0 ? cfg_.stage1Steps : startStep;
      return;
    }
    auto optimizer = makeOptimizer(stage);
    Checkpoint ck{options_.checkpointDir};
    // The rows of the stages before this one; this stage's are the loop's.
    std::vector<LossRow> earlier, resumedRows;
    for (const LossRow& r : report_.log) (r.stage < stage ? earlier : resumedRows).push_back(r);
    auto allRows = [&earlier, stage](const std::vector<TrainingLogRow>& rows) {
      std::vector<LossRow> log = earlier;
      for (const auto& r : rows) log.push_back({stage, static_cast<int>(r.step), r.cells[2], r.cells[0], r.cells[1]});
      return log;
    };
    TrainingLoopSpec spec;
    spec.steps = steps;
    spec.logEvery = std::max(1, cfg_.logEvery);
    spec.checkpointEvery = options_.checkpointDir.empty() ? 0 : cfg_.checkpointEvery;
    spec.stopAfterStep = stage == options_.stopAfterStage ? options_.stopAfterStep : 0;
    spec.resume = startStep > 0;
    spec.group = options_.group;
    if (!options_.checkpointDir.empty()) {
      CheckpointStore store;
      store.save = [&, stage](const CheckpointState& state, const std::vector<TrainingLogRow>& rows) {
        report_.stageSeconds[stage - 1] = state.seconds;
        report_.log = allRows(rows);
        writeCheckpoint(stage, static_cast<int>(state.step), *optimizer, state.window);
      };
      store.load = [&]() -> std::optional<std::pair<CheckpointState, std::optional<std::vector<TrainingLogRow>>>> {
        try {
          torch::serialize::InputArchive archive;
          archive.load_from(ck.optimizer().string(), options_.device);
          optimizer->load(archive);
        } catch (const c10::Error& e) {
          throw InputError(ck.optimizer().string(), "cannot read optimizer checkpoint: " +
                                                        std::string(e.what_without_backtrace()).substr(0, 200));
        }
        std::vector<TrainingLogRow> rows;
        for (const LossRow& r : resumedRows) rows.push_back({r.step, {r.loss, r.sdfLoss, r.seconds}});
        return std::make_pair(CheckpointState{startStep, report_.stageSeconds[stage - 1], window_}, std::move(rows));
      };
      store.exists = [ck] { return std::filesystem::exists(ck.state()); };
      store.location = ck.dir.string();
      spec.checkpoint = std::move(store);
    }
    // lr of every group: its rate times the step's factor.
    spec.learningRate = [steps](int64_t step, double baseLr) { return baseLr * lrFactor(static_cast<int>(step), steps); };
    spec.when = [stage, steps](int64_t step) {
      return "stage " + std::to_string(stage) + " step " + std::to_string(step + 1) + " of " + std::to_string(steps);
    };
    spec.row = [](const std::vector<double>& sums, int count, double, double seconds, double) {
      return std::vector<double>{sums[0] / count, sums[1] / count, seconds};
    };
    const int64_t pointsPerStep = static_cast<int64_t>(cfg_.instancesPerStep) * cfg_.pointsPerInstance;
    spec.progress = options_.progress;
    spec.label = "stage " + std::to_string(stage);
    spec.progressSuffix = [&, stage](const TrainingLogRow& r) {
      std::ostringstream s;
      s << "loss " << r.cells[0] << " " << rounded(report_.pointsPerSecond[stage - 1] / 1000) << "k pts/s";
      return s.str();
    };
    spec.onStep = [&, stage, steps](const StepReport& s) {
      report_.stageSeconds[stage - 1] = s.seconds;
      report_.pointsPerSecond[stage - 1] = pointsPerStep * (s.done - startStep) / std::max(1e-9, s.runSeconds);
      if (options_.onStep)
        options_.onStep({stage, static_cast<int>(s.done), steps, s.logged[0], report_.pointsPerSecond[stage - 1]});
    };
    // Per-instance g for stage 2 (fixed while D trains unless T is fine-tuned; g stays the mean of z).
    torch::Tensor catIdx = torch::tensor(model_.categoryIndices(), torch::kInt64).to(options_.device);
    net_.train();
    TrainingLoop loop(*optimizer, std::move(spec));
    const TrainingLoopResult result = loop.run([&](const StepContext& context) {
      const int step = static_cast<int>(context.step) + 1;
      // Every random draw of a step (batch, smoothness directions) seeded by the step, so that a
      // resumed run trains exactly as the uninterrupted one would have.
      torch::manual_seed(static_cast<uint64_t>(cfg_.seed) * 1000003u + static_cast<uint64_t>(stage) * 100003u +
                         static_cast<uint64_t>(step));
      const BatchShard shard = options_.group ? shardOfBatch(cfg_.instancesPerStep, options_.group->rank(),
                                                             options_.group->worldSize())
                                              : BatchShard{0, cfg_.instancesPerStep};
      // This rank's share of the global (mean) loss, and the factor the engine's mean undoes.
      const double share = static_cast<double>(shard.size()) / cfg_.instancesPerStep;
      const double scale = lossScaleForShard(options_.group.get());
      FieldBatch batch = sampler_.sample(cfg_.instancesPerStep, cfg_.pointsPerInstance, cfg_.surfaceFraction, shard);
      torch::Tensor sdfLoss, loss;
      // The terms besides the SDF's, read only to name the one that turned non-finite.
      std::vector<std::pair<std::string, torch::Tensor>> terms;
      if (stage == 1) {
        torch::Tensor z = net_.templateCodes.index_select(0, batch.instance);
        sdfLoss = clampedL1(net_.templateSdf(batch.points, z), batch.sdf, cfg_.sdfClamp);
        torch::Tensor reg = net_.templateCodes.index_select(0, batch.batchInstances).pow(2).sum(1).mean();
        loss = sdfLoss + cfg_.codeRegularization * reg;
        terms = {{"sdf", sdfLoss}, {"code regularisation", reg}};
      } else {
        torch::Tensor g = net_.categoryCodes.index_select(0, catIdx.index_select(0, batch.instance));
        torch::Tensor v = net_.deformCodes.index_select(0, batch.instance);
        DeformedSdf out = net_.deformedSdf(batch.points, v, g);
        sdfLoss = clampedL1(out.sdf, batch.sdf, cfg_.sdfClamp);
        torch::Tensor reg = net_.deformCodes.index_select(0, batch.batchInstances).pow(2).sum(1).mean();
        torch::Tensor correction = out.correction.abs().mean(), offset = out.offset.pow(2).sum(1).mean();
        loss = sdfLoss + cfg_.codeRegularization * reg + cfg_.correctionWeight * correction + cfg_.offsetWeight * offset;
        terms = {{"sdf", sdfLoss}, {"code regularisation", reg}, {"correction", correction}, {"offset", offset}};
        if (cfg_.smoothnessWeight > 0) {
          // Offsets of nearby points should agree: a finite-difference estimate of |J_o|^2 on a
          // quarter of the batch (the full Jacobian would need three extra backward passes): the
          // first quarter of every instance's points (of its volume samples), with directions
          // drawn for the whole batch, so that the points and draws do not depend on the shard.
          const int64_t perInstance = batch.volumePerInstance;
          const int64_t q = std::max<int64_t>(1, std::min<int64_t>(perInstance, cfg_.pointsPerInstance / 4));
          torch::Tensor e = torch::randn({cfg_.instancesPerStep, q, 3}, batch.points.options())
                                .slice(0, shard.begin, shard.end)
                                .reshape({-1, 3});
          e = e / e.norm(2, 1, true).clamp_min(1e-6) * cfg_.smoothnessStep;
          auto longOpts = torch::TensorOptions().dtype(torch::kInt64).device(batch.points.device());
          torch::Tensor rows = (torch::arange(shard.size(), longOpts) * perInstance).unsqueeze(1) +
                               torch::arange(q, longOpts).unsqueeze(0);
          rows = rows.reshape({-1});
          torch::Tensor o2 = net_.deformNet->forward(batch.points.index_select(0, rows) + e, v.index_select(0, rows))
                                 .slice(1, 0, 3);
          torch::Tensor diff = (o2 - out.offset.index_select(0, rows)).pow(2).sum(1).mean() /
                               (cfg_.smoothnessStep * cfg_.smoothnessStep);
          loss = loss + cfg_.smoothnessWeight * diff;
          terms.emplace_back("smoothness", diff);
        }
      }
      if (options_.group) {
        loss = loss * share;
        sdfLoss = sdfLoss * share;
        return StepLoss{loss * scale, std::move(terms), {loss.item<double>(), sdfLoss.item<double>()}};
      }
      return StepLoss{loss, std::move(terms), {loss.item<double>(), sdfLoss.item<double>()}};
    });
    report_.log = allRows(result.rows);
    report_.stageSeconds[stage - 1] = result.seconds;
    if (result.stopped) {
      stopped_ = true;
      if (result.interrupted) {
        interrupted_ = true;
        stoppedStage_ = stage;
        stoppedStep_ = static_cast<int>(result.steps);
      }
      return;
    }
    if (stage == 1) net_.updateCategoryCodes(model_.categoryIndices());
    if (!options_.checkpointDir.empty()) loop.saveCheckpoint();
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

  void writeCheckpoint(int stage, int step, torch::optim::Adam& optimizer, const std::vector<double>& window) {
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
                     {"log", logToJson(report_.log)},
                     {"window", window.size() == 3 ? nlohmann::json{window[0], window[1], static_cast<int>(window[2])}
                                                   : nlohmann::json{0.0, 0.0, 0}}};
    // Written last: the json is what says a checkpoint exists.
    writeBytesAtomically(ck.state(), j.dump() + "\n");
  }

  FieldModel& model_;
  DeformableTemplateFieldImpl& net_;
  const FieldConfig& cfg_;
  const FieldBatchSampler& sampler_;
  const FieldTrainingOptions& options_;
  FieldTrainingReport& report_;
  std::vector<double> window_;
  bool stopped_ = false, interrupted_ = false;
  int stoppedStage_ = 0, stoppedStep_ = 0;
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
  if (options.group && model.net->config.instancesPerStep < options.group->worldSize())
    throw std::invalid_argument("instances_per_step " + std::to_string(model.net->config.instancesPerStep) +
                                " is less than the " + std::to_string(options.group->worldSize()) +
                                " processes: every process needs at least one instance of each step");
  FieldTrainingReport report;
  int startStage = 1, startStep = 0;
  std::vector<double> window;  // the loss log's window in progress: loss and SDF sums, step count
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
      if (j.contains("window")) {  // absent in checkpoints written before it was kept
        const auto& w = j.at("window");
        window = {w.at(0).get<double>(), w.at(1).get<double>(), static_cast<double>(w.at(2).get<int>())};
      }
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
  runner.resumeWindow(window);
  if (startStage == 1) runner.run(1, startStep);
  runner.run(2, startStage == 2 ? startStep : 0);
  report.stopped = runner.stopped();
  report.interrupted = runner.interrupted();
  report.stoppedStage = runner.stoppedStage();
  report.stoppedStep = runner.stoppedStep();
  for (auto& p : model.net->parameters()) p.set_requires_grad(false);
  model.net->eval();
  return report;
}

std::vector<LossRow> readLossCsv(const std::filesystem::path& file) {
  std::istringstream in(readWholeFile(file));
  std::vector<LossRow> log;
  std::string line;
  std::getline(in, line);  // header
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    LossRow r;
    if (!(s >> r.stage >> r.step >> r.seconds >> r.loss >> r.sdfLoss) || r.stage < 1 || r.stage > 2)
      throw InputError(file.string() + ":" + std::to_string(lineNo), "expected stage (1 or 2),step,seconds,loss,sdf_loss");
    log.push_back(r);
  }
  return log;
}

void writeFieldLossCurve(const std::filesystem::path& png, const std::vector<LossRow>& log) {
  // Stage 2's steps follow stage 1's: its last logged step is stage1_steps (the last step is always logged).
  int stage1Steps = 0;
  for (const auto& r : log)
    if (r.stage == 1) stage1Steps = std::max(stage1Steps, r.step);
  std::vector<LossSeries> series(2);
  series[0].name = "stage 1 (T, z)";
  series[1].name = "stage 2 (D, v)";
  for (const auto& r : log) {
    auto& s = series[static_cast<size_t>(r.stage - 1)];
    s.x.push_back(r.stage == 1 ? r.step : stage1Steps + r.step);
    s.y.push_back(r.sdfLoss);
  }
  writeLossCurvePng(png, series, "field training: clamped L1 SDF loss");
}

void writeLossCsv(const std::filesystem::path& file, const std::vector<LossRow>& log) {
  std::ostringstream s;
  s << "stage,step,seconds,loss,sdf_loss\n";
  for (const auto& r : log) s << r.stage << "," << r.step << "," << r.seconds << "," << r.loss << "," << r.sdfLoss << "\n";
  writeBytesAtomically(file, s.str());
}

}  // namespace dtf::nets

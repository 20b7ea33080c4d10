// `dtf train plot --log FILE [--out PNG]`: redraws a training's loss curve from its log, without
// training again (the shipped models' curves are remade this way when the plot changes). The
// trainer is told by the log's header: the detector's training_log.csv, the field's loss_log.csv,
// the pose network's or the point classifier's log.csv.
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/training/loss_plot.h"
#include "nets/classifier/trainer.h"
#include "nets/detector/trainer.h"
#include "nets/field/trainer.h"
#include "nets/pose/trainer.h"
#include "nets/training/training_loop.h"

namespace dtf::cli {
namespace {

struct TrainPlotArgs {
  std::string log, out;
  std::vector<std::string> overlay, names;
};

// The main loss of a log of any trainer as one series against the step (the field's stage 2 after
// its stage 1): the field's SDF loss, the others' total (first column).
LossSeries mainLossSeries(const std::filesystem::path& log, const std::string& name, std::string& what) {
  std::istringstream text(readWholeFile(log));
  std::string header;
  std::getline(text, header);
  LossSeries s;
  s.name = name;
  if (header.rfind("stage,step,seconds,loss,sdf_loss", 0) == 0) {
    const auto rows = nets::readLossCsv(log);
    int stage1Steps = 0;
    for (const auto& r : rows)
      if (r.stage == 1) stage1Steps = std::max(stage1Steps, r.step);
    for (const auto& r : rows) s.x.push_back(r.stage == 1 ? r.step : stage1Steps + r.step), s.y.push_back(r.sdfLoss);
    what = "field: clamped L1 SDF loss";
    return s;
  }
  const size_t columns = static_cast<size_t>(std::count(header.begin(), header.end(), ','));
  if (columns < 1 || header.rfind("step,", 0) != 0)
    throw InputError(log.string(), "not a training log (header '" + header.substr(0, 80) + "')");
  for (const auto& r : nets::readTrainingLog(log, columns)) s.x.push_back(static_cast<double>(r.step)), s.y.push_back(r.cells[0]);
  const std::string first = header.substr(5, header.find(',', 5) - 5);
  what = first == "loss" ? "loss" : first + " loss";
  return s;
}

void runTrainPlot(const TrainPlotArgs& a) {
  const std::filesystem::path log(a.log);
  const std::filesystem::path png = a.out.empty() ? log.parent_path() / "loss_curve.png" : std::filesystem::path(a.out);
  if (!a.overlay.empty()) {
    std::vector<std::string> logs{a.log};
    logs.insert(logs.end(), a.overlay.begin(), a.overlay.end());
    if (!a.names.empty() && a.names.size() != logs.size())
      throw std::invalid_argument("--names: " + std::to_string(a.names.size()) + " names for " +
                                  std::to_string(logs.size()) + " logs (--log and each --overlay)");
    std::vector<LossSeries> series;
    std::string what;
    for (size_t i = 0; i < logs.size(); ++i) {
      const std::filesystem::path f(logs[i]);
      series.push_back(mainLossSeries(f, a.names.empty() ? f.parent_path().filename().string() : a.names[i], what));
    }
    writeLossCurvePng(png, series, what);
    std::cout << "wrote " << png.string() << "\n";
    return;
  }
  std::istringstream text(readWholeFile(log));
  std::string header;
  std::getline(text, header);
  if (header.rfind("step,total,heatmap,code,seg", 0) == 0) nets::writeDetectorLossCurve(png, nets::readDetectorLog(log));
  else if (header.rfind("stage,step,seconds,loss,sdf_loss", 0) == 0) nets::writeFieldLossCurve(png, nets::readLossCsv(log));
  else if (header.rfind("step,total,pose,t_r", 0) == 0) nets::writePoseLossCurve(log, png);
  else if (header.rfind("step,loss,accuracy", 0) == 0) nets::writePointClassifierLossCurve(log, png);
  else
    throw InputError(log.string(), "not a training log of the detector, field, pose network or point classifier (header '" +
                                       header.substr(0, 80) + "')");
  std::cout << "wrote " << png.string() << "\n";
}

void registerTrainPlot(CLI::App& app) {
  CLI::App* train = subcommandGroup(app, "train", "train a network");
  auto args = std::make_shared<TrainPlotArgs>();
  CLI::App* cmd = train->add_subcommand("plot", "redraw a training's loss curve (PNG) from its log, without training");
  cmd->add_option("--log", args->log, "training log CSV (training_log.csv, loss_log.csv or log.csv)")->required();
  cmd->add_option("--out", args->out, "PNG to write (default: loss_curve.png beside the log)");
  cmd->add_option("--overlay", args->overlay,
                  "more logs whose main loss is drawn over --log's in one plot (e.g. a 2-process run's)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--names", args->names, "with --overlay: the curves' names, --log's first (default: their folders)");
  cmd->callback([args] { runTrainPlot(*args); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerTrainPlot)
}  // namespace dtf::cli

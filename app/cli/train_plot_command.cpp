// `dtf train plot --log FILE [--out PNG]`: redraws a training's loss curve from its log, without
// training again (the shipped models' curves are remade this way when the plot changes). The
// trainer is told by the log's header: the detector's training_log.csv, the field's loss_log.csv,
// the pose network's or the point classifier's log.csv.
#include <iostream>
#include <sstream>

#include "app/cli/command.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "nets/classifier/trainer.h"
#include "nets/detector/trainer.h"
#include "nets/field/trainer.h"
#include "nets/pose/trainer.h"

namespace dtf::cli {
namespace {

struct TrainPlotArgs {
  std::string log, out;
};

void runTrainPlot(const TrainPlotArgs& a) {
  const std::filesystem::path log(a.log);
  const std::filesystem::path png = a.out.empty() ? log.parent_path() / "loss_curve.png" : std::filesystem::path(a.out);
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
  cmd->callback([args] { runTrainPlot(*args); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerTrainPlot)
}  // namespace dtf::cli

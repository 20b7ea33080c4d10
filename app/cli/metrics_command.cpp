// `dtf metrics --gt GT.json --pred PRED.json [--iou exact|aabb|nocs] [--out METRICS.json]`: the
// NOCS evaluation protocol (core/eval/nocs_metrics.h) on two object files, printed as a table
// and optionally written as JSON.
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/shared_options.h"
#include "core/common/error.h"
#include "core/common/same_file.h"
#include "core/eval/eval_file.h"
#include "core/eval/metrics_report.h"

namespace dtf::cli {
namespace {

struct MetricsOptions {
  std::string gt, pred, iou = "exact", out;
};

void runMetrics(const MetricsOptions& o) {
  const auto mode = iouModeFromName(o.iou);
  if (!mode) throw InputError("--iou", "unknown IoU mode \"" + o.iou + "\" (exact, aabb, nocs)");
  requireOutputIsNotInput(o.out, "--out", o.pred, "--pred");
  requireOutputIsNotInput(o.out, "--out", o.gt, "--gt");
  requireOutputFolder(o.out, "--out");
  const auto truths = readEvalFile(o.gt, EvalFileKind::GroundTruth);
  const auto predictions = readEvalFile(o.pred, EvalFileKind::Prediction);
  const NocsMetrics metrics = evaluateNocs(truths, predictions, *mode);
  if (metrics.perCategory.empty()) throw InputError(o.gt, "no ground-truth objects: nothing to evaluate");
  std::cout << metricsTable(metrics);
  if (metrics.predictionFramesWithoutTruth > 0)
    std::cout << "note: " << metrics.predictionFramesWithoutTruth
              << " prediction frame(s) are not in the ground truth; their objects count as false positives\n";
  if (!o.out.empty()) {
    writeMetricsJson(o.out, metrics);
    std::cout << "wrote " << o.out << "\n";
  }
}

void registerMetrics(CLI::App& app) {
  auto options = std::make_shared<MetricsOptions>();
  CLI::App* cmd = app.add_subcommand("metrics", "NOCS-protocol mAP (3D IoU, degree/cm) of predictions against ground truth");
  cmd->add_option("--gt", options->gt, "ground-truth objects JSON")->required();
  cmd->add_option("--pred", options->pred, "predicted objects JSON (with scores)")->required();
  cmd->add_option("--iou", options->iou, "3D IoU: exact (true overlap), aabb (fixed NOCS), nocs (as published)")
      ->check(CLI::IsMember({"exact", "aabb", "nocs"}))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "write the metrics JSON here (atomically)");
  cmd->callback([options] { runMetrics(*options); });
}

}  // namespace
}  // namespace dtf::cli

DTF_REGISTER_COMMAND(dtf::cli::registerMetrics)

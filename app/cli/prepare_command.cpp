// `dtf prepare nocs --root NOCS --out DIR [--splits ...] [--threads 2] [--max-frames N] [--gts FILE.json]
// [--instances-only | --frames-only]`: the published NOCS data (CAMERA25, REAL275, obj_models) in
// the project's data set layout (core/nocs/prepare_nocs.h), DIR/camera and DIR/real, with a
// progress bar per stage, every skipped model or frame named on stderr, and a summary.
// `dtf prepare` alone lists its subcommands.
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "core/common/error.h"
#include "core/common/median.h"
#include "core/common/number_format.h"
#include "core/nocs/nocs_splits.h"
#include "core/nocs/prepare_nocs.h"
#include "core/training/progress_bar.h"

namespace dtf::cli {
namespace {

struct PrepareNocsArgs {
  std::string root, out, gts;
  std::vector<std::string> splits = PrepareNocsOptions{}.splits;
  int threads = 2, maxFrames = 0;
  int sdfVolumeSamples = SdfSampleOptions{}.volumeSamples, sdfSurfaceSamples = SdfSampleOptions{}.surfaceSamples;
  std::uint64_t seed = 1;
  bool instancesOnly = false, framesOnly = false, encodeColor = false;
};

// Skipped items named on stderr up to this many; prepare_report.json lists them all.
constexpr int kSkipsPrinted = 20;

std::string perItem(const std::vector<double>& seconds) {
  return seconds.empty() ? "-" : duration(1000 * median(seconds));
}

void runPrepareNocs(const PrepareNocsArgs& a) {
  if (a.instancesOnly && a.framesOnly) throw InputError("--instances-only", "and --frames-only exclude each other");
  if (a.sdfVolumeSamples < 1) throw InputError("--sdf-volume-samples", "must be >= 1");
  if (a.sdfSurfaceSamples < 1) throw InputError("--sdf-surface-samples", "must be >= 1");
  PrepareNocsOptions o;
  o.root = a.root;
  o.out = a.out;
  o.splits = a.splits;
  o.threads = a.threads;
  o.maxFrames = a.maxFrames;
  o.gtsFile = a.gts;
  o.instances = !a.framesOnly;
  o.frames = !a.instancesOnly;
  o.color = a.encodeColor ? PreparedColor::Encode : PreparedColor::Copy;
  o.mesh.samples.volumeSamples = a.sdfVolumeSamples;
  o.mesh.samples.surfaceSamples = a.sdfSurfaceSamples;
  o.mesh.seed = a.seed;

  std::unique_ptr<TrainingProgressBar> bar;
  int skipsPrinted = 0, skips = 0;
  PrepareProgress progress;
  progress.stageStarted = [&](const std::string& stage, int total, int alreadyThere) {
    std::cout << stage << ": " << total << " to prepare, " << alreadyThere << " already prepared" << std::endl;
    bar = total > 0 ? std::make_unique<TrainingProgressBar>(stage, total, std::cerr) : nullptr;
  };
  progress.itemDone = [&](int done) {
    if (bar) bar->update(done);
  };
  progress.stageFinished = [&] {
    if (bar) bar->finish();
    bar.reset();
  };
  progress.skipped = [&](const PrepareSkip& s) {
    ++skips;
    if (skipsPrinted >= kSkipsPrinted) return;
    if (bar) bar->endLine();
    std::cerr << "dtf: skipped " << s.split << " " << s.item << ": " << s.reason << "\n";
    if (++skipsPrinted == kSkipsPrinted) std::cerr << "dtf: (further skips only in prepare_report.json)\n";
  };
  const PrepareNocsSummary summary = prepareNocs(o, progress);

  for (const auto& s : summary.splits) {
    if (!s.present) continue;
    std::cout << s.split << ": models " << s.modelsPrepared << " prepared, " << s.modelsAlreadyThere
              << " already there, " << s.modelsSkipped << " skipped (" << perItem(s.meshSeconds) << " per mesh); frames "
              << s.framesPrepared << " prepared, " << s.framesAlreadyThere << " already there, " << s.framesSkipped
              << " skipped (" << perItem(s.frameSeconds) << " per frame, " << s.colorCopied
              << " colour images copied); " << s.objectsWithoutGt << " objects without ground truth -> "
              << s.sceneDir.string() << "\n";
  }
  if (summary.warningCount > 0) {
    std::cerr << "dtf: " << summary.warningCount << " warnings";
    for (size_t i = 0; i < summary.warnings.size() && i < 5; ++i) std::cerr << (i ? "; " : ": ") << summary.warnings[i];
    std::cerr << (summary.warningCount > 5 ? " (all in prepare_report.json)" : "") << "\n";
  }
  std::cout << summary.framesPrepared() << " frames prepared, " << summary.framesAlreadyThere()
            << " frames already prepared, " << summary.framesSkipped() << " frames skipped; "
            << summary.modelsPrepared() << " models prepared, " << summary.modelsAlreadyThere()
            << " models already prepared, " << summary.modelsSkipped() << " models skipped; "
            << summary.objectsWithoutGt() << " objects without ground truth; " << duration(1000 * summary.seconds)
            << "; report in " << (o.out / "prepare_report.json").string() << "\n";
}

void registerPrepare(CLI::App& app) {
  CLI::App* prepare = subcommandGroup(app, "prepare", "turn published data sets into the project's data set layout");
  auto a = std::make_shared<PrepareNocsArgs>();
  CLI::App* nocs = prepare->add_subcommand(
      "nocs", "CAMERA25 / REAL275 frames and obj_models instances -> OUT/camera and OUT/real (docs/DATA.md)");
  nocs->add_option("--root", a->root, "the NOCS downloads, unpacked as in the NOCS README (camera/, camera_full_depths/, real/, obj_models/)")
      ->required();
  nocs->add_option("--out", a->out, "output folder: OUT/camera and OUT/real become data sets")->required();
  std::string splitHelp = "comma-separated splits to prepare, of";
  for (const auto& s : nocsSplits()) splitHelp += " " + s.name;
  nocs->add_option("--splits", a->splits, splitHelp)->delimiter(',')->capture_default_str();
  nocs->add_option("--threads", a->threads, "worker threads (models and frames in parallel; the output does not depend on it)")
      ->capture_default_str();
  nocs->add_option("--max-frames", a->maxFrames, "frames per split, the first ones in published order (0: all)")
      ->capture_default_str();
  nocs->add_option("--gts", a->gts,
                   "published ground truth as JSON (scripts/nocs_gts_to_json.py); frames it lacks get poses derived from "
                   "coord and depth")
      ->capture_default_str();
  nocs->add_flag("--instances-only", a->instancesOnly, "prepare the models only")->capture_default_str();
  nocs->add_flag("--frames-only", a->framesOnly, "prepare the frames only (the models' extents from an earlier run)")
      ->capture_default_str();
  nocs->add_flag("--encode-color", a->encodeColor,
                 "decode and encode each colour image instead of copying the published PNG's bytes (same pixels, slower)")
      ->capture_default_str();
  nocs->add_option("--sdf-volume-samples", a->sdfVolumeSamples, "SDF samples per instance (near-surface + uniform)")
      ->capture_default_str();
  nocs->add_option("--sdf-surface-samples", a->sdfSurfaceSamples, "surface samples with normals per instance")
      ->capture_default_str();
  nocs->add_option("--seed", a->seed, "seed of the instances' SDF samples (each model's own stream from it and its name)")
      ->capture_default_str();
  nocs->callback([a] { runPrepareNocs(*a); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerPrepare)
}  // namespace dtf::cli

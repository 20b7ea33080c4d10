// `dtf synth --out DIR --split train|val|test --scenes N --seed S [--style clean|real]
// [--views K] [--per-category M] [--instance-seed S2] [--families classic|wide]`: a data set in the NOCS layout (docs/ARCHITECTURE.md): the
// split's instances (train instances for train and val, the unseen test instances for test) and
// N scene layouts seen from K viewpoints each, with a progress bar and the measured frames/s.
// `dtf synth sheet --out PNG [--frames F] SCENEDIR...`: a contact sheet of the first F frames of
// each scene folder (colour, depth, mask, NOCS map).
#include <chrono>
#include <iostream>
#include <thread>

#include "app/cli/command.h"
#include "app/cli/shared_options.h"
#include "core/common/error.h"
#include "core/common/number_format.h"
#include "core/data/instance_set.h"
#include "core/data/scene_contact_sheet.h"
#include "core/data/scene_synthesizer.h"
#include "core/io/image_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nocs/scan_preparation.h"
#include "core/training/progress_bar.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"

namespace dtf::cli {
namespace {

struct SynthArgs {
  std::string out, split = "train", style = "clean", scenesDir, randomize = "none";
  int scenes = 10, views = 1, perCategory = 10, threads = 0;
  // Instance files and scene meshes: the shape library's default marching-cubes resolution (128
  // cells). 64 renders faster but loses walls thinner than a cell (thin bowls get slits).
  int meshResolution = ShapeMeshOptions{}.resolution, sceneMeshResolution = ShapeMeshOptions{}.resolution;
  int sdfVolumeSamples = SdfSampleOptions{}.volumeSamples, sdfSurfaceSamples = SdfSampleOptions{}.surfaceSamples;
  std::uint64_t seed = 1;
  // The instances' shapes have their own seed so that new layouts can be made of the instances a
  // field was trained on (whose codes supervise the detector): -1 means the same as `seed`.
  std::int64_t instanceSeed = -1;
  bool sdfSamples = false;  // the frames need only the meshes (see --sdf-samples)
  std::string families = "classic";  // procedural shape families of the instances
  std::string scans;        // a `dtf prepare scans` folder, empty for none
  double scanShare = 0.3;
};

// Bytes of the regular files in `dir` whose names end with `suffix` (not recursive).
std::uintmax_t bytesOf(const std::filesystem::path& dir, const std::string& suffix) {
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(ec) && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      total += entry.file_size(ec);
  }
  return total;
}

std::string megabytes(std::uintmax_t bytes) { return rounded(bytes / 1e6) + " MB"; }

void runSynth(const SynthArgs& a) {
  if (a.out.empty()) throw InputError("--out", "the data set folder is required");
  const auto split = splitFromName(a.split);
  if (!split) throw InputError("--split", "must be train, val or test, got '" + a.split + "'");
  if (a.scenes < 0) throw InputError("--scenes", "must be >= 0");
  if (a.views < 1) throw InputError("--views", "must be >= 1");
  if (a.perCategory < 1) throw InputError("--per-category", "must be >= 1");
  if (a.instanceSeed < -1) throw InputError("--instance-seed", "must be >= 0 (or -1: the --seed)");
  const std::uint64_t instanceSeed = a.instanceSeed >= 0 ? static_cast<std::uint64_t>(a.instanceSeed) : a.seed;
  const Split instanceSplit = *split == Split::Test ? Split::Test : Split::Train;

  std::cout << "instances (" << splitName(instanceSplit) << ", " << a.perCategory << " per category)\n";
  TrainingProgressBar instanceBar("instances", a.perCategory * kNumCategories, std::cerr);
  InstanceSetOptions instanceOptions;
  // 0: every core for the instances, which run alone, and cores - 1 for the frames' workers
  // (SceneSynthOptions), which run beside the renderer's thread.
  instanceOptions.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  instanceOptions.mesh.resolution = a.meshResolution;
  instanceOptions.samples.volumeSamples = a.sdfVolumeSamples;
  instanceOptions.samples.surfaceSamples = a.sdfSurfaceSamples;
  instanceOptions.sdfSamples = a.sdfSamples;
  const auto families = shapeFamiliesFromName(a.families);
  if (!families) throw InputError("--families", "must be classic or wide, got '" + a.families + "'");
  instanceOptions.families = *families;
  const auto ids = writeInstanceSet(a.out, instanceSplit, InstanceCounts::same(a.perCategory), instanceSeed, instanceOptions,
                                    [&](int done, int, const std::string& name) { instanceBar.update(done, name); });
  instanceBar.finish();
  if (!a.scans.empty()) {
    MeshInstanceOptions scanOptions;
    scanOptions.samples = instanceOptions.samples;
    scanOptions.seed = instanceSeed;
    scanOptions.threads = instanceOptions.threads;
    const int n = writeScanInstances(a.out, instanceSplit, a.scans, a.split, scanOptions);
    std::cout << "scanned instances: " << n << " of " << a.scans << " written beside them\n";
  }
  std::vector<ShapeInstance> instances;
  ShapeMeshOptions mesh;
  mesh.resolution = a.sceneMeshResolution;
  for (const auto& id : ids) instances.push_back(generateInstance(id, mesh));

  auto context = render::createOffscreenContext();
  SceneSynthOptions o;
  o.sceneDir = a.scenesDir.empty() ? std::filesystem::path(a.out) / "scenes" / a.split : std::filesystem::path(a.scenesDir);
  o.split = a.split;
  o.scenes = a.scenes;
  o.views = a.views;
  o.seed = a.seed;
  o.style = parseSensorStyle(a.style, "--style");
  o.randomization = parseSceneRandomization(a.randomize, "--randomize");
  o.workerThreads = a.threads;
  o.scansDir = a.scans;
  o.scanShare = a.scanShare;
  std::cout << "scenes: " << a.scenes << " x " << a.views << " views, style " << a.style << ", randomize "
            << sceneRandomizationName(o.randomization) << ", "
            << context->description() << "\n";
  TrainingProgressBar bar("frames", a.scenes * a.views, std::cerr);
  const auto start = std::chrono::steady_clock::now();
  const SceneSynthStats stats = synthesizeScenes(instances, o, render::openGlSceneRenderers(), [&](int done, int) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bar.update(done, rounded(s > 0 ? done / s : 0.0) + " frames/s");
  });
  bar.finish();
  std::cout << "wrote " << stats.frames << " frames to " << o.sceneDir.string() << " in " << duration(1000 * stats.seconds)
            << ": " << rounded(stats.seconds > 0 ? stats.frames / stats.seconds : 0.0) << " frames/s (rendering "
            << duration(1000 * stats.renderSeconds) << ")\n";
  // What the data set holds and why, so that its size is no surprise.
  const std::filesystem::path instanceDir = std::filesystem::path(a.out) / "instances" / splitName(instanceSplit);
  std::cout << "instances: " << ids.size() << " meshes (" << megabytes(bytesOf(instanceDir, ".ply"))
            << ": the true shapes that dtf train pose, dtf eval's Chamfer distance and the viewer read) in "
            << instanceDir.string();
  if (a.sdfSamples)
    std::cout << ", and their SDF samples (" << megabytes(bytesOf(instanceDir, ".sdf")) << ")";
  else
    std::cout << "; no SDF samples (add --sdf-samples for dtf train field, dtf field eval and dtf eval --field)";
  std::cout << "\nframes: "
            << megabytes(bytesOf(o.sceneDir, ".png") + bytesOf(o.sceneDir, ".txt") + bytesOf(o.sceneDir, ".json"))
            << " in " << o.sceneDir.string() << "\n";
}

struct SheetArgs {
  std::string out;
  std::vector<std::string> dirs;
  int frames = 2, tileWidth = 320;
};

void runSheet(const SheetArgs& a) {
  requireOutputFolder(a.out, "--out");
  std::vector<ContactSheetRow> rows;
  for (const auto& dir : a.dirs) {
    const auto prefixes = listNocsFrames(dir);
    if (prefixes.empty()) throw InputError(dir, "no NNNN_color.png frames");
    std::filesystem::path d(dir);
    const std::string name = (d.filename().empty() ? d.parent_path() : d).filename().string();
    for (int i = 0; i < a.frames && i < static_cast<int>(prefixes.size()); ++i)
      rows.push_back({prefixes[i], name + " " + std::filesystem::path(prefixes[i]).filename().string()});
  }
  const cv::Mat sheet = frameContactSheet(rows, a.tileWidth);
  writePngAtomically(a.out, sheet);
  std::cout << "wrote " << a.out << " (" << rows.size() << " frames)\n";
}

void registerSynth(CLI::App& app) {
  // `synth instances` (synth_instances_command.cpp) shares the `synth` command: whichever file
  // registers first makes it; a plain `dtf synth --out ...` (no subcommand) writes scenes.
  CLI::App* synth = nullptr;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "synth") synth = sub;
  if (!synth) synth = app.add_subcommand("synth", "generate procedural data");
  synth->require_subcommand(0, 1);
  auto a = std::make_shared<SynthArgs>();
  synth->add_option("--out", a->out, "data set folder (instances/ and scenes/<split>/ are written in it)");
  synth->add_option("--split", a->split, "train, val (train instances) or test (unseen instances)")->capture_default_str();
  synth->add_option("--scenes", a->scenes, "scene layouts")->capture_default_str();
  synth->add_option("--views", a->views, "camera viewpoints per layout")->capture_default_str();
  synth->add_option("--seed", a->seed, "seed of instances, layouts, views and noise")->capture_default_str();
  synth->add_option("--instance-seed", a->instanceSeed,
                    "seed of the instances' shapes when it differs from --seed (the field's training set: 1; -1: --seed)")
      ->capture_default_str();
  synth->add_option("--style", a->style, "sensor style: clean (CAMERA25-like) or real (REAL275-like)")->capture_default_str();
  synth->add_option("--randomize", a->randomize,
                    "sim-to-real randomisation, comma separated: appearance (labels, metal, glaze, coloured lights, "
                    "cast shadows), room (walls, cupboards, counters, floors), clutter (boards, books, keyboards, "
                    "scanned clutter, touching objects), camera (exposure, white balance, blur, noise, JPEG, "
                    "vignetting), all or none")
      ->capture_default_str();
  synth->add_option("--per-category", a->perCategory, "instances per category")->capture_default_str();
  synth->add_option("--families", a->families,
                    "procedural shape families: classic, or wide (more kinds per category, instances named "
                    "<category>_wNNNN; docs/SHAPES.md)")
      ->check(CLI::IsMember({"classic", "wide"}))
      ->capture_default_str();
  synth->add_option("--threads", a->threads,
                    "worker threads (0: every core for the instances, cores - 1 beside the renderer for the frames' "
                    "noise and PNG encoding)")
      ->capture_default_str();
  synth->add_option("--scenes-dir", a->scenesDir, "where the frames go (default OUT/scenes/SPLIT)");
  synth->add_option("--scans", a->scans,
                    "folder of real scans from `dtf prepare scans` (e.g. assets/real_scans): its category scans of the "
                    "split (train, val: the train scans; test: the held-out val scans) join the instances (and "
                    "instances/), its clutter scans the distractors (default: none)");
  synth->add_option("--scan-share", a->scanShare, "with --scans: probability that a category slot takes a scan")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  synth->add_option("--mesh-resolution", a->meshResolution, "marching-cubes cells of the instance meshes written")
      ->capture_default_str();
  synth->add_option("--scene-mesh-resolution", a->sceneMeshResolution, "marching-cubes cells of the meshes rendered")
      ->capture_default_str();
  synth->add_flag("--sdf-samples", a->sdfSamples,
                  "also write each instance's SDF samples (.sdf: 16 bytes a volume sample, 24 a surface sample, 0.64 MB "
                  "at the default counts), which the frames do not need and dtf train field, dtf field "
                  "eval|pictures|thin-parts and dtf eval --field read");
  synth->add_option("--sdf-volume-samples", a->sdfVolumeSamples,
                    "with --sdf-samples: SDF samples per instance (near-surface + uniform)")
      ->capture_default_str();
  synth->add_option("--sdf-surface-samples", a->sdfSurfaceSamples,
                    "with --sdf-samples: surface samples with normals per instance")
      ->capture_default_str();
  synth->callback([a, synth] {
    if (synth->get_subcommands().empty()) runSynth(*a);
  });

  auto s = std::make_shared<SheetArgs>();
  CLI::App* sheet = synth->add_subcommand("sheet", "contact sheet of generated frames (colour, depth, mask, coord)");
  sheet->add_option("--out", s->out, "PNG to write")->required();
  sheet->add_option("--frames", s->frames, "frames per folder")->check(CLI::Range(1, 10000))->capture_default_str();
  sheet->add_option("--tile-width", s->tileWidth, "pixels per tile")->check(CLI::Range(16, 4096))->capture_default_str();
  sheet->add_option("dirs", s->dirs, "scene folders")->required();
  sheet->callback([s] { runSheet(*s); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerSynth)
}  // namespace dtf::cli

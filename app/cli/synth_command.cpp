// `dtf synth --out DIR --split train|val|test --scenes N --seed S [--style clean|real]
// [--views K] [--per-category M] [--instance-seed S2]`: a data set in the NOCS layout (docs/ARCHITECTURE.md): the
// split's instances (train instances for train and val, the unseen test instances for test) and
// N scene layouts seen from K viewpoints each, with a progress bar and the measured frames/s.
// `dtf synth sheet --out PNG [--frames F] SCENEDIR...`: a contact sheet of the first F frames of
// each scene folder (colour, depth, mask, NOCS map).
#include <chrono>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/cli/command.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/data/scene_contact_sheet.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nets/training_progress_bar.h"
#include "render/gl_context.h"
#include "render/scene_synthesizer.h"

namespace dtf::cli {
namespace {

struct SynthArgs {
  std::string out, split = "train", style = "clean", scenesDir;
  int scenes = 10, views = 1, perCategory = 10, threads = 0;
  // Instance files and scene meshes: the shape library's default marching-cubes resolution (128
  // cells). 64 renders faster but loses walls thinner than a cell (thin bowls get slits).
  int meshResolution = ShapeMeshOptions{}.resolution, sceneMeshResolution = ShapeMeshOptions{}.resolution;
  int sdfVolumeSamples = SdfSampleOptions{}.volumeSamples, sdfSurfaceSamples = SdfSampleOptions{}.surfaceSamples;
  std::uint64_t seed = 1;
  // The instances' shapes have their own seed so that new layouts can be made of the instances a
  // field was trained on (whose codes supervise the detector): -1 means the same as `seed`.
  std::int64_t instanceSeed = -1;
};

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
  nets::TrainingProgressBar instanceBar("instances", a.perCategory * kNumCategories, std::cout);
  InstanceSetOptions instanceOptions;
  instanceOptions.threads = std::max(1, a.threads == 0 ? 2 : a.threads);
  instanceOptions.mesh.resolution = a.meshResolution;
  instanceOptions.samples.volumeSamples = a.sdfVolumeSamples;
  instanceOptions.samples.surfaceSamples = a.sdfSurfaceSamples;
  const auto ids = writeInstanceSet(a.out, instanceSplit, InstanceCounts::same(a.perCategory), instanceSeed, instanceOptions,
                                    [&](int done, int, const std::string& name) { instanceBar.update(done, name); });
  instanceBar.finish();
  std::vector<ShapeInstance> instances;
  ShapeMeshOptions mesh;
  mesh.resolution = a.sceneMeshResolution;
  for (const auto& id : ids) instances.push_back(generateInstance(id, mesh));

  auto context = render::createOffscreenContext();
  render::SceneSynthOptions o;
  o.sceneDir = a.scenesDir.empty() ? std::filesystem::path(a.out) / "scenes" / a.split : std::filesystem::path(a.scenesDir);
  o.split = a.split;
  o.scenes = a.scenes;
  o.views = a.views;
  o.seed = a.seed;
  o.style = parseSensorStyle(a.style, "--style");
  o.workerThreads = a.threads;
  std::cout << "scenes: " << a.scenes << " x " << a.views << " views, style " << a.style << ", "
            << context->description() << "\n";
  nets::TrainingProgressBar bar("frames", a.scenes * a.views, std::cout);
  const auto start = std::chrono::steady_clock::now();
  const render::SceneSynthStats stats = render::synthesizeScenes(instances, o, [&](int done, int) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream fps;
    fps.precision(3);
    fps << (s > 0 ? done / s : 0.0) << " frames/s";
    bar.update(done, fps.str());
  });
  bar.finish();
  std::cout.precision(3);
  std::cout << "wrote " << stats.frames << " frames to " << o.sceneDir.string() << " in " << stats.seconds << " s: "
            << (stats.seconds > 0 ? stats.frames / stats.seconds : 0.0) << " frames/s (rendering "
            << stats.renderSeconds << " s)\n";
}

struct SheetArgs {
  std::string out;
  std::vector<std::string> dirs;
  int frames = 2, tileWidth = 320;
};

void runSheet(const SheetArgs& a) {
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
  std::vector<unsigned char> png;
  cv::imencode(".png", sheet, png);
  writeBytesAtomically(a.out, std::string(png.begin(), png.end()));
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
  synth->add_option("--split", a->split, "train, val (train instances) or test (unseen instances)");
  synth->add_option("--scenes", a->scenes, "scene layouts");
  synth->add_option("--views", a->views, "camera viewpoints per layout");
  synth->add_option("--seed", a->seed, "seed of instances, layouts, views and noise");
  synth->add_option("--instance-seed", a->instanceSeed,
                    "seed of the instances' shapes when it differs from --seed (the field's training set: 1)");
  synth->add_option("--style", a->style, "sensor style: clean (CAMERA25-like) or real (REAL275-like)");
  synth->add_option("--per-category", a->perCategory, "instances per category");
  synth->add_option("--threads", a->threads, "worker threads for noise and PNG encoding (0: cores - 1)");
  synth->add_option("--scenes-dir", a->scenesDir, "where the frames go (default OUT/scenes/SPLIT)");
  synth->add_option("--mesh-resolution", a->meshResolution, "marching-cubes cells of the instance meshes written");
  synth->add_option("--scene-mesh-resolution", a->sceneMeshResolution, "marching-cubes cells of the meshes rendered");
  synth->add_option("--sdf-volume-samples", a->sdfVolumeSamples, "SDF samples per instance (near-surface + uniform)");
  synth->add_option("--sdf-surface-samples", a->sdfSurfaceSamples, "surface samples with normals per instance");
  synth->callback([a, synth] {
    if (synth->get_subcommands().empty()) runSynth(*a);
  });

  auto s = std::make_shared<SheetArgs>();
  CLI::App* sheet = synth->add_subcommand("sheet", "contact sheet of generated frames (colour, depth, mask, coord)");
  sheet->add_option("--out", s->out, "PNG to write")->required();
  sheet->add_option("--frames", s->frames, "frames per folder");
  sheet->add_option("--tile-width", s->tileWidth, "pixels per tile");
  sheet->add_option("dirs", s->dirs, "scene folders")->required();
  sheet->callback([s] { runSheet(*s); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerSynth)
}  // namespace dtf::cli

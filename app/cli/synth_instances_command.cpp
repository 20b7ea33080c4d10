// `dtf synth instances --out DIR --split train|val|test --per-category N [--seed S]
// [--families classic|wide]`: writes the
// procedural object instances of a split (canonical meshes + SDF samples + index.json) with the
// shapes library's writeInstanceSet, which is what the field trainer reads.
#include <algorithm>
#include <iostream>
#include <thread>

#include "app/cli/command.h"
#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/training/progress_bar.h"

namespace dtf::cli {
namespace {

struct SynthInstancesArgs {
  std::string out, split = "train", families = "classic";
  int perCategory = 10, threads = 0;
  uint64_t seed = 1;
};

void runSynthInstances(const SynthInstancesArgs& a) {
  auto split = splitFromName(a.split);
  if (!split) throw InputError("--split", "must be train, val or test, got '" + a.split + "'");
  InstanceSetOptions options;
  const auto families = shapeFamiliesFromName(a.families);
  if (!families) throw InputError("--families", "must be classic or wide, got '" + a.families + "'");
  options.families = *families;
  options.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  TrainingProgressBar bar("instances", a.perCategory * kNumCategories, std::cerr);
  auto ids = writeInstanceSet(a.out, *split, InstanceCounts::same(a.perCategory), a.seed, options,
                              [&](int done, int, const std::string& name) { bar.update(done, name); });
  bar.finish();
  std::cout << "wrote " << ids.size() << " instances to " << a.out << "/instances/" << a.split << "\n";
}

void registerSynthInstances(CLI::App& app) {
  // `synth` may also hold the scene generator: reuse it when it is already registered.
  CLI::App* synth = nullptr;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == "synth") synth = sub;
  if (!synth) {
    synth = app.add_subcommand("synth", "generate procedural data");
  }
  auto a = std::make_shared<SynthInstancesArgs>();
  CLI::App* cmd = synth->add_subcommand("instances", "object instances of one split (meshes + SDF samples)");
  cmd->add_option("--out", a->out, "data set folder")->required();
  cmd->add_option("--split", a->split, "train, val or test")->capture_default_str();
  cmd->add_option("--per-category", a->perCategory, "instances per category")->capture_default_str();
  cmd->add_option("--seed", a->seed, "instance-set seed")->capture_default_str();
  cmd->add_option("--families", a->families,
                  "procedural shape families: classic, or wide (more kinds per category, instances named "
                  "<category>_wNNNN; docs/SHAPES.md)")
      ->check(CLI::IsMember({"classic", "wide"}))
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "instances generated in parallel (0: every core)")
      ->check(CLI::Range(0, 512))
      ->capture_default_str();
  cmd->callback([a] { runSynthInstances(*a); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerSynthInstances)
}  // namespace dtf::cli

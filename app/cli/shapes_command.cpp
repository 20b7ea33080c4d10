// `dtf shapes sheet --out PNG [--per-category 5] [--seed 1] [--cell 240] [--families classic]`: the
// contact sheet of the procedural category shapes (train instances of the given instance-set seed).
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/shapes_sheet.h"
#include "app/cli/shared_options.h"
#include "core/io/image_file.h"

namespace dtf::cli {
namespace {

struct ShapesSheetArgs {
  std::string out;  // required: the shipped screenshots/shapes.png is a tracked file
  int perCategory = 5, cellPx = 240;
  uint64_t seed = 1;
  std::string families = "classic";
};

void registerShapes(CLI::App& app) {
  CLI::App* shapes = app.add_subcommand("shapes", "the procedural category shapes");
  shapes->require_subcommand(1);
  auto a = std::make_shared<ShapesSheetArgs>();
  CLI::App* sheet = shapes->add_subcommand("sheet", "render a contact sheet: one row per category");
  sheet->add_option("--out", a->out, "PNG to write (the README's picture is screenshots/shapes.png)")->required();
  sheet->add_option("--per-category", a->perCategory, "instances per row")->check(CLI::Range(1, 20))->capture_default_str();
  sheet->add_option("--seed", a->seed, "instance-set seed")->capture_default_str();
  sheet->add_option("--cell", a->cellPx, "pixels per picture")->check(CLI::Range(64, 1024))->capture_default_str();
  sheet->add_option("--families", a->families, "procedural shape families: classic or wide")
      ->check(CLI::IsMember({"classic", "wide"}))
      ->capture_default_str();
  sheet->callback([a] {
    requireOutputFolder(a->out, "--out");
    writePngAtomically(a->out, renderShapeSheet(a->perCategory, a->seed, a->cellPx, *shapeFamiliesFromName(a->families)));
    std::cout << "wrote " << a->out << "\n";
  });
}

}  // namespace
DTF_REGISTER_COMMAND(registerShapes)
}  // namespace dtf::cli

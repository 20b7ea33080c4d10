// `dtf`: the command line. Subcommands register themselves (command.h; they are the library
// dtf_cli, which tests link too); errors from bad input are caught here once, printed with the
// file they concern, and turned into exit status 1.
#include <iostream>

#include "app/cli/command.h"
#include "core/common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"dtf: category-level 6D pose estimation and shape reconstruction with a deformable template field"};
  app.require_subcommand(1);
  for (auto& registrar : dtf::cli::commandRegistry()) registrar(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // `dtf`, `dtf train`, `dtf field` alone: the help of the command that needs a subcommand, not
    // only "a subcommand is required".
    CLI::App* deepest = &app;
    while (!deepest->get_subcommands().empty()) deepest = deepest->get_subcommands().front();
    if (dynamic_cast<const CLI::RequiredError*>(&e) && deepest->get_require_subcommand_min() > 0 &&
        deepest->get_subcommands().empty()) {
      std::cout << deepest->help();
      return 1;
    }
    return app.exit(e);
  } catch (const dtf::InputError& e) {
    std::cerr << "dtf: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dtf: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

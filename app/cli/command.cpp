#include "app/cli/command.h"

namespace dtf::cli {

std::vector<CommandRegistrar>& commandRegistry() {
  static std::vector<CommandRegistrar> registry;
  return registry;
}

}  // namespace dtf::cli

// Flags that several programs share (`dtf`'s subcommands and dtf-viewer), each defined once here:
// the model folders (one flag name per kind of model, defaulting to the shipped model found by
// shippedAssetPath), the device and thread flags, and flags renamed from older names.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "core/common/shipped_assets.h"

namespace dtf::options {

// A model folder option `flag` (e.g. "--detector") defaulting to the shipped ASSETS/`shipped`
// (e.g. "detector") unless `folder` already holds a default or `shipped` is empty; `what` is the help.
inline CLI::Option* addModelFolderOption(CLI::App* cmd, const std::string& flag, std::string& folder,
                                         const std::string& shipped, const std::string& what) {
  if (folder.empty() && !shipped.empty()) folder = shippedAssetPath(shipped);
  return cmd->add_option(flag, folder, what + " (default: the shipped one)")->capture_default_str();
}

inline CLI::Option* addDetectorOption(CLI::App* cmd, std::string& folder, const std::string& helpPrefix = "") {
  return addModelFolderOption(cmd, "--detector", folder, "detector", helpPrefix + "detector model folder");
}

inline CLI::Option* addFieldOption(CLI::App* cmd, std::string& folder, const std::string& helpPrefix = "") {
  return addModelFolderOption(cmd, "--field", folder, "field/model",
                              helpPrefix + "field model folder (manifest.json, field.pt)");
}

inline CLI::Option* addPoseOption(CLI::App* cmd, std::string& folder, const std::string& helpPrefix = "") {
  return addModelFolderOption(cmd, "--pose", folder, "pose", helpPrefix + "pose model folder");
}

inline CLI::Option* addClassifierOption(CLI::App* cmd, std::string& folder, const std::string& helpPrefix = "") {
  return addModelFolderOption(cmd, "--classifier", folder, "classifier", helpPrefix + "point classifier folder");
}

// --device, with one wording everywhere (parsed by nets::parseDevice).
inline CLI::Option* addDeviceOption(CLI::App* cmd, std::string& device) {
  return cmd->add_option("--device", device, "cpu or cuda[:N]")->capture_default_str();
}

// --threads, torch's intra-op threads (nets::configureTorchThreads).
inline CLI::Option* addThreadsOption(CLI::App* cmd, int& threads) {
  return cmd->add_option("--threads", threads, "torch threads (0: OMP_NUM_THREADS when set, else all cores)")
      ->capture_default_str();
}

// A flag's old name, hidden from --help: given, it fails at parsing with "OLD was renamed to NEW"
// instead of being taken for something else or ignored.
inline void addRenamedOption(CLI::App* cmd, const std::string& oldName, const std::string& newName) {
  cmd->add_option_function<std::string>(
         oldName,
         [oldName, newName](const std::string&) {
           throw CLI::ValidationError(oldName + " was renamed to " + newName + " (see --help)",
                                      CLI::ExitCodes::ValidationError);
         },
         "")
      ->group("");
}

}  // namespace dtf::options

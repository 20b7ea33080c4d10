// Options that several `dtf` subcommands share: the model folder, device, thread and renamed
// flags (defined in app/options/flags.h, which dtf-viewer uses too), and the check that an
// output's folder exists before any work is done.
#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "app/options/flags.h"
#include "core/common/error.h"

namespace dtf::cli {

// The flags dtf-viewer shares too live in app/options/flags.h; `dtf`'s commands name them from here.
using options::addClassifierOption;
using options::addDetectorOption;
using options::addDeviceOption;
using options::addFieldOption;
using options::addModelFolderOption;
using options::addPoseOption;
using options::addRenamedOption;
using options::addThreadsOption;

// Checked before the work that produces it: the folder `file` goes in must exist (writes do not
// create folders), so a typo costs no run. `flag` names the option in the error.
inline void requireOutputFolder(const std::string& file, const std::string& flag) {
  if (file.empty()) return;
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  std::error_code ec;
  if (parent.empty() || std::filesystem::is_directory(parent, ec)) return;
  if (std::filesystem::exists(parent, ec))
    throw InputError(parent.string(), "is not a folder (" + flag + " " + file + " goes in it)");
  throw InputError(parent.string(), "no such folder (" + flag + " " + file + " goes in it; create it first)");
}

}  // namespace dtf::cli

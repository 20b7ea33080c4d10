// `dtf prepare meshes --list MESHES.json --out DIR [--split test] [--base FOLDER] [--seed 1]`: a
// user's own meshes (scans, downloads: any up axis, any unit) as instances of a project data set,
// DIR/instances/<split>/<name>.{ply,sdf} and DIR/instances/index.json, through the same
// canonicalisation and robust SDF sampling as `dtf prepare nocs` (core/nocs/nocs_models.h). The
// field's code fit and shape benchmark then run on them unchanged (`dtf field eval --data DIR`).
//
// MESHES.json: {"meshes": [{"name": "mug_ycb", "file": "mug/textured.obj", "category": "mug",
//                           "up": "+z", "front": "-x", "units_per_metre": 1}, ...]}
// "file" is relative to --base (default: the list's folder); "front" (optional) is the file's axis
// that becomes the category's front (a mug's handle +x, a camera's lens or a laptop's screen +z);
// "units_per_metre" defaults to 1. A mesh that cannot be read is named and skipped; the run fails
// only when none could be prepared.
#include <chrono>
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/data/instance_set.h"
#include "core/nocs/nocs_models.h"

namespace dtf::cli {
namespace {

struct PrepareMeshesArgs {
  std::string list, out, split = "test", base;
  std::uint64_t seed = 1;
  int threads = 2;
};

MeshAxis axisField(const nlohmann::json& entry, const char* key, const std::string& where) {
  const std::string name = entry.at(key).get<std::string>();
  const auto axis = meshAxisFromName(name);
  if (!axis) throw InputError(where, std::string("\"") + key + "\" is '" + name + "'; use +x, -x, +y, -y, +z or -z");
  return *axis;
}

std::vector<ScannedModelRef> readMeshList(const std::filesystem::path& file, const std::filesystem::path& base) {
  const nlohmann::json j = readJsonFile(file);
  if (!j.contains("meshes") || !j["meshes"].is_array() || j["meshes"].empty())
    throw InputError(file.string(), "needs a non-empty \"meshes\" array");
  std::vector<ScannedModelRef> out;
  int k = 0;
  for (const auto& e : j["meshes"]) {
    const std::string where = file.string() + " mesh " + std::to_string(k++);
    try {
      ScannedModelRef m;
      m.name = e.at("name").get<std::string>();
      const auto category = categoryFromName(e.at("category").get<std::string>());
      if (!category || *category == Category::Distractor)
        throw InputError(where, "unknown category '" + e.at("category").get<std::string>() + "'");
      m.category = *category;
      m.objFile = base / e.at("file").get<std::string>();
      m.up = axisField(e, "up", where);
      if (e.contains("front")) m.front = axisField(e, "front", where);
      m.unitsPerMetre = e.value("units_per_metre", 1.0);
      if (!(m.unitsPerMetre > 0)) throw InputError(where, "\"units_per_metre\" must be > 0");
      out.push_back(std::move(m));
    } catch (const nlohmann::json::exception& ex) {
      throw InputError(where, ex.what());
    }
  }
  return out;
}

void runPrepareMeshes(const PrepareMeshesArgs& a) {
  const auto split = splitFromName(a.split);
  if (!split) throw InputError("--split", "unknown split '" + a.split + "' (train, val, test)");
  const std::filesystem::path listFile(a.list);
  const std::filesystem::path base = a.base.empty() ? listFile.parent_path() : std::filesystem::path(a.base);
  const std::vector<ScannedModelRef> meshes = readMeshList(listFile, base);
  MeshInstanceOptions options;
  options.seed = a.seed;
  options.threads = std::max(1, a.threads);
  int prepared = 0, skipped = 0;
  for (const ScannedModelRef& m : meshes) {
    const auto start = std::chrono::steady_clock::now();
    try {
      const PreparedInstance instance = prepareScannedMeshInstance(m, options);
      writeMeshInstance(a.out, *split, instance);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << m.name << " (" << categoryName(m.category) << "): " << instance.canonicalMesh.triangles.size()
                << " triangles, " << instance.metricSize.x() << " x " << instance.metricSize.y() << " x "
                << instance.metricSize.z() << " m, " << seconds << " s\n";
      for (const std::string& w : instance.warnings) std::cerr << "dtf: warning: " << m.name << ": " << w << "\n";
      ++prepared;
    } catch (const InputError& e) {
      std::cerr << "dtf: skipped " << m.name << ": " << e.what() << "\n";
      ++skipped;
    }
  }
  std::cout << prepared << " meshes prepared, " << skipped << " skipped -> "
            << (std::filesystem::path(a.out) / "instances" / a.split).string() << "\n";
  if (prepared == 0) throw InputError(listFile.string(), "none of its meshes could be prepared");
}

void registerPrepareMeshes(CLI::App& app) {
  CLI::App* prepare = subcommandGroup(app, "prepare", "turn published data sets into the project's data set layout");
  auto a = std::make_shared<PrepareMeshesArgs>();
  CLI::App* meshes = prepare->add_subcommand(
      "meshes", "your own meshes (scans, downloads) -> instances of a data set, for the field's fit and benchmark");
  meshes->add_option("--list", a->list, "JSON list of the meshes: name, file, category, up, front, units_per_metre")
      ->required();
  meshes->add_option("--out", a->out, "data set folder (OUT/instances/<split>/ and index.json)")->required();
  meshes->add_option("--split", a->split, "instance split they join")->capture_default_str();
  meshes->add_option("--base", a->base, "folder the list's file names are relative to (default: the list's folder)");
  meshes->add_option("--seed", a->seed, "seed of the SDF samples (each mesh's own stream from it and its name)")
      ->capture_default_str();
  meshes->add_option("--threads", a->threads, "threads for one mesh's distance and winding-number queries")
      ->capture_default_str();
  meshes->callback([a] { runPrepareMeshes(*a); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerPrepareMeshes)
}  // namespace dtf::cli

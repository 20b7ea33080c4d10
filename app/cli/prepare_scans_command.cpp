// `dtf prepare scans --list LIST.json --base FOLDER --out DIR [--faces 5000] [--val NAMES]`: real
// textured scans (category objects and clutter) as the folder `dtf synth --scans DIR` reads
// (core/data/scanned_models.h): DIR/<name>.ply (binary, vertex colours baked from the texture,
// metres, canonical frame) and DIR/index.json (core/nocs/scan_preparation.h does the work).
//
// LIST.json is the format of `dtf prepare meshes` (docs/examples/real_scans.json) where
// "category" may also be "distractor" (docs/examples/real_distractors.json): {"meshes": [{"name":
// "mug_ycb", "file": "mug/textured.obj", "category": "mug", "up": "+z", "front": "-x",
// "units_per_metre": 1}, ...]}. A scan that cannot be read is named and skipped; the run fails
// only when none could be prepared.
#include <chrono>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "app/cli/command.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/data/scanned_models.h"
#include "core/io/mesh_file.h"
#include "core/nocs/scan_preparation.h"

namespace dtf::cli {
namespace {

struct PrepareScansArgs {
  std::string list, out, base;
  int faces = 5000;  // 33 scans in about 3.3 MB (assets/real_scans)
  std::string val = "mug_green_cup,bowl_yellow,bottle_conditioner";
};

MeshAxis axisField(const nlohmann::json& entry, const char* key, const std::string& where) {
  const std::string name = entry.at(key).get<std::string>();
  const auto axis = meshAxisFromName(name);
  if (!axis) throw InputError(where, std::string("\"") + key + "\" is '" + name + "'; use +x, -x, +y, -y, +z or -z");
  return *axis;
}

struct ListedScan {
  ScannedModelRef ref;
  std::string file;  // as the list names it
};

std::vector<ListedScan> readScanList(const std::filesystem::path& file, const std::filesystem::path& base) {
  const nlohmann::json j = readJsonFile(file);
  if (!j.contains("meshes") || !j["meshes"].is_array() || j["meshes"].empty())
    throw InputError(file.string(), "needs a non-empty \"meshes\" array");
  std::vector<ListedScan> out;
  std::set<std::string> names;
  int k = 0;
  for (const auto& e : j["meshes"]) {
    const std::string where = file.string() + " mesh " + std::to_string(k++);
    try {
      ListedScan s;
      s.ref.name = e.at("name").get<std::string>();
      if (s.ref.name.empty() || s.ref.name.find_first_of("/\\") != std::string::npos)
        throw InputError(where, "\"name\" must be a plain file name");
      if (!names.insert(s.ref.name).second) throw InputError(where, "name '" + s.ref.name + "' is listed twice");
      const std::string category = e.at("category").get<std::string>();
      const auto c = categoryFromName(category);
      if (!c) throw InputError(where, "unknown category '" + category + "' (a category name or distractor)");
      s.ref.category = *c;
      s.file = e.at("file").get<std::string>();
      s.ref.objFile = base / s.file;
      s.ref.up = axisField(e, "up", where);
      if (e.contains("front")) s.ref.front = axisField(e, "front", where);
      s.ref.unitsPerMetre = e.value("units_per_metre", 1.0);
      out.push_back(std::move(s));
    } catch (const nlohmann::json::exception& ex) {
      throw InputError(where, ex.what());
    }
  }
  return out;
}

void runPrepareScans(const PrepareScansArgs& a) {
  if (a.faces < 100) throw InputError("--faces", "must be at least 100");
  const std::filesystem::path listFile(a.list), out(a.out);
  const std::filesystem::path base = a.base.empty() ? listFile.parent_path() : std::filesystem::path(a.base);
  const std::vector<ListedScan> scans = readScanList(listFile, base);
  std::set<std::string> val;
  {
    std::stringstream ss(a.val);
    for (std::string name; std::getline(ss, name, ',');)
      if (!name.empty()) val.insert(name);
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!std::filesystem::is_directory(out)) throw InputError(out.string(), "cannot create the output folder");
  // An existing index keeps the scans of other lists (objects and distractors are two runs).
  std::vector<ScanIndexEntry> index;
  if (std::filesystem::exists(out / "index.json"))
    for (const auto& e : readScanIndex(out))
      if (std::none_of(scans.begin(), scans.end(), [&](const ListedScan& s) { return s.ref.name == e.name; }))
        index.push_back(e);
  int prepared = 0, skipped = 0;
  for (const ListedScan& s : scans) {
    const auto start = std::chrono::steady_clock::now();
    try {
      PreparedScan p = prepareScan(s.ref, a.faces);
      p.mesh.normals.clear();  // the reader recomputes them; 12 bytes a vertex saved
      ScanIndexEntry e;
      e.name = s.ref.name;
      e.category = s.ref.category;
      e.file = s.ref.name + ".ply";
      e.split = s.ref.category != Category::Distractor && val.count(s.ref.name) ? "val" : "train";
      e.extentsM = p.extentsM;
      e.diagonalM = p.extentsM.norm();
      e.source = s.file;
      e.faces = static_cast<int>(p.mesh.triangles.size());
      e.textured = p.textured;
      writeTriangleMesh(out / e.file, p.mesh);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << e.name << " (" << categoryName(e.category) << ", " << e.split << "): " << p.sourceFaces << " -> "
                << e.faces << " triangles, " << e.extentsM.x() << " x " << e.extentsM.y() << " x " << e.extentsM.z()
                << " m, " << (p.textured ? "texture baked" : "no texture: colours from Kd") << ", " << seconds
                << " s\n";
      for (const std::string& w : p.warnings) std::cerr << "dtf: warning: " << e.name << ": " << w << "\n";
      index.push_back(std::move(e));
      ++prepared;
    } catch (const InputError& ex) {
      std::cerr << "dtf: skipped " << s.ref.name << ": " << ex.what() << "\n";
      ++skipped;
    }
  }
  std::sort(index.begin(), index.end(), [](const ScanIndexEntry& x, const ScanIndexEntry& y) { return x.name < y.name; });
  writeScanIndex(out, index);
  std::cout << prepared << " scans prepared, " << skipped << " skipped -> " << (out / "index.json").string() << " ("
            << index.size() << " scans)\n";
  if (prepared == 0) throw InputError(listFile.string(), "none of its scans could be prepared");
}

void registerPrepareScans(CLI::App& app) {
  CLI::App* prepare = subcommandGroup(app, "prepare", "turn published data sets into the project's data set layout");
  auto a = std::make_shared<PrepareScansArgs>();
  CLI::App* scans = prepare->add_subcommand(
      "scans", "real textured scans (objects and clutter) -> coloured, decimated PLYs for `dtf synth --scans`");
  scans->add_option("--list", a->list, "JSON list of the scans: name, file, category (or distractor), up, front")
      ->required();
  scans->add_option("--out", a->out, "output folder (OUT/<name>.ply and OUT/index.json, merged with an existing index)")
      ->required();
  scans->add_option("--base", a->base, "folder the list's file names are relative to (default: the list's folder)");
  scans->add_option("--faces", a->faces, "triangle budget of each decimated scan")->capture_default_str();
  scans->add_option("--val", a->val, "comma-separated names of the category scans kept for validation (split val)")
      ->capture_default_str();
  scans->callback([a] { runPrepareScans(*a); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerPrepareScans)
}  // namespace dtf::cli

#include "core/data/instance_set.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/data/random.h"
#include "core/io/mesh_file.h"

namespace dtf {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string& splitName(Split split) {
  static const std::array<std::string, 3> names = {"train", "val", "test"};
  return names.at(static_cast<size_t>(split));
}

std::optional<Split> splitFromName(const std::string& name) {
  for (Split s : {Split::Train, Split::Val, Split::Test})
    if (splitName(s) == name) return s;
  return std::nullopt;
}

int splitFirstNumber(Split split) { return split == Split::Train ? 0 : split == Split::Val ? 6000 : 8000; }
int splitCapacity(Split split) { return split == Split::Train ? 6000 : 2000; }

std::vector<InstanceId> listInstances(Split split, const InstanceCounts& counts, uint64_t setSeed,
                                      ShapeFamilies families) {
  const bool wide = families == ShapeFamilies::Wide;
  std::vector<InstanceId> out;
  for (Category c : kCategories) {
    const int n = counts.perCategory[categoryIndex(c)];
    if (n < 0 || n > splitCapacity(split))
      throw InputError("instance counts", categoryName(c) + ": " + std::to_string(n) + " instances requested, the " +
                                              splitName(split) + " split holds 0.." +
                                              std::to_string(splitCapacity(split)));
    for (int k = 0; k < n; ++k) {
      const int number = splitFirstNumber(split) + k;
      char buf[16];
      std::snprintf(buf, sizeof(buf), wide ? "_w%04d" : "_%04d", number);
      const uint64_t seed = hashSeeds(setSeed, static_cast<uint64_t>(categoryId(c)), static_cast<uint64_t>(number));
      out.push_back({c, split, number, categoryName(c) + buf, wide ? hashSeeds(seed, kWideFamiliesTag) : seed, families});
    }
  }
  return out;
}

ShapeInstance generateInstance(const InstanceId& id, const ShapeMeshOptions& mesh) {
  ShapeInstance s = generateShape(id.category, id.seed, id.families, mesh);
  s.name = id.name;
  return s;
}

namespace {

json recordJson(const InstanceId& id, const ShapeInstance& s) {
  json params = json::object();
  for (const auto& [name, value] : s.params) params[name] = value;
  json r = {{"name", id.name},
             {"category", categoryName(id.category)},
             {"class_id", categoryId(id.category)},
             {"split", splitName(id.split)},
             {"seed", id.seed},
             {"params", params},
             {"metric_size", {s.metricSize.x(), s.metricSize.y(), s.metricSize.z()}},
             {"metric_scale", s.metricScale},
             {"parts", s.partNames},
             {"mesh", splitName(id.split) + "/" + id.name + ".ply"},
             {"samples", splitName(id.split) + "/" + id.name + ".sdf"}};
  // Classic entries stay as they always were; a wide one says whose table its params follow.
  if (id.families != ShapeFamilies::Classic) r["families"] = shapeFamiliesName(id.families);
  return r;
}

json readIndexJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open instance index");
  try {
    json j = json::parse(in);
    if (!j.is_object() || !j.contains("instances") || !j["instances"].is_array())
      throw InputError(file.string(), "expected an object with an \"instances\" array");
    return j;
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("not valid JSON: ") + e.what());
  }
}

int splitOrder(const std::string& name) {
  auto s = splitFromName(name);
  return s ? static_cast<int>(*s) : 3;
}

// OpenMesh's writers are process-wide singletons (and core/io quiets its global log streams while
// writing): one mesh file at a time, whoever writes it.
std::mutex& meshWriteMutex() {
  static std::mutex m;
  return m;
}

// index.json is read, merged and rewritten whole: one merge at a time in this process.
std::mutex& indexMergeMutex() {
  static std::mutex m;
  return m;
}

void sortIndexEntries(std::vector<json>& all) {
  std::stable_sort(all.begin(), all.end(), [](const json& a, const json& b) {
    int sa = splitOrder(a.value("split", "")), sb = splitOrder(b.value("split", ""));
    if (sa != sb) return sa < sb;
    return a.value("name", "") < b.value("name", "");
  });
}

}  // namespace

std::vector<InstanceId> writeInstanceSet(const fs::path& dir, Split split, const InstanceCounts& counts,
                                         uint64_t setSeed, const InstanceSetOptions& options,
                                         const InstanceProgress& progress) {
  const std::vector<InstanceId> ids = listInstances(split, counts, setSeed, options.families);
  const fs::path instancesDir = dir / "instances";
  const fs::path splitDir = instancesDir / splitName(split);
  std::error_code ec;
  fs::create_directories(splitDir, ec);
  if (ec) throw InputError(splitDir.string(), "cannot create folder: " + ec.message());

  std::vector<json> records(ids.size());
  std::atomic<size_t> next{0};
  std::mutex mutex;
  int done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t i = next++; i < ids.size(); i = next++) {
      try {
        const ShapeInstance s = generateInstance(ids[i], options.mesh);
        {
          std::lock_guard<std::mutex> lock(meshWriteMutex());
          writeTriangleMesh(splitDir / (ids[i].name + ".ply"), s.mesh);
        }
        const fs::path samplesFile = splitDir / (ids[i].name + ".sdf");
        if (options.sdfSamples) {
          writeSdfSamples(samplesFile, sampleSdf(s, options.samples, hashSeeds(ids[i].seed, 1)));
        } else {
          std::error_code removeError;
          fs::remove(samplesFile, removeError);
        }
        std::lock_guard<std::mutex> lock(mutex);
        records[i] = recordJson(ids[i], s);
        ++done;
        if (progress) progress(done, static_cast<int>(ids.size()), ids[i].name);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = ids.size();
      }
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(ids.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  // Merge: keep the other splits' entries, replace this one's, order by split then name.
  const fs::path indexFile = instancesDir / "index.json";
  std::lock_guard<std::mutex> indexLock(indexMergeMutex());
  std::vector<json> all;
  if (fs::exists(indexFile)) {
    const json old = readIndexJson(indexFile);
    for (const auto& r : old["instances"])
      if (r.value("split", "") != splitName(split)) all.push_back(r);
  }
  all.insert(all.end(), records.begin(), records.end());
  sortIndexEntries(all);
  json index = {{"format", "dtf-instances-1"}, {"instances", all}};
  writeBytesAtomically(indexFile, index.dump(1) + "\n");
  return ids;
}

void writeMeshInstance(const fs::path& dir, Split split, const PreparedInstance& instance) {
  const std::string& name = instance.name;
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos)
    throw InputError("instance '" + name + "'", "not a plain file name");
  if (instance.canonicalMesh.empty()) throw InputError("instance " + name, "has no triangles");
  if (instance.samples.points.empty() || instance.samples.points.size() != instance.samples.sdf.size())
    throw InputError("instance " + name, "has no SDF samples (or a distance count unlike the point count)");
  const fs::path instancesDir = dir / "instances";
  const fs::path splitDir = instancesDir / splitName(split);
  std::error_code ec;
  fs::create_directories(splitDir, ec);
  if (ec) throw InputError(splitDir.string(), "cannot create folder: " + ec.message());
  {
    std::lock_guard<std::mutex> lock(meshWriteMutex());
    writeTriangleMesh(splitDir / (name + ".ply"), instance.canonicalMesh);
  }
  writeSdfSamples(splitDir / (name + ".sdf"), instance.samples);

  const json record = {{"name", name},
                       {"category", categoryName(instance.category)},
                       {"class_id", categoryId(instance.category)},
                       {"split", splitName(split)},
                       {"seed", 0},
                       {"source", "mesh"},
                       {"metric_size", {instance.metricSize.x(), instance.metricSize.y(), instance.metricSize.z()}},
                       {"metric_scale", instance.metricScale},
                       {"canonical_extents",
                        {instance.canonicalExtents.x(), instance.canonicalExtents.y(), instance.canonicalExtents.z()}},
                       {"parts", json::array()},
                       {"mesh", splitName(split) + "/" + name + ".ply"},
                       {"samples", splitName(split) + "/" + name + ".sdf"}};
  const fs::path indexFile = instancesDir / "index.json";
  std::lock_guard<std::mutex> lock(indexMergeMutex());
  std::vector<json> all;
  if (fs::exists(indexFile)) {
    const json old = readIndexJson(indexFile);
    for (const auto& r : old["instances"])
      if (r.value("name", "") != name) all.push_back(r);
  }
  all.push_back(record);
  sortIndexEntries(all);
  json index = {{"format", "dtf-instances-1"}, {"instances", all}};
  writeBytesAtomically(indexFile, index.dump(1) + "\n");
}

std::vector<InstanceRecord> readInstanceIndex(const fs::path& dir) {
  const fs::path instancesDir = dir / "instances";
  const fs::path indexFile = instancesDir / "index.json";
  const json j = readIndexJson(indexFile);
  std::vector<InstanceRecord> out;
  int k = 0;
  for (const auto& r : j["instances"]) {
    const std::string where = indexFile.string() + " instance " + std::to_string(k++);
    try {
      InstanceRecord rec;
      rec.name = r.at("name").get<std::string>();
      auto c = categoryFromName(r.at("category").get<std::string>());
      if (!c || *c == Category::Distractor) throw InputError(where, "unknown category '" + r.at("category").get<std::string>() + "'");
      rec.category = *c;
      auto s = splitFromName(r.at("split").get<std::string>());
      if (!s) throw InputError(where, "unknown split '" + r.at("split").get<std::string>() + "'");
      rec.split = *s;
      rec.seed = r.at("seed").get<uint64_t>();
      rec.source = r.value("source", std::string("procedural"));
      if (r.contains("families")) {
        const std::string f = r.at("families").get<std::string>();
        auto families = shapeFamiliesFromName(f);
        if (!families) throw InputError(where, "unknown families '" + f + "' (classic, wide)");
        rec.families = *families;
      }
      if (rec.source == "procedural") {
        for (const auto& range : shapeParamRanges(rec.category, rec.families)) {
          if (!r.at("params").contains(range.name)) throw InputError(where, "missing parameter '" + range.name + "'");
          rec.params.emplace_back(range.name, r.at("params").at(range.name).get<double>());
        }
      } else if (rec.source != "mesh") {
        throw InputError(where, "unknown source '" + rec.source + "' (procedural, mesh)");
      }
      const auto& size = r.at("metric_size");
      if (!size.is_array() || size.size() != 3) throw InputError(where, "metric_size must have 3 numbers");
      rec.metricSize = Eigen::Vector3d(size[0].get<double>(), size[1].get<double>(), size[2].get<double>());
      rec.metricScale = r.at("metric_scale").get<double>();
      rec.meshFile = instancesDir / r.at("mesh").get<std::string>();
      rec.samplesFile = instancesDir / r.at("samples").get<std::string>();
      out.push_back(std::move(rec));
    } catch (const json::exception& e) {
      throw InputError(where, e.what());
    }
  }
  return out;
}

}  // namespace dtf

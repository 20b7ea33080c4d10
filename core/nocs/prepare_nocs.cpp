#include "core/nocs/prepare_nocs.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <set>
#include <system_error>
#include <thread>
#include <tuple>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/median.h"
#include "core/common/parallel_for.h"
#include "core/common/text_file.h"
#include "core/data/instance_set.h"
#include "core/io/gt_file.h"
#include "core/io/intrinsics_file.h"
#include "core/io/mesh_file.h"
#include "core/nocs/nocs_frames.h"
#include "core/nocs/nocs_splits.h"
#include "core/nocs/prepare_instance_sizes.h"
#include "core/nocs/published_gt.h"

namespace dtf {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The tight box of a written instance mesh: the extents the frames' derived sizes scale, read back
// from the file so that a resumed run uses the very numbers a run from scratch does.
Eigen::Vector3d meshExtents(const fs::path& plyFile) {
  const TriangleMesh mesh = readTriangleMesh(plyFile);
  if (mesh.vertices.empty()) throw InputError(plyFile.string(), "has no vertices");
  Eigen::Vector3d lo = mesh.vertices.front().cast<double>(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v.cast<double>());
    hi = hi.cwiseMax(v.cast<double>());
  }
  return hi - lo;
}

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
bool isFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

void createFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !isFolder(dir)) throw InputError(dir.string(), "cannot create the output folder: " + ec.message());
}

// Writes `bytes` unless the file already holds exactly them (a second run writes nothing new).
void writeIfChanged(const fs::path& file, const std::string& bytes) {
  if (isFile(file)) {
    try {
      if (readWholeFile(file) == bytes) return;
    } catch (const InputError&) {
    }
  }
  writeBytesAtomically(file, bytes);
}

using IntrinsicsKey = std::tuple<double, double, double, double, int, int>;
IntrinsicsKey keyOf(const CameraIntrinsics& k) { return {k.fx, k.fy, k.cx, k.cy, k.width, k.height}; }

// Collects what the workers report: warnings (a bounded number kept), skips, progress.
class RunLog {
 public:
  RunLog(PrepareNocsSummary& summary, const PrepareProgress& progress) : summary_(summary), progress_(progress) {}
  void warn(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++summary_.warningCount;
    if (summary_.warnings.size() < PrepareNocsSummary::kMaxKeptWarnings) summary_.warnings.push_back(text);
  }
  void skip(PrepareSkip s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (progress_.skipped) progress_.skipped(s);
    summary_.skipped.push_back(std::move(s));
  }
  void done() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (progress_.itemDone) progress_.itemDone(done_);
  }
  void start(const std::string& stage, int total, int alreadyThere) {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = 0;
    if (progress_.stageStarted) progress_.stageStarted(stage, total, alreadyThere);
  }
  void finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (progress_.stageFinished) progress_.stageFinished();
  }
  std::mutex& mutex() { return mutex_; }

 private:
  PrepareNocsSummary& summary_;
  const PrepareProgress& progress_;
  std::mutex mutex_;
  int done_ = 0;
};

struct SplitWork {
  const NocsSplit* split = nullptr;
  fs::path setDir, sceneDir, instanceDir;
  std::map<std::string, Eigen::Vector3d> extents;  // canonical extents by model name
  std::vector<std::string> modelNames;             // the split's models under the root
};

// The models of one split: prepared and written unless an earlier run did.
void prepareModels(const PrepareNocsOptions& o, SplitWork& w, PrepareSplitSummary& s, RunLog& log) {
  std::vector<NocsModelRef> models;
  try {
    models = listNocsModels(o.root, *w.split);
  } catch (const InputError& e) {
    log.warn(w.split->name + ": no models prepared: " + e.what());
    return;
  }
  s.modelsListed = static_cast<int>(models.size());
  for (const auto& m : models) w.modelNames.push_back(m.name);
  createFolder(w.instanceDir);
  std::set<std::string> indexed;
  if (isFile(w.setDir / "instances" / "index.json"))
    for (const auto& r : readInstanceIndex(w.setDir))
      if (r.split == w.split->outSplit) indexed.insert(r.name);
  std::vector<int> pending;
  for (int i = 0; i < static_cast<int>(models.size()); ++i) {
    const std::string& name = models[i].name;
    const bool there = indexed.count(name) && isFile(w.instanceDir / (name + ".ply")) &&
                       isFile(w.instanceDir / (name + ".sdf"));
    if (there)
      ++s.modelsAlreadyThere;
    else
      pending.push_back(i);
  }
  log.start("models " + w.split->name, static_cast<int>(pending.size()), s.modelsAlreadyThere);
  std::vector<double> seconds(pending.size(), -1);
  parallelFor(static_cast<int>(pending.size()), o.threads, [&](int t) {
    const NocsModelRef& model = models[pending[t]];
    const auto start = Clock::now();
    PreparedInstance instance;
    try {
      instance = prepareMeshInstance(model, o.mesh);  // its samples' seed: o.mesh.seed and its name
    } catch (const InputError& e) {
      log.skip({w.split->name, model.name, e.what()});
      log.done();
      return;
    } catch (const cv::Exception& e) {
      log.skip({w.split->name, model.name, model.objFile.string() + ": " + e.what()});
      log.done();
      return;
    }
    for (const auto& warning : instance.warnings) log.warn(w.split->name + " model " + model.name + ": " + warning);
    writeMeshInstance(w.setDir, w.split->outSplit, instance);  // a write failure ends the run
    seconds[t] = secondsSince(start);
    log.done();
  });
  log.finish();
  for (size_t t = 0; t < pending.size(); ++t) {
    if (seconds[t] < 0) continue;
    ++s.modelsPrepared;
    s.meshNames.push_back(models[pending[t]].name);
    s.meshSeconds.push_back(seconds[t]);
  }
  s.modelsSkipped = static_cast<int>(pending.size()) - s.modelsPrepared;
}

// The canonical extents of the split's instances written so far (now or by an earlier run).
void readExtents(SplitWork& w, RunLog& log) {
  if (!isFile(w.setDir / "instances" / "index.json")) {
    log.warn(w.split->name + ": " + (w.setDir / "instances" / "index.json").string() +
             " is missing: no model extents, so derived sizes come from the visible coordinates only "
             "(prepare the instances first)");
    return;
  }
  std::vector<InstanceRecord> records;
  for (auto& r : readInstanceIndex(w.setDir))
    if (r.split == w.split->outSplit) records.push_back(std::move(r));
  // One mesh at a time: OpenMesh's reader (a process-wide IO manager) is not thread-safe, and
  // two threads reading PLYs at once crashed it.
  for (const InstanceRecord& r : records) {
    try {
      w.extents[r.name] = meshExtents(r.meshFile);
    } catch (const InputError& e) {
      log.warn(w.split->name + " model " + r.name + ": " + e.what());
    }
  }
}

// The frames of one split.
void prepareFrames(const PrepareNocsOptions& o, SplitWork& w, PrepareSplitSummary& s, RunLog& log,
                   const PublishedGtTable* published) {
  std::vector<NocsFrameRef> refs;
  try {
    refs = listNocsSplitFrames(o.root, *w.split);
  } catch (const InputError& e) {
    log.warn(w.split->name + ": no frames prepared: " + e.what());
    return;
  }
  const int n = o.maxFrames > 0 ? std::min(o.maxFrames, static_cast<int>(refs.size())) : static_cast<int>(refs.size());
  s.framesListed = n;
  if (n == 0) return;
  createFolder(w.sceneDir);
  std::vector<char> present(n, 0);  // the frame is in the output when this split's stage ends
  std::vector<int> pending, there;
  for (int k = 0; k < n; ++k) {
    if (preparedFrameExists(w.sceneDir / preparedFrameName(k))) {
      present[k] = 1;
      there.push_back(k);
    } else {
      pending.push_back(k);
    }
  }
  s.framesAlreadyThere = static_cast<int>(there.size());
  const bool camera = w.split->source == NocsSource::Camera;
  FirstFrameSizes sizes;
  // The model of a ground-truth object: its own name, else meta.txt's for its instance id.
  auto offerSizes = [&](int k, const RgbdFrame& frame, const std::vector<GtObject>& gt) {
    for (const GtObject& g : gt) {
      std::string model = g.model;
      if (model.empty())
        if (const MetaEntry* e = frame.metaFor(g.instanceId)) model = e->model;
      if (!model.empty()) sizes.offer(model, k, g.pose.size);
    }
  };
  if (camera && !there.empty()) {
    // Sizes of frames an earlier run wrote, from their gt.json and meta.txt.
    parallelFor(static_cast<int>(there.size()), o.threads, [&](int i) {
      const int k = there[i];
      const fs::path prefix = w.sceneDir / preparedFrameName(k);
      try {
        RgbdFrame frame;
        frame.meta = readMetaFile(prefix.string() + "_meta.txt");
        offerSizes(k, frame, readGtFile(prefix.string() + "_gt.json"));
      } catch (const InputError& e) {
        log.warn(w.split->name + " frame " + preparedFrameName(k) + ": " + e.what());
      }
    });
  }

  const CanonicalExtentsLookup lookup = [&w](const std::string& model) -> std::optional<Eigen::Vector3d> {
    const auto it = w.extents.find(model);
    if (it == w.extents.end()) return std::nullopt;
    return it->second;
  };
  std::vector<double> seconds(pending.size(), -1);
  std::vector<char> copied(pending.size(), 0);
  std::vector<int> withoutGt(pending.size(), 0);
  std::map<IntrinsicsKey, std::pair<int, CameraIntrinsics>> intrinsics;  // first frame of each camera seen
  std::map<IntrinsicsKey, int> intrinsicsCount;
  log.start("frames " + w.split->name, static_cast<int>(pending.size()), s.framesAlreadyThere);
  parallelFor(static_cast<int>(pending.size()), o.threads, [&](int t) {
    const int k = pending[t];
    const NocsFrameRef& ref = refs[k];
    const auto start = Clock::now();
    NocsFrameResult result;
    try {
      result = readPublishedNocsFrame(ref, lookup, published);
    } catch (const InputError& e) {
      log.skip({w.split->name, ref.id, e.what()});
      log.done();
      return;
    } catch (const cv::Exception& e) {
      log.skip({w.split->name, ref.id, ref.prefix.string() + ": " + e.what()});
      log.done();
      return;
    }
    RgbdFrame& frame = result.frame;
    if (!frame.gt) frame.gt.emplace();
    for (const auto& warning : result.warnings)
      log.warn(warning.compare(0, ref.id.size(), ref.id) == 0 ? warning : ref.id + ": " + warning);
    for (const MetaEntry& e : frame.meta) {
      if (e.category == Category::Distractor) continue;
      const bool posed = std::any_of(frame.gt->begin(), frame.gt->end(),
                                     [&](const GtObject& g) { return g.instanceId == e.instanceId; });
      if (!posed) ++withoutGt[t];
    }
    const fs::path prefix = w.sceneDir / preparedFrameName(k);
    const fs::path colorSource = ref.prefix.string() + "_color.png";
    copied[t] = writePreparedFrame(prefix, frame, colorSource, o.color);  // a write failure ends the run
    if (camera) offerSizes(k, frame, *frame.gt);
    {
      std::lock_guard<std::mutex> lock(log.mutex());
      const IntrinsicsKey key = keyOf(frame.intrinsics);
      auto it = intrinsics.find(key);
      if (it == intrinsics.end() || k < it->second.first) intrinsics[key] = {k, frame.intrinsics};
      ++intrinsicsCount[key];
    }
    present[k] = 1;
    seconds[t] = secondsSince(start);
    log.done();
  });
  log.finish();
  for (size_t t = 0; t < pending.size(); ++t) {
    if (seconds[t] < 0) continue;
    ++s.framesPrepared;
    s.frameSeconds.push_back(seconds[t]);
    s.colorCopied += copied[t];
    s.objectsWithoutGt += withoutGt[t];
  }
  s.framesSkipped = static_cast<int>(pending.size()) - s.framesPrepared;

  // sources.txt: every frame now in the folder, in order, with those an earlier run with a larger
  // --max-frames wrote beyond this run's.
  std::string sources;
  for (int k = 0; k < static_cast<int>(refs.size()); ++k)
    if (k < n ? present[k] : preparedFrameExists(w.sceneDir / preparedFrameName(k)))
      sources += preparedFrameName(k) + " " + refs[k].id + "\n";
  writeIfChanged(w.sceneDir / "sources.txt", sources);

  // intrinsics.json: the camera of the lowest-numbered frame read now (the published splits have
  // one camera each); a frame with another camera is named, since the folder can hold only one.
  const fs::path intrinsicsFile = w.sceneDir / "intrinsics.json";
  if (!intrinsics.empty()) {
    auto chosen = intrinsics.begin();
    for (auto it = intrinsics.begin(); it != intrinsics.end(); ++it)
      if (it->second.first < chosen->second.first) chosen = it;
    for (const auto& [key, first] : intrinsics)
      if (key != chosen->first)
        log.warn(w.split->name + ": " + std::to_string(intrinsicsCount[key]) + " frames (first " +
                 preparedFrameName(first.first) + ", " + refs[first.first].id + ") have another camera than frame " +
                 preparedFrameName(chosen->second.first) + "; " + intrinsicsFile.string() + " holds the latter's");
    bool same = false;
    if (isFile(intrinsicsFile)) {
      try {
        same = keyOf(readIntrinsicsFile(intrinsicsFile)) == chosen->first;
      } catch (const InputError&) {
      }
    }
    if (!same) writeIntrinsicsFile(intrinsicsFile, chosen->second.second);
  } else if (!there.empty() && !isFile(intrinsicsFile)) {
    // Every frame was there but not the camera (a run stopped between the two): from the first frame.
    const NocsFrameResult first = readPublishedNocsFrame(refs[there.front()], lookup, published);
    writeIntrinsicsFile(intrinsicsFile, first.frame.intrinsics);
  }

  // CAMERA25: the instances' metric sizes from the frames.
  if (camera && isFile(w.setDir / "instances" / "index.json")) {
    const auto found = sizes.sizes();
    std::map<std::string, Eigen::Vector3d> mine;
    int unseen = 0;
    std::string firstUnseen;
    for (const std::string& name : w.modelNames) {
      const auto it = found.find(name);
      if (it != found.end())
        mine.emplace(name, it->second);
      else if (unseen++ == 0)
        firstUnseen = name;
    }
    updateInstanceMetricSizes(w.setDir, mine);
    if (unseen > 0)
      log.warn(w.split->name + ": " + std::to_string(unseen) + " models (first " + firstUnseen +
               ") appear in no prepared frame; their metric size stays their canonical extents (diagonal 1 m)");
  }
}

nlohmann::json timingJson(std::vector<double> seconds) {
  nlohmann::json j = {{"count", seconds.size()}};
  if (seconds.empty()) return j;
  std::sort(seconds.begin(), seconds.end());
  double sum = 0;
  for (double v : seconds) sum += v;
  j["mean_s"] = sum / seconds.size();
  j["median_s"] = median(seconds);
  j["p95_s"] = seconds[std::min(seconds.size() - 1, static_cast<size_t>(0.95 * seconds.size()))];
  j["max_s"] = seconds.back();
  j["total_s"] = sum;
  return j;
}

}  // namespace

std::string preparedFrameName(int index) {
  char name[16];
  std::snprintf(name, sizeof(name), "%06d", index);
  return name;
}

#define DTF_SUM(field)                                       \
  int total = 0;                                             \
  for (const auto& s : splits) total += s.field;             \
  return total;
int PrepareNocsSummary::framesPrepared() const { DTF_SUM(framesPrepared) }
int PrepareNocsSummary::framesAlreadyThere() const { DTF_SUM(framesAlreadyThere) }
int PrepareNocsSummary::framesSkipped() const { DTF_SUM(framesSkipped) }
int PrepareNocsSummary::modelsPrepared() const { DTF_SUM(modelsPrepared) }
int PrepareNocsSummary::modelsAlreadyThere() const { DTF_SUM(modelsAlreadyThere) }
int PrepareNocsSummary::modelsSkipped() const { DTF_SUM(modelsSkipped) }
int PrepareNocsSummary::objectsWithoutGt() const { DTF_SUM(objectsWithoutGt) }
#undef DTF_SUM

PrepareNocsSummary prepareNocs(const PrepareNocsOptions& o, const PrepareProgress& progress) {
  if (o.root.empty()) throw InputError("--root", "the NOCS data folder is required");
  if (!isFolder(o.root)) throw InputError(o.root.string(), "--root must be a folder (the NOCS README layout)");
  if (o.out.empty()) throw InputError("--out", "the output folder is required");
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads", "must be 1..256, got " + std::to_string(o.threads));
  if (o.maxFrames < 0) throw InputError("--max-frames", "must be >= 0 (0: every frame)");
  if (!o.instances && !o.frames) throw InputError("--instances-only", "and --frames-only together leave nothing to do");
  if (o.splits.empty()) throw InputError("--splits", "names no split");
  std::vector<const NocsSplit*> splits;
  for (const std::string& name : o.splits) {
    const NocsSplit* s = &nocsSplitByName(name);
    if (std::find(splits.begin(), splits.end(), s) != splits.end()) throw InputError("--splits", "names " + name + " twice");
    splits.push_back(s);
  }
  std::optional<PublishedGtTable> published;
  if (!o.gtsFile.empty()) published = readPublishedGtTable(o.gtsFile);
  createFolder(o.out);

  const auto start = Clock::now();
  PrepareNocsSummary summary;
  RunLog log(summary, progress);
  std::vector<SplitWork> work(splits.size());
  summary.splits.resize(splits.size());
  for (size_t i = 0; i < splits.size(); ++i) {
    SplitWork& w = work[i];
    w.split = splits[i];
    w.setDir = o.out / w.split->outSet;
    w.sceneDir = w.setDir / "scenes" / splitName(w.split->outSplit);
    w.instanceDir = w.setDir / "instances" / splitName(w.split->outSplit);
    PrepareSplitSummary& s = summary.splits[i];
    s.split = w.split->name;
    s.sceneDir = w.sceneDir;
    s.instanceDir = w.instanceDir;
    s.present = isFolder(o.root / w.split->frameFolder) || isFolder(o.root / w.split->modelFolder);
    if (!s.present)
      log.warn(w.split->name + ": neither " + (o.root / w.split->frameFolder).string() + " nor " +
               (o.root / w.split->modelFolder).string() + " is there; split skipped");
  }
  // Instances first: the frames' derived sizes need every model's extents.
  if (o.instances)
    for (size_t i = 0; i < splits.size(); ++i)
      if (summary.splits[i].present) prepareModels(o, work[i], summary.splits[i], log);
  if (o.frames)
    for (size_t i = 0; i < splits.size(); ++i) {
      if (!summary.splits[i].present) continue;
      if (!o.instances) {
        // Frames only: the models' names (for the CAMERA sizes) from the listing, if it is there.
        try {
          for (const auto& m : listNocsModels(o.root, *work[i].split)) work[i].modelNames.push_back(m.name);
        } catch (const InputError&) {
        }
      }
      readExtents(work[i], log);
      prepareFrames(o, work[i], summary.splits[i], log, published ? &*published : nullptr);
    }
  summary.seconds = secondsSince(start);
  writePrepareReport(o.out / "prepare_report.json", o, summary);

  const int available = summary.framesPrepared() + summary.framesAlreadyThere() + summary.modelsPrepared() +
                        summary.modelsAlreadyThere();
  if (available == 0) {
    std::string why;
    if (!summary.skipped.empty())
      why = std::to_string(summary.skipped.size()) + " models and frames could not be read (first: " +
            summary.skipped.front().reason + ")";
    else if (!summary.warnings.empty())
      why = summary.warnings.front();
    else
      why = "the splits hold no models and no frames";
    throw InputError(o.root.string(), "nothing could be prepared: " + why);
  }
  return summary;
}

void writePrepareReport(const fs::path& file, const PrepareNocsOptions& o, const PrepareNocsSummary& summary) {
  using nlohmann::json;
  json splits = json::array();
  for (const auto& s : summary.splits) {
    json meshes = json::array();
    for (size_t i = 0; i < s.meshNames.size(); ++i) meshes.push_back({{"name", s.meshNames[i]}, {"seconds", s.meshSeconds[i]}});
    splits.push_back({{"split", s.split},
                      {"present", s.present},
                      {"scenes", s.sceneDir.string()},
                      {"instances", s.instanceDir.string()},
                      {"models", {{"listed", s.modelsListed},
                                  {"prepared", s.modelsPrepared},
                                  {"already_there", s.modelsAlreadyThere},
                                  {"skipped", s.modelsSkipped}}},
                      {"frames", {{"listed", s.framesListed},
                                  {"prepared", s.framesPrepared},
                                  {"already_there", s.framesAlreadyThere},
                                  {"skipped", s.framesSkipped},
                                  {"color_copied", s.colorCopied}}},
                      {"objects_without_gt", s.objectsWithoutGt},
                      {"seconds_per_frame", timingJson(s.frameSeconds)},
                      {"seconds_per_mesh", timingJson(s.meshSeconds)},
                      {"meshes", meshes}});
  }
  json skipped = json::array();
  for (const auto& s : summary.skipped) skipped.push_back({{"split", s.split}, {"item", s.item}, {"reason", s.reason}});
  json splitNames = o.splits;
  const json report = {{"format", "dtf-prepare-report-1"},
                       {"root", o.root.string()},
                       {"out", o.out.string()},
                       {"splits_requested", splitNames},
                       {"threads", o.threads},
                       {"max_frames", o.maxFrames},
                       {"gts", o.gtsFile.string()},
                       {"color", o.color == PreparedColor::Copy ? "copy" : "encode"},
                       {"seconds", summary.seconds},
                       {"totals", {{"models_prepared", summary.modelsPrepared()},
                                   {"models_already_there", summary.modelsAlreadyThere()},
                                   {"models_skipped", summary.modelsSkipped()},
                                   {"frames_prepared", summary.framesPrepared()},
                                   {"frames_already_there", summary.framesAlreadyThere()},
                                   {"frames_skipped", summary.framesSkipped()},
                                   {"objects_without_gt", summary.objectsWithoutGt()}}},
                       {"splits", splits},
                       {"skipped", skipped},
                       {"warning_count", summary.warningCount},
                       {"warnings", summary.warnings}};
  writeBytesAtomically(file, report.dump(1) + "\n");
}

}  // namespace dtf

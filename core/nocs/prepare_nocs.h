// `dtf prepare nocs`: the published NOCS data (CAMERA25, REAL275, obj_models, gts) turned into the
// project's data set layout, so that every trainer and `dtf eval` read it unchanged:
//   OUT/<camera|real>/instances/index.json, instances/<train|test>/<model>.ply, .sdf
//   OUT/<camera|real>/scenes/<train|test>/NNNNNN_{color,depth,mask,coord}.png, _meta.txt, _gt.json
//   OUT/<camera|real>/scenes/<train|test>/intrinsics.json, sources.txt ("NNNNNN published-id")
//   OUT/prepare_report.json (counts, warnings, skipped files, timings)
// NNNNNN is the frame's 6-digit, zero-padded place in the split's published order (listNocsSplitFrames),
// so the same published frame gets the same name whatever --max-frames, and 275,000 frames fit.
//
// Instances come first: a frame's derived ground truth needs its model's canonical extents, which
// are read back from the instance's written mesh (the same numbers whether the instance was made
// now or by an earlier run). CAMERA's models are diagonal 1 with no metric size of their own; an
// instance's metric size is the ground-truth size of the model in the first prepared frame (in
// published order) that shows it, written into index.json after the frames (a model that no
// prepared frame shows keeps its canonical extents, with a warning).
//
// Parallel over `threads` workers pulling models / frames from an atomic counter; the files do not
// depend on the thread count. Resumable: an instance whose .ply, .sdf and index entry exist, and a
// frame whose gt.json (written last) exists, are skipped. A model or frame that cannot be read is
// reported (file and reason) and skipped; a file that cannot be written stops the run.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/nocs/nocs_models.h"
#include "core/nocs/nocs_splits.h"
#include "core/nocs/prepare_frame_writer.h"

namespace dtf {

struct PrepareNocsOptions {
  std::filesystem::path root;   // the NOCS README layout: camera/, camera_full_depths/, real/, obj_models/
  std::filesystem::path out;
  std::vector<std::string> splits = nocsSplitNames();
  int threads = 2;
  int maxFrames = 0;            // per split, the first ones in published order; 0 = all
  std::filesystem::path gtsFile;  // scripts/nocs_gts_to_json.py's output; empty = derive every pose
  bool instances = true;        // prepare the models of each split
  bool frames = true;           // prepare the frames of each split
  PreparedColor color = PreparedColor::Copy;
  MeshInstanceOptions mesh;
};

// A model or frame that was skipped, and why (the InputError's message, which names the file).
struct PrepareSkip {
  std::string split;
  std::string item;    // model name or published frame id
  std::string reason;
};

struct PrepareSplitSummary {
  std::string split;
  std::filesystem::path sceneDir, instanceDir;
  bool present = true;          // false: neither its frame nor its model folder is under the root
  int modelsListed = 0, modelsPrepared = 0, modelsAlreadyThere = 0, modelsSkipped = 0;
  int framesListed = 0, framesPrepared = 0, framesAlreadyThere = 0, framesSkipped = 0;
  int objectsWithoutGt = 0;     // objects of the six categories in prepared frames' meta.txt with no pose
  int colorCopied = 0;          // prepared frames whose colour is a byte copy of the published file
  std::vector<double> meshSeconds;   // per model prepared now, in model order (names in meshNames)
  std::vector<std::string> meshNames;
  std::vector<double> frameSeconds;  // per frame prepared now (read + ground truth + write)
};

struct PrepareNocsSummary {
  std::vector<PrepareSplitSummary> splits;
  std::vector<PrepareSkip> skipped;        // every skipped model and frame
  std::vector<std::string> warnings;       // the first kMaxKeptWarnings
  long long warningCount = 0;              // all of them
  double seconds = 0;
  static constexpr size_t kMaxKeptWarnings = 2000;

  int framesPrepared() const;
  int framesAlreadyThere() const;
  int framesSkipped() const;
  int modelsPrepared() const;
  int modelsAlreadyThere() const;
  int modelsSkipped() const;
  int objectsWithoutGt() const;
};

// What the caller is told as the run goes (from worker threads, one call at a time): a stage
// ("models camera_train", "frames real_test") starting with `total` items, then each item done.
struct PrepareProgress {
  std::function<void(const std::string& stage, int total, int alreadyThere)> stageStarted;
  std::function<void(int done)> itemDone;
  std::function<void()> stageFinished;
  std::function<void(const PrepareSkip&)> skipped;
};

// Runs the preparation. Throws InputError for bad options (unknown split, threads < 1, a root that
// is not a folder, an unreadable --gts file) and when nothing at all could be prepared (naming
// why); per-item failures are in the summary instead.
PrepareNocsSummary prepareNocs(const PrepareNocsOptions& options, const PrepareProgress& progress = {});

// OUT/prepare_report.json: the summary as JSON (counts per split, skipped items, warnings, timing
// statistics per frame and per mesh).
void writePrepareReport(const std::filesystem::path& file, const PrepareNocsOptions& options,
                        const PrepareNocsSummary& summary);

// The name of frame k of a prepared split: "000042".
std::string preparedFrameName(int index);

}  // namespace dtf

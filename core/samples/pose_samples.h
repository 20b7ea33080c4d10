// What the pose trainer learns from: the observed points of every annotated object of a data
// set's scenes (back-projected through the ground-truth masks), the instances' canonical meshes
// (for viewpoint sampling and for the model points of L_pose) and the category mean sizes (the
// residual size head's prior).
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/samples/pose_sample.h"
#include "core/samples/viewpoint_sampling.h"

namespace dtf {

struct SceneSampleStats {
  int frames = 0, objects = 0;
  int skippedFewPoints = 0;  // objects with fewer than minPoints valid depth pixels
};

// Every object of every frame in dataDir/scenes/<split> whose gt.json entry has an instance id:
// mask == id, valid depth, back-projected; at most maxPoints kept (random subset, seeded).
// Throws InputError (from the frame reader) for unreadable frames; a split without frames too.
// withDistractors: also the distractors of meta.txt (NOCS class 0: category Distractor, no pose),
// which the point classifier's distractor class learns from; they are not counted in stats.
std::vector<PoseTrainingSample> loadSceneSamples(const std::filesystem::path& dataDir, const std::string& split,
                                                 int minPoints, int maxPoints, SceneSampleStats* stats = nullptr,
                                                 bool withDistractors = false);

// The canonical meshes dataDir/instances/<split>/<name>.ply of the instances named in `samples`,
// with the metric size they have there (the first sample's).
std::vector<ViewInstance> loadViewInstances(const std::filesystem::path& dataDir, const std::string& split,
                                            const std::vector<PoseTrainingSample>& samples);

// Every instance of the split from DIR/instances/index.json (mesh and metric size): viewpoint
// sampling needs no scenes. maxPerCategory > 0 keeps the first N of each category.
std::vector<ViewInstance> loadViewInstancesFromIndex(const std::filesystem::path& dataDir, const std::string& split,
                                                     int maxPerCategory = 0);

// count uniform surface points of each mesh (canonical frame), keyed by instance name.
std::map<std::string, std::vector<Eigen::Vector3f>> sampleModelPoints(const std::vector<ViewInstance>& instances,
                                                                       int count, uint32_t seed);

// Mean metric box size per category (rows in kCategories order); categories without samples get
// the mean over all samples.
Eigen::Matrix<double, 6, 3> meanCategorySizes(const std::vector<PoseTrainingSample>& samples);

}  // namespace dtf

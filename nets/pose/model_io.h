// Saving and loading a trained pose network. A model folder holds
//   pose.pt          parameters and buffers (mean category sizes included)
//   pose_manifest.json {"format": "dtf-pose-1", "config": {...}, "template_code_dim", "deformation_code_dim",
//                       "mean_sizes": {"bottle": [x, y, z], ...}, "weights": "pose.pt", "training": {...}}
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "nets/pose/network.h"

namespace dtf::nets {

void savePoseModel(PoseNetwork& net, const std::filesystem::path& dir, const nlohmann::json& training = nullptr);

// Throws InputError naming the file when the folder, manifest or weights are missing or disagree.
PoseNetwork loadPoseModel(const std::filesystem::path& dir, torch::Device device = torch::kCPU);

}  // namespace dtf::nets

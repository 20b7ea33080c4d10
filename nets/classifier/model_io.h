// Saving and loading a trained point classifier. A model folder holds
//   classifier.pt             parameters (torch::save of the module state)
//   classifier_manifest.json  {"format": "dtf-classifier-1", "config": {...}, "weights": "classifier.pt",
//                              "training": {...}}
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

#include "nets/classifier/network.h"

namespace dtf::nets {

// Writes the weights and the manifest atomically into dir (created if needed).
void savePointClassifier(PointClassifier& net, const std::filesystem::path& dir, const nlohmann::json& training = nullptr);

// Throws InputError naming the file when the folder, manifest or weights are missing or disagree.
PointClassifier loadPointClassifier(const std::filesystem::path& dir, torch::Device device = torch::kCPU);

}  // namespace dtf::nets

// Saving and loading a trained field. A model folder holds
//   field.pt        the module's parameters and buffers (torch::save): T, D, z, v, g
//   manifest.json   {"format": "dtf-field-1", "config": {...}, "weights": "field.pt",
//                    "category_codes": {"bottle": [g...], ...},
//                    "instances": [{"name", "category", "z": [...], "v": [...]}], "training": {...}}
// The manifest is readable without libtorch (codes, names); the loader checks it against the weights.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "nets/field/model.h"

namespace dtf::nets {

// Writes weightsName and manifest.json atomically into dir (created if needed); `training` is stored
// as the manifest's "training" entry (timings, steps), may be null.
void saveFieldModel(FieldModel& model, const std::filesystem::path& dir, const nlohmann::json& training = nullptr,
                    const std::string& weightsName = "field.pt", const std::string& manifestName = "manifest.json");

// Throws InputError naming the file when the manifest or weights are missing, truncated, of the
// wrong shapes, or disagree with each other.
FieldModel loadFieldModel(const std::filesystem::path& dir, torch::Device device = torch::kCPU,
                          const std::string& manifestName = "manifest.json");

}  // namespace dtf::nets

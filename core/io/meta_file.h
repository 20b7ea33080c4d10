// NNNN_meta.txt of the NOCS layout: one line per instance in the frame, either
//   inst_id class_id model_name            (REAL275 and this project's generator)
//   inst_id class_id synset model_id       (CAMERA25; synset is the ShapeNet category folder)
// inst_id is the instance's value in NNNN_mask.png (0..254; 255 is background), class_id the
// NOCS class id (0 distractor, 1 bottle ... 6 mug; core/common/category.h).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/category.h"

namespace dtf {

struct MetaEntry {
  int instanceId = 0;
  Category category = Category::Distractor;
  std::string model;   // model_name (REAL) or model_id (CAMERA)
  std::string synset;  // empty for the three-field form
};

// Blank lines are skipped. Throws InputError "file:line" for a line without 3 or 4 fields, a
// non-integer or out-of-range id, an unknown class id, or an instance id given twice.
std::vector<MetaEntry> readMetaFile(const std::filesystem::path& file);

// The text parseMetaText reads; `where` names the source in errors.
std::vector<MetaEntry> parseMetaText(const std::string& text, const std::string& where);

// One line per entry (four fields when synset is non-empty), written atomically.
void writeMetaFile(const std::filesystem::path& file, const std::vector<MetaEntry>& entries);

}  // namespace dtf

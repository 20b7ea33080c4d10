// NNNN_gt.json: {"objects": [OBJ, ...]} with OBJ in the `dtf metrics` object format
//   {"category": "mug", "R": [9 numbers, row-major, object to camera], "t": [x, y, z] metres,
//    "size": [3 full extents, metres], "handle_visible": bool}
// plus the frame-level fields "instance_id" (int), "model" (string) and "params" (any JSON), all
// three optional. handle_visible is required for mugs, as in a `dtf metrics` ground-truth file
// (core/eval/eval_file.h), and the pose is checked the same way.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/eval_object.h"
#include "core/io/gt_object.h"

namespace dtf {

// Throws InputError "file object N[ field]" for bad JSON, a missing field, an unknown category,
// an R that is not a rotation (|R^T R - I| or |det R - 1| above 1e-3; R is then snapped to the
// nearest rotation), non-finite t, t.z <= 0 (at or behind the camera), a size <= 0, a mug without
// handle_visible, an instance_id outside the mask's 0..254, or one given to two objects.
std::vector<GtObject> readGtFile(const std::filesystem::path& file);

// The same on parsed JSON; `where` names the source in errors.
std::vector<GtObject> gtObjectsFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json gtObjectsToJson(const std::vector<GtObject>& objects);

// The frame's objects as `dtf metrics` ground truth (core/eval), e.g. to build a GT.json from gt files.
EvalFrame evalFrameFromGt(const std::string& frameId, const std::vector<GtObject>& objects);

// Atomic write (R row-major, full double precision).
void writeGtFile(const std::filesystem::path& file, const std::vector<GtObject>& objects);

}  // namespace dtf

// NNNN_gt.json: {"objects": [OBJ, ...]} with OBJ in the `dtf metrics` object format
//   {"category": "mug", "R": [9 numbers, row-major, object to camera], "t": [x, y, z] metres,
//    "size": [3 full extents, metres], "handle_visible": bool}
// plus the frame-level fields "instance_id" (int), "model" (string) and "params" (any JSON), all
// three optional. handle_visible is optional (default true).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/gt_object.h"

namespace dtf {

// Throws InputError "file object N[ field]" for bad JSON, a missing field, an unknown category,
// an R that is not a rotation (orthonormal to 1e-3, det +1), non-finite t, or a size <= 0.
std::vector<GtObject> readGtFile(const std::filesystem::path& file);

// The same on parsed JSON; `where` names the source in errors.
std::vector<GtObject> gtObjectsFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json gtObjectsToJson(const std::vector<GtObject>& objects);

// Atomic write (R row-major, full double precision).
void writeGtFile(const std::filesystem::path& file, const std::vector<GtObject>& objects);

}  // namespace dtf

// The ground-truth and prediction files of `dtf metrics`:
//   {"frames": [{"frame": "<id>", "objects": [OBJ, ...]}, ...]}
//   OBJ = {"category": "mug", "R": [9 numbers, row-major, object to camera], "t": [x, y, z] metres,
//          "size": [3 full box extents in metres along the object x, y, z],
//          "handle_visible": bool (required for ground-truth mugs), "score": 0..1 (predictions)}
// Reading validates everything and names the file, frame and object of the first problem.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/eval_object.h"

namespace dtf {

enum class EvalFileKind { GroundTruth, Prediction };

// Throws InputError("<file> frame <id> object <i>", ...) for: bad JSON, a missing or mistyped
// field, an unknown category, an R that is not a rotation (|R R^T - I| or |det R - 1| above
// 1e-3: R must carry no scale, the size does), a size that is not positive, a score outside
// 0..1, duplicate frame ids, a ground-truth object at or behind the camera (t.z <= 0), and an
// optional "instance_id" that is negative or repeated within a frame. R is re-orthonormalised
// (nearest rotation) after the check.
std::vector<EvalFrame> parseEvalJson(const std::string& text, const std::string& fileName, EvalFileKind kind);
std::vector<EvalFrame> readEvalFile(const std::filesystem::path& file, EvalFileKind kind);

// The same format back (handle_visible written for mugs, score for predictions); atomic write.
std::string evalJsonString(const std::vector<EvalFrame>& frames, EvalFileKind kind);
void writeEvalFile(const std::filesystem::path& file, const std::vector<EvalFrame>& frames, EvalFileKind kind);

}  // namespace dtf

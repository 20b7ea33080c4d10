#include "core/io/intrinsics_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

namespace fs = std::filesystem;

std::string IntrinsicsSource::describe() const {
  switch (kind) {
    case Kind::File: return "file " + file.string();
    case Kind::Camera25Default: return "CAMERA25 default (no intrinsics.json; 3-channel depth)";
    case Kind::Real275Default: return "REAL275 default (no intrinsics.json; 16-bit depth)";
    case Kind::CommandLine: return "--intrinsics fx,fy,cx,cy given on the command line";
  }
  return "";
}

void validateIntrinsics(const CameraIntrinsics& k, const std::string& where) {
  if (!(std::isfinite(k.fx) && k.fx > 0)) throw InputError(where, "fx must be a positive focal length, got " + std::to_string(k.fx));
  if (!(std::isfinite(k.fy) && k.fy > 0)) throw InputError(where, "fy must be a positive focal length, got " + std::to_string(k.fy));
  if (k.width <= 0 || k.height <= 0)
    throw InputError(where, "width and height must be positive, got " + std::to_string(k.width) + "x" + std::to_string(k.height));
  if (!(std::isfinite(k.cx) && k.cx >= 0 && k.cx <= k.width && std::isfinite(k.cy) && k.cy >= 0 && k.cy <= k.height))
    throw InputError(where, "principal point (" + std::to_string(k.cx) + ", " + std::to_string(k.cy) +
                                ") lies outside the " + std::to_string(k.width) + "x" + std::to_string(k.height) + " image");
}

CameraIntrinsics readIntrinsicsFile(const fs::path& file) {
  const std::string where = file.string();
  const std::string text = readWholeFile(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(where, "expected a JSON object {\"fx\", \"fy\", \"cx\", \"cy\", \"width\", \"height\"}");
  auto number = [&](const char* key) {
    if (!j.contains(key)) throw InputError(where, std::string("missing field \"") + key + "\"");
    if (!j[key].is_number()) throw InputError(where, std::string("field \"") + key + "\" must be a number");
    return j[key].get<double>();
  };
  auto integer = [&](const char* key) {
    double v = number(key);
    if (v != std::floor(v) || std::fabs(v) > 1e6) throw InputError(where, std::string("field \"") + key + "\" must be an integer");
    return static_cast<int>(v);
  };
  CameraIntrinsics k;
  k.fx = number("fx");
  k.fy = number("fy");
  k.cx = number("cx");
  k.cy = number("cy");
  k.width = integer("width");
  k.height = integer("height");
  validateIntrinsics(k, where);
  return k;
}

fs::path findIntrinsicsFile(const fs::path& folder) {
  std::error_code ec;
  fs::path dir = fs::absolute(folder.empty() ? fs::path(".") : folder, ec).lexically_normal();
  if (!dir.empty() && !dir.has_filename()) dir = dir.parent_path();  // "a/b/" -> "a/b"
  while (!dir.empty()) {
    fs::path candidate = dir / "intrinsics.json";
    // Anything under the name counts (a folder, a dangling link, a link loop, a FIFO, a link to
    // /dev/zero): readIntrinsicsFile then says what is wrong with it. Falling back to a preset
    // camera instead would give silently wrong poses.
    if (fs::exists(fs::symlink_status(candidate, ec))) return candidate;
    if (dir == dir.root_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  return {};
}

void writeIntrinsicsFile(const fs::path& file, const CameraIntrinsics& k) {
  validateIntrinsics(k, file.string());
  nlohmann::json j = {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}, {"width", k.width}, {"height", k.height}};
  writeBytesAtomically(file, j.dump(2) + "\n");
}

}  // namespace dtf

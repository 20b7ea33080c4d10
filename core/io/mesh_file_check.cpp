#include "core/io/mesh_file_check.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "core/common/error.h"
#include "core/io/obj_file_check.h"

namespace dtf::detail {

namespace fs = std::filesystem;

namespace {
int plyTypeBytes(const std::string& type) {
  static const std::map<std::string, int> kBytes = {
      {"char", 1},  {"int8", 1},   {"uchar", 1},  {"uint8", 1},  {"short", 2},   {"int16", 2},   {"ushort", 2},
      {"uint16", 2}, {"int", 4},   {"int32", 4},  {"uint", 4},   {"uint32", 4},  {"float", 4},   {"float32", 4},
      {"double", 8}, {"float64", 8}};
  auto it = kBytes.find(type);
  return it == kBytes.end() ? -1 : it->second;
}

struct PlyElement {
  std::string name;
  long long count = 0;
  long long minBytes = 0;  // per item, lists counted with their smallest plausible length
};

// A whole token that is a finite number.
bool isFinite(const std::string& token, double& value) {
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size() && std::isfinite(value);
}

void checkPly(const fs::path& file, uintmax_t fileBytes) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  std::string line, format;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) throw InputError(where, "not a PLY file (no 'ply' magic line)");
  std::vector<PlyElement> elements;
  bool ended = false;
  // Strict on every header line: OpenMesh's header parser loops forever on some malformed ones
  // (found by tests/core/io_corrupt_input_test.cpp: "format binary_little_endian e.0" hangs it).
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream f(line);
    std::vector<std::string> t((std::istream_iterator<std::string>(f)), std::istream_iterator<std::string>());
    const std::string key = t.empty() ? "" : t[0];
    const std::string at = where + ": header line " + std::to_string(lineNo);
    auto expectFields = [&](size_t n) {
      if (t.size() != n) throw InputError(at, "malformed " + key + " line '" + line + "'");
    };
    if (key == "end_header") {
      expectFields(1);
      ended = true;
      break;
    } else if (key == "format") {
      expectFields(3);
      format = t[1];
      if (t[2] != "1.0") throw InputError(at, "unsupported PLY version '" + t[2] + "' (only 1.0)");
    } else if (key == "element") {
      expectFields(3);
      PlyElement e;
      e.name = t[1];
      if (t[2].empty() || t[2].size() > 10 || t[2].find_first_not_of("0123456789") != std::string::npos ||
          std::stoll(t[2]) > 0x7fffffffLL)
        throw InputError(at, "element count '" + t[2] + "' is not a count");
      e.count = std::stoll(t[2]);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) throw InputError(at, "property before any element");
      if (t.size() < 2) throw InputError(at, "malformed property line '" + line + "'");
      std::string type = t[1], itemType, name;
      if (type == "list") {
        expectFields(5);
        type = t[2];
        itemType = t[3];
        name = t[4];
        if (plyTypeBytes(type) < 0 || plyTypeBytes(itemType) < 0) throw InputError(at, "unknown list type in '" + line + "'");
        int minItems = (name == "vertex_indices" || name == "vertex_index") ? 3 : 0;
        elements.back().minBytes += plyTypeBytes(type) + minItems * plyTypeBytes(itemType);
      } else {
        expectFields(3);
        if (plyTypeBytes(type) < 0) throw InputError(at, "unknown property type '" + type + "'");
        elements.back().minBytes += plyTypeBytes(type);
      }
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      throw InputError(at, "unexpected header keyword '" + key + "'");
    }
    if (lineNo > 10000) break;
  }
  if (!ended) throw InputError(where, "PLY header has no end_header (truncated or not a PLY file)");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw InputError(where, "unknown PLY format '" + format + "'");
  const uintmax_t headerBytes = static_cast<uintmax_t>(in.tellg());
  if (format == "ascii") {
    long long needed = 0, lines = 0;
    for (const PlyElement& e : elements) needed += e.count;
    // Every data token must be a finite number: OpenMesh reads "nan" or "inf" in an ASCII PLY as
    // some finite value without a word, which then poisons a fit or a mesh silently.
    long long lineNo = 0;
    while (lines < needed && std::getline(in, line)) {
      ++lineNo;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      ++lines;
      std::istringstream tokens(line);
      double value;
      for (std::string token; tokens >> token;)
        if (!isFinite(token, value))
          throw InputError(where + ": data line " + std::to_string(lineNo), "'" + token + "' is not a finite number");
    }
    if (lines < needed)
      throw InputError(where, "truncated: the header declares " + std::to_string(needed) + " data lines, the file has " +
                                  std::to_string(lines));
    return;
  }
  long double needed = 0;  // long double: a hostile count must not overflow the comparison
  for (const PlyElement& e : elements) needed += static_cast<long double>(e.count) * e.minBytes;
  if (needed > static_cast<long double>(fileBytes - headerBytes))
    throw InputError(where, "truncated: the header declares at least " + std::to_string(static_cast<long long>(needed)) +
                                " bytes of data, the file has " + std::to_string(fileBytes - headerBytes));
}

}  // namespace

void checkMeshFileBeforeReading(const fs::path& file, const std::string& ext) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file.string(), "file not found");
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string(), "not a regular file");
  uintmax_t bytes = fs::file_size(file, ec);
  if (ec) throw InputError(file.string(), "cannot be read: " + ec.message());
  if (bytes == 0) throw InputError(file.string(), "empty file (0 bytes)");
  if (ext == ".ply") checkPly(file, bytes);
  if (ext == ".obj") checkObjBeforeReading(file);
}

void requireFiniteVertices(const std::vector<Eigen::Vector3f>& vertices, const std::filesystem::path& file) {
  for (size_t i = 0; i < vertices.size(); ++i)
    if (!vertices[i].allFinite())
      throw InputError(file.string(), "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
}

}  // namespace dtf::detail

#include "core/io/obj_file_check.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/error.h"

namespace dtf::detail {

namespace fs = std::filesystem;

namespace {

// OpenMesh's trim: " \t\r\n" only, at both ends.
std::string trimmed(const std::string& text) {
  const size_t start = text.find_first_not_of(" \t\r\n"), end = text.find_last_not_of(" \t\r\n");
  return start == std::string::npos ? std::string() : text.substr(start, end - start + 1);
}

// OpenMesh's line model: trim, then skip empty lines, comments, and lines that still start with
// other white space ("\v", "\f"). A skipped line creates nothing, so it must not be counted here
// either (a "\fv 1 2 3" line counted as a vertex would let a corner name a vertex OpenMesh never
// made).
bool openMeshSkipsLine(std::string& line) {
  line = trimmed(line);
  return line.empty() || line[0] == '#' || std::isspace(static_cast<unsigned char>(line[0]));
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream f(line);
  return {std::istream_iterator<std::string>(f), std::istream_iterator<std::string>()};
}

// What OpenMesh makes of a number: `stream >> value` in the classic locale, then stored as float.
// A token that fails there ("1e99" beyond float) makes it drop the whole line, so numbering
// shifts; one beyond float range is undefined behaviour in the conversion.
bool readsAsFloat(const std::string& token, float& value) {
  std::istringstream in(token);
  in.imbue(std::locale::classic());
  in >> value;
  return !in.fail() && (in >> std::ws).eof() && std::isfinite(value);
}

// Colours go through OpenMesh's color_cast to bytes, (uchar)(c * 255 + 0.5): defined only in 0..1.
void requireColour(const std::string& token, const std::string& at, const char* what) {
  float c = 0;
  if (!readsAsFloat(token, c) || c < 0 || c > 1)
    throw InputError(at, std::string(what) + " '" + token + "' is not a number in 0..1");
}

// "mtllib NAME": OpenMesh opens the directory of the OBJ + NAME (the rest of the line, trimmed)
// and uses each material's "Kd" as a face colour through the same byte cast. A device or FIFO
// there ("mtllib ../../dev/zero") would never end, so only a regular file may be named.
void checkMaterialLibrary(const fs::path& objFile, const std::string& line, const std::string& at) {
  const std::string name = trimmed(line.substr(line.find("mtllib") + 6));
  const std::string obj = objFile.string();
  const size_t slash = obj.rfind('/');
  // c_str: OpenMesh opens the name as a C string, so it ends at the first NUL byte.
  const std::string path = (slash == std::string::npos ? std::string("./") : obj.substr(0, slash + 1)) + name.c_str();
  std::error_code ec;
  if (!fs::exists(path, ec)) return;  // OpenMesh warns and reads the mesh without materials
  if (!fs::is_regular_file(path, ec)) throw InputError(at, "material library '" + path + "' is not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::string materialLine;
  for (int lineNo = 1; std::getline(in, materialLine); ++lineNo) {
    const std::vector<std::string> t = tokens(materialLine);
    if (t.empty() || t[0] != "Kd") continue;
    const std::string where = path + ":" + std::to_string(lineNo);
    if (t.size() < 4) throw InputError(where, "diffuse colour 'Kd' needs three numbers");
    for (size_t i = 1; i < 4; ++i) requireColour(t[i], where, "diffuse colour");
  }
}

struct Corner {
  int line;
  long long index[3];  // vertex, texture coordinate, normal: 1-based, 0 = absent
};

const char* kNames[3] = {"vertex", "texture coordinate", "normal"};
const char* kPlurals[3] = {"vertices", "texture coordinates", "normals"};

// Corners are "v", "v/t", "v//n" or "v/t/n", 1-based, negative counting back from the last
// element so far. Negative ones are resolved now; positive ones are returned for the end.
Corner parseCorner(const std::string& corner, int lineNo, const long long counts[3], const std::string& at) {
  Corner c{lineNo, {0, 0, 0}};
  size_t start = 0;
  for (int part = 0; part < 3 && start <= corner.size(); ++part) {
    const size_t slash = corner.find('/', start);
    const std::string index = corner.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    start = slash == std::string::npos ? corner.size() + 1 : slash + 1;
    if (index.empty()) {
      if (part == 0) throw InputError(at, "face corner '" + corner + "' does not start with a vertex index");
      continue;  // "v//n": no texture coordinate
    }
    char* end = nullptr;
    const long long k = std::strtoll(index.c_str(), &end, 10);
    if (end != index.c_str() + index.size())
      throw InputError(at, "face corner '" + corner + (part == 0 ? "' does not start with a vertex index"
                                                                 : "' holds '" + index + "', not a " + kNames[part] + " index"));
    const long long resolved = k < 0 ? counts[part] + k + 1 : k;
    if (k == 0 || resolved < 1) throw InputError(at, "face corner '" + corner + "' names no " + kNames[part]);
    if (k > 0) c.index[part] = k;
  }
  return c;
}

}  // namespace

void checkObjBeforeReading(const fs::path& file) {
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  std::vector<Corner> corners;
  long long counts[3] = {0, 0, 0};  // v, vt, vn lines so far
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (openMeshSkipsLine(line)) continue;
    const std::vector<std::string> t = tokens(line);
    const std::string at = where + ":" + std::to_string(lineNo);
    float x = 0;
    if (t[0] == "v") {
      if (t.size() < 4 || !readsAsFloat(t[1], x) || !readsAsFloat(t[2], x) || !readsAsFloat(t[3], x))
        throw InputError(at, "vertex line needs three finite numbers x y z (in float range)");
      for (size_t i = 4; i < t.size(); ++i) requireColour(t[i], at, "vertex colour");  // "v x y z r g b"
      ++counts[0];
    } else if (t[0] == "vc") {  // OpenMesh's own per-vertex colour line
      if (t.size() < 4) throw InputError(at, "'vc' line needs three numbers r g b");
      for (size_t i = 1; i < 4; ++i) requireColour(t[i], at, "vertex colour");
    } else if (t[0] == "vt" || t[0] == "vn") {
      const size_t needed = t[0] == "vn" ? 4 : 3;
      if (t.size() < needed) throw InputError(at, "'" + t[0] + "' line needs " + std::to_string(needed - 1) + " numbers");
      for (size_t i = 1; i < needed; ++i)
        if (!readsAsFloat(t[i], x)) throw InputError(at, "'" + t[i] + "' is not a finite number (in float range)");
      ++counts[t[0] == "vt" ? 1 : 2];
    } else if (t[0] == "mtllib") {
      checkMaterialLibrary(file, line, at);
    } else if (t[0] == "f") {
      if (t.size() < 4) throw InputError(at, "face with fewer than 3 corners");
      for (size_t i = 1; i < t.size(); ++i) corners.push_back(parseCorner(t[i], lineNo, counts, at));
    }
  }
  for (const Corner& c : corners)
    for (int part = 0; part < 3; ++part)
      if (c.index[part] > counts[part])
        throw InputError(where + ":" + std::to_string(c.line), "face names " + std::string(kNames[part]) + " " +
                                                                  std::to_string(c.index[part]) + " but the file has " +
                                                                  std::to_string(counts[part]) + " " + kPlurals[part]);
}

}  // namespace dtf::detail

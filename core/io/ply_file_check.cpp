#include "core/io/ply_file_check.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/error.h"

namespace dtf::detail {

namespace fs = std::filesystem;

namespace {

// A PLY scalar type: its size in a binary file and the values an ASCII token may hold.
struct PlyType {
  int bytes = 0;
  bool integer = false;
  double lowest = 0, highest = 0;
};

bool plyType(const std::string& name, PlyType& type) {
  static const std::map<std::string, PlyType> kTypes = {
      {"char", {1, true, -128, 127}},
      {"int8", {1, true, -128, 127}},
      {"uchar", {1, true, 0, 255}},
      {"uint8", {1, true, 0, 255}},
      {"short", {2, true, -32768, 32767}},
      {"int16", {2, true, -32768, 32767}},
      {"ushort", {2, true, 0, 65535}},
      {"uint16", {2, true, 0, 65535}},
      {"int", {4, true, -2147483648.0, 2147483647.0}},
      {"int32", {4, true, -2147483648.0, 2147483647.0}},
      {"uint", {4, true, 0, 4294967295.0}},
      {"uint32", {4, true, 0, 4294967295.0}},
      {"float", {4, false, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max()}},
      {"float32", {4, false, -std::numeric_limits<float>::max(), std::numeric_limits<float>::max()}},
      {"double", {8, false, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}},
      {"float64", {8, false, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}}};
  auto it = kTypes.find(name);
  if (it == kTypes.end()) return false;
  type = it->second;
  return true;
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count, value;  // count: lists only
};

struct PlyElement {
  std::string name;
  long long count = 0;
  long long minBytes = 0;  // per item, lists counted with their smallest plausible length
  std::vector<PlyProperty> properties;
};

bool isColour(const std::string& name) { return name == "red" || name == "green" || name == "blue" || name == "alpha"; }

// Empty when the token is a value of the type, else why not. Float colours must lie in 0..1:
// OpenMesh turns them into bytes with an unchecked cast.
std::string badValue(const std::string& token, const PlyType& type, bool colour) {
  if (type.integer) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(token.c_str(), &end, 10);
    if (token.empty() || end != token.c_str() + token.size()) return "is not an integer";
    if (errno == ERANGE || v < type.lowest || v > type.highest) return "is outside the range of its type";
    return {};
  }
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (token.empty() || end != token.c_str() + token.size() || !std::isfinite(v)) return "is not a finite number";
  if (v < type.lowest || v > type.highest) return "is outside the range of its type";
  if (colour && (v < 0 || v > 1)) return "is a colour outside 0..1";
  return {};
}

// The data of an ASCII PLY, token by token (OpenMesh reads it with `stream >> value`, line
// breaks are only white space), each against the property it fills.
void checkAsciiData(std::istream& in, const std::vector<PlyElement>& elements, const std::string& where) {
  long long lineNo = 0;
  std::string line;
  std::istringstream tokens;
  auto next = [&](std::string& token) {
    while (!(tokens >> token)) {
      if (!std::getline(in, line)) return false;
      ++lineNo;
      tokens.clear();
      tokens.str(line);
    }
    return true;
  };
  for (const PlyElement& e : elements)
    for (long long item = 0; item < e.count; ++item)
      for (const PlyProperty& p : e.properties) {
        auto expect = [&](const PlyType& type, bool colour, const std::string& what) {
          std::string token;
          if (!next(token))
            throw InputError(where, "truncated: the data ends in " + e.name + " " + std::to_string(item) + " of " +
                                        std::to_string(e.count) + " (at its " + what + ")");
          const std::string why = badValue(token, type, colour);
          if (!why.empty())
            throw InputError(where + ": data line " + std::to_string(lineNo),
                             "'" + token + "' " + why + " (" + e.name + " " + std::to_string(item) + ", " + what + ")");
          return token;
        };
        if (!p.list) {
          expect(p.value, isColour(p.name), p.name);
          continue;
        }
        const long long n = std::strtoll(expect(p.count, false, p.name + " count").c_str(), nullptr, 10);
        for (long long k = 0; k < n; ++k) expect(p.value, false, p.name);
      }
}

// One binary value of the type, as a double (false at the end of the file).
bool readBinary(std::istream& in, const PlyType& type, bool bigEndian, double& value) {
  unsigned char b[8];
  if (!in.read(reinterpret_cast<char*>(b), type.bytes)) return false;
  if (bigEndian) std::reverse(b, b + type.bytes);  // this reader runs on little-endian x86/ARM
  switch (type.bytes) {
    case 1: value = type.lowest < 0 ? double(static_cast<int8_t>(b[0])) : double(b[0]); return true;
    case 2: {
      uint16_t u;
      std::memcpy(&u, b, 2);
      value = type.lowest < 0 ? double(static_cast<int16_t>(u)) : double(u);
      return true;
    }
    case 4: {
      if (!type.integer) {
        float f;
        std::memcpy(&f, b, 4);
        value = f;
        return true;
      }
      uint32_t u;
      std::memcpy(&u, b, 4);
      value = type.lowest < 0 ? double(static_cast<int32_t>(u)) : double(u);
      return true;
    }
    default: {
      std::memcpy(&value, b, 8);
      return true;
    }
  }
}

// Binary data is only walked when it holds float colours, the one binary value OpenMesh turns
// into a byte without a range check (everything else reads as stored; non-finite coordinates are
// refused after reading).
void checkBinaryColours(std::istream& in, const std::vector<PlyElement>& elements, bool bigEndian, const std::string& where) {
  bool floatColours = false;
  for (const PlyElement& e : elements)
    for (const PlyProperty& p : e.properties) floatColours |= !p.list && !p.value.integer && isColour(p.name);
  if (!floatColours) return;
  double v = 0;
  for (const PlyElement& e : elements)
    for (long long item = 0; item < e.count; ++item)
      for (const PlyProperty& p : e.properties) {
        auto read = [&](const PlyType& type) {
          if (!readBinary(in, type, bigEndian, v))
            throw InputError(where, "truncated: the data ends in " + e.name + " " + std::to_string(item) + " of " +
                                        std::to_string(e.count));
        };
        if (!p.list) {
          read(p.value);
          if (!p.value.integer && isColour(p.name) && !(v >= 0 && v <= 1))
            throw InputError(where, e.name + " " + std::to_string(item) + ": " + p.name + " " + std::to_string(v) +
                                        " is a colour outside 0..1");
          continue;
        }
        read(p.count);
        if (v < 0) throw InputError(where, e.name + " " + std::to_string(item) + ": negative " + p.name + " count");
        const long long n = static_cast<long long>(v);
        for (long long k = 0; k < n; ++k) read(p.value);
      }
}

}  // namespace

void checkPlyBeforeReading(const fs::path& file, uintmax_t fileBytes) {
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
      PlyProperty p;
      if (t[1] == "list") {
        expectFields(5);
        p.list = true;
        p.name = t[4];
        if (!plyType(t[2], p.count) || !plyType(t[3], p.value) || !p.count.integer)
          throw InputError(at, "unknown list type in '" + line + "'");
        const int minItems = (p.name == "vertex_indices" || p.name == "vertex_index") ? 3 : 0;
        elements.back().minBytes += p.count.bytes + minItems * p.value.bytes;
      } else {
        expectFields(3);
        p.name = t[2];
        if (!plyType(t[1], p.value)) throw InputError(at, "unknown property type '" + t[1] + "'");
        elements.back().minBytes += p.value.bytes;
      }
      elements.back().properties.push_back(p);
    } else if (key != "comment" && key != "obj_info" && !key.empty()) {
      throw InputError(at, "unexpected header keyword '" + key + "'");
    }
    if (lineNo > 10000) break;
  }
  if (!ended) throw InputError(where, "PLY header has no end_header (truncated or not a PLY file)");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw InputError(where, "unknown PLY format '" + format + "'");
  if (format == "ascii") return checkAsciiData(in, elements, where);
  const uintmax_t headerBytes = static_cast<uintmax_t>(in.tellg());
  long double needed = 0;  // long double: a hostile count must not overflow the comparison
  for (const PlyElement& e : elements) needed += static_cast<long double>(e.count) * e.minBytes;
  if (needed > static_cast<long double>(fileBytes - headerBytes))
    throw InputError(where, "truncated: the header declares at least " + std::to_string(static_cast<long long>(needed)) +
                                " bytes of data, the file has " + std::to_string(fileBytes - headerBytes));
  checkBinaryColours(in, elements, format == "binary_big_endian", where);
}

}  // namespace dtf::detail

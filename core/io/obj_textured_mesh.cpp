#include "core/io/obj_textured_mesh.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

namespace fs = std::filesystem;

bool TexturedObj::hasTexture() const {
  return std::any_of(materials.begin(), materials.end(), [](const ObjMaterial& m) { return !m.texture.empty(); });
}

namespace {

// The statements of a text file, one per logical line ("\" continuations joined, CR and comments
// dropped), with the 1-based number of the line each starts on.
struct Line {
  int number;
  std::vector<std::string> words;
};

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> out;
  std::string logical;
  int start = 0, number = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    ++number;
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (logical.empty()) start = number;
    if (!line.empty() && line.back() == '\\') {
      line.pop_back();
      logical += line + " ";
      if (pos <= text.size()) continue;
    } else {
      logical += line;
    }
    const size_t hash = logical.find('#');
    if (hash != std::string::npos) logical.resize(hash);
    std::istringstream words(logical);
    Line l{start, {}};
    for (std::string w; words >> w;) l.words.push_back(w);
    if (!l.words.empty()) out.push_back(std::move(l));
    logical.clear();
  }
  return out;
}

std::string where(const fs::path& file, int line) { return file.string() + ":" + std::to_string(line); }

float parseFloat(const std::string& word, const fs::path& file, int line) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0') throw InputError(where(file, line), "'" + word + "' is not a number");
  if (!std::isfinite(v) || std::abs(v) > 3.0e38) throw InputError(where(file, line), "'" + word + "' is not a finite number");
  return static_cast<float>(v);
}

// One corner index ("3", "-1"): 0-based, resolved against the count seen so far. -1 for an empty field.
int parseIndex(const std::string& field, size_t count, const char* what, const fs::path& file, int line) {
  if (field.empty()) return -1;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(field.c_str(), &end, 10);
  if (end == field.c_str() || *end != '\0' || errno == ERANGE)
    throw InputError(where(file, line), std::string("'") + field + "' is not a " + what + " index");
  if (v == 0) throw InputError(where(file, line), std::string(what) + " index 0 (OBJ indices start at 1)");
  const long long resolved = v > 0 ? v - 1 : static_cast<long long>(count) + v;
  if (resolved < 0 || resolved >= static_cast<long long>(count))
    throw InputError(where(file, line), std::string(what) + " index " + field + " out of range (" + std::to_string(count) +
                                            " " + what + "s defined so far)");
  return static_cast<int>(resolved);
}

fs::path mtlPath(std::string name) {
  std::replace(name.begin(), name.end(), '\\', '/');
  return fs::path(name);
}

bool isRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Where a texture named in an .mtl is: as named (relative to the .mtl), else its file name in the
// OBJ's folder or in images/ beside it (ShapeNet). Empty when none of them exists.
fs::path findTexture(const fs::path& named, const fs::path& mtlDir, const fs::path& objDir) {
  const fs::path direct = (named.is_absolute() ? named : mtlDir / named).lexically_normal();
  if (isRegularFile(direct)) return direct;
  const fs::path leaf = named.filename();
  for (const fs::path& candidate : {objDir / leaf, objDir / "images" / leaf, mtlDir / "images" / leaf,
                                    objDir.parent_path() / "images" / leaf})
    if (isRegularFile(candidate)) return candidate.lexically_normal();
  return {};
}

void readMtl(const fs::path& mtlFile, const fs::path& objDir, std::vector<ObjMaterial>& materials,
             std::map<std::string, int>& byName, std::set<std::string>& defined, std::vector<std::string>& warnings) {
  std::string text;
  try {
    text = readWholeFile(mtlFile);
  } catch (const InputError& e) {
    warnings.push_back(std::string(e.what()) + " (material file; the geometry is used without its materials)");
    return;
  }
  ObjMaterial* current = nullptr;
  for (const Line& l : splitLines(text)) {
    const std::string& key = l.words[0];
    if (key == "newmtl") {
      const std::string name = l.words.size() > 1 ? l.words[1] : "";
      defined.insert(name);
      auto it = byName.find(name);
      if (it == byName.end()) {
        byName[name] = static_cast<int>(materials.size());
        materials.push_back({});
        materials.back().name = name;
        current = &materials.back();
      } else {
        current = &materials[it->second];  // a later definition of the same name wins
      }
    } else if (!current) {
      continue;
    } else if (key == "Kd" && l.words.size() >= 4) {
      Eigen::Vector3f kd;
      for (int a = 0; a < 3; ++a) kd[a] = std::clamp(parseFloat(l.words[1 + a], mtlFile, l.number), 0.0f, 1.0f);
      current->diffuse = kd;
    } else if (key == "map_Kd" && l.words.size() >= 2) {
      const fs::path named = mtlPath(l.words.back());
      const fs::path found = findTexture(named, mtlFile.parent_path(), objDir);
      current->texture = cv::Mat();
      if (found.empty()) {
        current->textureFile = (mtlFile.parent_path() / named).lexically_normal();
        warnings.push_back(current->textureFile.string() + ": texture not found (named by " + where(mtlFile, l.number) +
                           "; material '" + current->name + "' uses its diffuse colour)");
        continue;
      }
      current->textureFile = found;
      try {
        cv::Mat image = readImageFile(found, &current->textureFormat);
        if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
          throw InputError(found.string(), "texture is not 8-bit gray, BGR or BGRA");
        current->texture = image;
      } catch (const InputError& e) {
        warnings.push_back(std::string(e.what()) + " (texture of material '" + current->name +
                           "'; its diffuse colour is used)");
      }
    }
  }
}

}  // namespace

TexturedObj readTexturedObj(const fs::path& file) {
  const std::string text = readWholeFile(file);
  TexturedObj out;
  std::map<std::string, int> materialByName;
  std::set<std::string> definedMaterials;
  int currentMaterial = -1;
  size_t normalCount = 0;
  int coloredVertices = 0;
  std::vector<Eigen::Vector3f> colors;
  for (const Line& l : splitLines(text)) {
    const std::string& key = l.words[0];
    const size_t n = l.words.size() - 1;
    if (key == "v") {
      if (n < 3) throw InputError(where(file, l.number), "a vertex needs 3 coordinates");
      Eigen::Vector3f p;
      for (int a = 0; a < 3; ++a) p[a] = parseFloat(l.words[1 + a], file, l.number);
      out.mesh.vertices.push_back(p);
      if (n >= 6) {
        Eigen::Vector3f c;
        for (int a = 0; a < 3; ++a) c[a] = std::clamp(parseFloat(l.words[4 + a], file, l.number), 0.0f, 1.0f);
        colors.push_back(c);
        ++coloredVertices;
      } else {
        colors.push_back(Eigen::Vector3f::Constant(1));
      }
    } else if (key == "vt") {
      if (n < 1) throw InputError(where(file, l.number), "a texture coordinate needs at least u");
      const float u = parseFloat(l.words[1], file, l.number);
      const float v = n >= 2 ? parseFloat(l.words[2], file, l.number) : 0.0f;
      out.texcoords.emplace_back(u, v);
    } else if (key == "vn") {
      if (n < 3) throw InputError(where(file, l.number), "a normal needs 3 coordinates");
      for (int a = 0; a < 3; ++a) parseFloat(l.words[1 + a], file, l.number);
      ++normalCount;
    } else if (key == "f") {
      if (n < 3) throw InputError(where(file, l.number), "a face needs at least 3 corners");
      std::vector<int> pos(n), uv(n);
      for (size_t k = 0; k < n; ++k) {
        const std::string& corner = l.words[1 + k];
        const size_t s1 = corner.find('/');
        const std::string fv = corner.substr(0, s1);
        std::string ft, fn;
        if (s1 != std::string::npos) {
          const size_t s2 = corner.find('/', s1 + 1);
          ft = corner.substr(s1 + 1, s2 == std::string::npos ? std::string::npos : s2 - s1 - 1);
          if (s2 != std::string::npos) fn = corner.substr(s2 + 1);
        }
        if (fv.empty()) throw InputError(where(file, l.number), "face corner '" + corner + "' has no vertex index");
        pos[k] = parseIndex(fv, out.mesh.vertices.size(), "vertex", file, l.number);
        uv[k] = parseIndex(ft, out.texcoords.size(), "texture coordinate", file, l.number);
        parseIndex(fn, normalCount, "normal", file, l.number);
      }
      const bool allUv = std::all_of(uv.begin(), uv.end(), [](int i) { return i >= 0; });
      for (size_t k = 1; k + 1 < n; ++k) {
        out.mesh.triangles.emplace_back(pos[0], pos[k], pos[k + 1]);
        out.triangleTexcoords.push_back(allUv ? Eigen::Vector3i(uv[0], uv[k], uv[k + 1]) : Eigen::Vector3i(-1, -1, -1));
        out.triangleMaterials.push_back(currentMaterial);
      }
    } else if (key == "mtllib") {
      for (size_t k = 1; k <= n; ++k)
        readMtl((file.parent_path() / mtlPath(l.words[k])).lexically_normal(), file.parent_path(), out.materials, materialByName, definedMaterials,
                out.warnings);
    } else if (key == "usemtl") {
      const std::string name = n >= 1 ? l.words[1] : "";
      auto it = materialByName.find(name);
      if (it != materialByName.end()) {
        currentMaterial = it->second;
      } else {
        // A material of a later mtllib line, or none at all: remembered by name, resolved at the end.
        materialByName[name] = static_cast<int>(out.materials.size());
        out.materials.push_back({});
        out.materials.back().name = name;
        currentMaterial = materialByName[name];
      }
    }
    // o, g, s, l, p, cstype, ...: nothing the instance needs.
  }
  if (out.mesh.triangles.empty())
    throw InputError(file.string(), "no faces (" + std::to_string(out.mesh.vertices.size()) +
                                        " vertices, no 'f' line): not a surface mesh");
  if (coloredVertices == static_cast<int>(out.mesh.vertices.size())) out.mesh.colors = std::move(colors);
  for (const ObjMaterial& m : out.materials)
    if (!definedMaterials.count(m.name))
      out.warnings.push_back(file.string() + ": material '" + m.name + "' is used but defined in no material file");
  return out;
}

}  // namespace dtf

#include "core/nocs/nocs_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/data/mesh_sdf_sampling.h"
#include "core/data/random.h"
#include "core/geometry/mesh_orientation.h"
#include "core/geometry/vertex_normals.h"
#include "core/io/mesh_file.h"
#include "core/io/obj_textured_mesh.h"

namespace dtf {

namespace fs = std::filesystem;

namespace {

// The ShapeNet synsets of the six NOCS categories, in NOCS id order.
const std::array<std::string, kNumCategories>& synsets() {
  static const std::array<std::string, kNumCategories> s = {"02876657", "02880940", "02942699",
                                                            "02946921", "03642806", "03797390"};
  return s;
}

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The 3 positive finite numbers of a REAL <name>.txt. Throws InputError naming it otherwise.
Eigen::Vector3d readSizeFile(const fs::path& file) {
  std::istringstream in(readWholeFile(file));
  std::vector<double> values;
  for (std::string word; in >> word;) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || word.empty())
      throw InputError(file.string(), "'" + word + "' is not a number (expected the 3 box extents in metres)");
    values.push_back(v);
  }
  if (values.size() != 3)
    throw InputError(file.string(), std::to_string(values.size()) + " numbers, expected the 3 box extents in metres");
  for (double v : values)
    if (!(std::isfinite(v) && v > 0)) throw InputError(file.string(), "box extents must be positive numbers");
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

std::optional<Eigen::Vector3d> readSizeFileIfValid(const fs::path& file) {
  try {
    return readSizeFile(file);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

fs::path sizeFileOf(const fs::path& objFile) {
  fs::path txt = objFile;
  txt.replace_extension(".txt");
  return txt;
}

// FNV-1a: a hash of the name that is the same on every platform (std::hash is not).
uint64_t nameHash(const std::string& name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}


void boxOf(const TriangleMesh& mesh, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v.cast<double>());
    hi = hi.cwiseMax(v.cast<double>());
  }
}

// p -> R p in double, for every vertex; a reflection (det < 0) also reverses the triangles' order
// so that they stay counter-clockwise seen from outside.
void transform(TriangleMesh& mesh, const Eigen::Matrix3d& R) {
  for (auto& v : mesh.vertices) v = (R * v.cast<double>()).cast<float>();
  if (R.determinant() < 0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

// Centres the mesh on its tight box and divides it by `scale`. Returns the box extents before the
// division. Throws InputError naming the file when the box is flat in every direction.
Eigen::Vector3d centreAndScale(TriangleMesh& mesh, double scale, const fs::path& file) {
  Eigen::Vector3d lo, hi;
  boxOf(mesh, lo, hi);
  const Eigen::Vector3d centre = 0.5 * (lo + hi), extents = hi - lo;
  if (!(extents.norm() > 0)) throw InputError(file.string(), "the mesh has no extent (every vertex at one point)");
  if (!(scale > 0)) scale = extents.norm();
  for (auto& v : mesh.vertices) v = ((v.cast<double>() - centre) / scale).cast<float>();
  return extents;
}

// The canonical mesh's normals, box and samples; fills the common fields of the result.
void finish(PreparedInstance& out, const MeshInstanceOptions& options, const fs::path& file) {
  Eigen::Vector3d lo, hi;
  boxOf(out.canonicalMesh, lo, hi);
  out.canonicalExtents = hi - lo;
  // The instance's mesh, like every TriangleMesh, counter-clockwise from outside.
  orientFacetsOutward(out.canonicalMesh);
  out.canonicalMesh.normals = computeVertexNormals(out.canonicalMesh);
  try {
    out.samples = sampleMeshSdf(out.canonicalMesh, options.samples, hashSeeds(options.seed, nameHash(out.name)),
                                options.threads);
  } catch (const std::invalid_argument&) {
    throw InputError(file.string(), "the mesh has no area (every triangle degenerate)");
  }
  out.metricScale = out.metricSize.norm();
}

Eigen::Vector3d axisVector(MeshAxis axis) {
  switch (axis) {
    case MeshAxis::PlusX: return Eigen::Vector3d::UnitX();
    case MeshAxis::MinusX: return -Eigen::Vector3d::UnitX();
    case MeshAxis::PlusY: return Eigen::Vector3d::UnitY();
    case MeshAxis::MinusY: return -Eigen::Vector3d::UnitY();
    case MeshAxis::PlusZ: return Eigen::Vector3d::UnitZ();
    case MeshAxis::MinusZ: return -Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::UnitY();
}

// The project's front direction of a category (docs/SHAPES.md): where a scan's `front` goes.
Eigen::Vector3d categoryFront(Category c) {
  return c == Category::Mug ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
}

// The model's mesh as read (compacted) under its name and category, with the reader's warnings;
// the canonical frame is the caller's to make.
// A .ply (the coloured scans of `dtf prepare scans`, assets/real_scans) is read as a plain mesh.
PreparedInstance readModelMesh(const std::string& name, Category category, const fs::path& objFile) {
  PreparedInstance out;
  out.name = name;
  out.category = category;
  std::string extension = objFile.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".ply") {
    out.canonicalMesh = compactMesh(readTriangleMesh(objFile));
    return out;
  }
  TexturedObj obj = readTexturedObj(objFile);
  out.warnings = std::move(obj.warnings);
  out.canonicalMesh = compactMesh(obj.mesh);
  return out;
}

}  // namespace

TriangleMesh compactMesh(const TriangleMesh& in) {
  std::vector<int> remap(in.vertices.size(), -1);
  TriangleMesh out;
  const bool colored = in.colors.size() == in.vertices.size();
  for (const auto& t : in.triangles)
    for (int c = 0; c < 3; ++c) remap[t[c]] = 0;
  for (size_t i = 0; i < in.vertices.size(); ++i) {
    if (remap[i] < 0) continue;
    remap[i] = static_cast<int>(out.vertices.size());
    out.vertices.push_back(in.vertices[i]);
    if (colored) out.colors.push_back(in.colors[i]);
  }
  out.triangles.reserve(in.triangles.size());
  for (const auto& t : in.triangles) out.triangles.emplace_back(remap[t[0]], remap[t[1]], remap[t[2]]);
  return out;
}

std::optional<Category> categoryFromShapeNetSynset(const std::string& synset) {
  for (int i = 0; i < kNumCategories; ++i)
    if (synsets()[i] == synset) return kCategories[i];
  return std::nullopt;
}

const std::string& shapeNetSynset(Category category) {
  const int i = categoryIndex(category);
  if (i < 0) throw std::invalid_argument("shapeNetSynset: no ShapeNet synset for the distractor category");
  return synsets()[i];
}

std::vector<NocsModelRef> listNocsModels(const fs::path& root, const NocsSplit& split) {
  const fs::path folder = root / split.modelFolder;
  if (!isDirectory(folder)) throw InputError(folder.string(), "model folder not found (split " + split.name + ")");
  std::vector<NocsModelRef> out;
  std::error_code ec;
  if (split.source == NocsSource::Camera) {
    for (const auto& synsetEntry : fs::directory_iterator(folder, ec)) {
      if (!isDirectory(synsetEntry.path())) continue;
      const auto category = categoryFromShapeNetSynset(synsetEntry.path().filename().string());
      if (!category) continue;
      for (const auto& modelEntry : fs::directory_iterator(synsetEntry.path(), ec)) {
        if (!isDirectory(modelEntry.path())) continue;
        NocsModelRef m;
        m.name = modelEntry.path().filename().string();
        m.category = *category;
        m.source = NocsSource::Camera;
        m.objFile = modelEntry.path() / "model.obj";
        out.push_back(std::move(m));
      }
    }
  } else {
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      const fs::path& p = entry.path();
      if (p.extension() != ".obj") continue;
      const std::string stem = p.stem().string();
      const auto category = categoryFromName(stem.substr(0, stem.find('_')));
      if (!category || *category == Category::Distractor) continue;
      NocsModelRef m;
      m.name = stem;
      m.category = *category;
      m.source = NocsSource::Real;
      m.objFile = p;
      m.metricSize = readSizeFileIfValid(sizeFileOf(p));
      out.push_back(std::move(m));
    }
  }
  if (ec) throw InputError(folder.string(), "cannot list the model folder: " + ec.message());
  std::sort(out.begin(), out.end(), [](const NocsModelRef& a, const NocsModelRef& b) {
    return a.name != b.name ? a.name < b.name : a.objFile < b.objFile;
  });
  return out;
}

Eigen::Matrix3d categoryTurn(Category category) {
  // NOCS's CAMERA models are ShapeNetCore's (up +y, front -z, as ShapeNet documents its aligned
  // models) with z flipped, so their front is +z, which is where the project's laptop screen and
  // camera lens face; NOCS mugs have the handle on +x (the literature's mug re-centring shifts
  // along x for that reason), as ours do; bottle, bowl and can are symmetric about y. Every entry
  // is the identity; the table stays so that a measured disagreement is one line here.
  switch (category) {
    case Category::Bottle:
    case Category::Bowl:
    case Category::Camera:
    case Category::Can:
    case Category::Laptop:
    case Category::Mug:
    case Category::Distractor:
      return Eigen::Matrix3d::Identity();
  }
  return Eigen::Matrix3d::Identity();
}

PreparedInstance prepareMeshInstance(const NocsModelRef& model, const MeshInstanceOptions& options) {
  PreparedInstance out = readModelMesh(model.name, model.category, model.objFile);
  if (model.source == NocsSource::Camera) {
    Eigen::Matrix3d flipZ = Eigen::Matrix3d::Identity();
    flipZ(2, 2) = -1;
    transform(out.canonicalMesh, categoryTurn(model.category) * flipZ);
    centreAndScale(out.canonicalMesh, 0, model.objFile);
    Eigen::Vector3d lo, hi;
    boxOf(out.canonicalMesh, lo, hi);
    out.metricSize = hi - lo;  // no metric scale in a CAMERA model: the caller fills it from the frames
  } else {
    transform(out.canonicalMesh, categoryTurn(model.category));
    const fs::path txt = sizeFileOf(model.objFile);
    std::optional<Eigen::Vector3d> size = model.metricSize;
    std::error_code ec;
    if (!size && fs::exists(txt, ec)) size = readSizeFile(txt);
    Eigen::Vector3d lo, hi;
    boxOf(out.canonicalMesh, lo, hi);
    const Eigen::Vector3d own = hi - lo;
    if (!size) {
      out.warnings.push_back(txt.string() + ": missing; the mesh's own box (" + std::to_string(own.x()) + " x " +
                             std::to_string(own.y()) + " x " + std::to_string(own.z()) +
                             " m) is taken as its metric size");
      size = own;
    } else if (std::abs(own.norm() - size->norm()) > 0.05 * size->norm()) {
      out.warnings.push_back(txt.string() + ": box diagonal " + std::to_string(size->norm()) +
                             " m, the mesh's own is " + std::to_string(own.norm()) +
                             " m; the mesh is scaled by the file's, as NOCS does");
    }
    out.metricSize = *size;
    centreAndScale(out.canonicalMesh, size->norm(), model.objFile);
  }
  finish(out, options, model.objFile);
  return out;
}

std::optional<MeshAxis> meshAxisFromName(const std::string& name) {
  static const std::array<std::pair<const char*, MeshAxis>, 9> names = {{{"+x", MeshAxis::PlusX},
                                                                           {"x", MeshAxis::PlusX},
                                                                           {"-x", MeshAxis::MinusX},
                                                                           {"+y", MeshAxis::PlusY},
                                                                           {"y", MeshAxis::PlusY},
                                                                           {"-y", MeshAxis::MinusY},
                                                                           {"+z", MeshAxis::PlusZ},
                                                                           {"z", MeshAxis::PlusZ},
                                                                           {"-z", MeshAxis::MinusZ}}};
  for (const auto& [n, axis] : names)
    if (name == n) return axis;
  return std::nullopt;
}

const std::string& meshAxisName(MeshAxis axis) {
  static const std::array<std::string, 6> names = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return names.at(static_cast<size_t>(axis));
}

Eigen::Matrix3d scanRotation(const ScannedModelRef& model) {
  const Eigen::Vector3d up = axisVector(model.up);
  Eigen::Matrix3d R;
  if (model.front) {
    const Eigen::Vector3d front = axisVector(*model.front);
    if (std::abs(front.dot(up)) > 0.5)
      throw InputError(model.name, "front axis " + meshAxisName(*model.front) + " is parallel to the up axis " +
                                       meshAxisName(model.up));
    Eigen::Matrix3d file, canonical;
    file << up, front, up.cross(front);
    const Eigen::Vector3d target = categoryFront(model.category);
    canonical << Eigen::Vector3d::UnitY(), target, Eigen::Vector3d::UnitY().cross(target);
    R = canonical * file.transpose();
  } else if (up.dot(Eigen::Vector3d::UnitY()) < -0.5) {
    R = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  } else {
    // The smallest turn that takes up to +y (the identity when it already is).
    R = Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  return R.array().round().matrix();  // axis to axis: exact 0 / +-1 entries
}

PreparedInstance prepareScannedMeshInstance(const ScannedModelRef& model, const MeshInstanceOptions& options) {
  if (!(model.unitsPerMetre > 0) || !std::isfinite(model.unitsPerMetre))
    throw InputError(model.name, "units per metre must be a positive number");
  const Eigen::Matrix3d R = scanRotation(model);

  PreparedInstance out = readModelMesh(model.name, model.category, model.objFile);
  transform(out.canonicalMesh, R / model.unitsPerMetre);
  const Eigen::Vector3d metric = centreAndScale(out.canonicalMesh, 0, model.objFile);
  out.metricSize = metric;
  finish(out, options, model.objFile);
  return out;
}

}  // namespace dtf

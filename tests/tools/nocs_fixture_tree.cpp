// `dtf_nocs_fixture_tree ROOT FRAMES`: a small tree in the published NOCS layout for the tests of
// `dtf prepare nocs` (tests/cli_prepare.cmake), made from the shipped demo data so that every
// object's ground truth is known:
//   ROOT/camera/{train,val}/NNNNN/NNNN_*, ROOT/camera_full_depths/{train,val}/NNNNN/NNNN_composed.png
//   ROOT/real/{train,test}/scene_S/NNNN_*                    (tests/common/nocs_fixture.h)
//   ROOT/obj_models/{train,val}/<synset>/<model_id>/model.obj (+ model.mtl and a PNG named .jpg)
//   ROOT/obj_models/{real_train,real_test}/<name>.obj, <name>.txt (metres)
//   ROOT/gts.json   the demo frames' true poses of camera val and real test in the format of
//                   scripts/nocs_gts_to_json.py (core/nocs/published_gt.h)
// FRAMES frames per split, the four demo frames over and over, 10 to a CAMERA folder and 25 to a
// REAL scene as in the downloads. Each split has its own models (the demo instance's name with
// the split appended), so that train and test instances are disjoint as they are in NOCS.
#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/io/nocs_frame_reader.h"
#include "core/data/instance_set.h"
#include "core/io/mesh_file.h"
#include "core/io/meta_file.h"
#include "core/nocs/nocs_models.h"
#include "tests/common/nocs_fixture.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {

std::string padded(int value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%0*d", digits, value);
  return text;
}

// Renames every model of the frame's meta.txt to "<model>_<suffix>".
void renameModels(const fs::path& metaFile, const std::string& suffix) {
  std::vector<MetaEntry> meta = readMetaFile(metaFile);
  for (MetaEntry& e : meta) e.model += "_" + suffix;
  writeMetaFile(metaFile, meta);
}

// Writes `mesh` (vertices already in the file's frame) as an OBJ with a material whose texture is
// a PNG under a .jpg name, as some ShapeNet textures are.
void writeObj(const fs::path& file, const TriangleMesh& mesh, bool withMaterial) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  if (withMaterial) out << "mtllib " << file.stem().string() << ".mtl\nusemtl skin\n";
  out.precision(9);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  if (withMaterial) {
    std::ofstream mtl(file.parent_path() / (file.stem().string() + ".mtl"));
    mtl << "newmtl skin\nKd 0.8 0.8 0.8\nmap_Kd texture.jpg\n";
    fs::copy_file(fs::path(DTF_SOURCE_DIR) / "assets/demo/clean/0000_color.png", file.parent_path() / "texture.jpg",
                  fs::copy_options::overwrite_existing);
  }
}

void writeModels(const fs::path& root, const std::string& suffix, bool camera) {
  const fs::path demo = fs::path(DTF_SOURCE_DIR) / "assets/demo";
  for (const InstanceRecord& r : readInstanceIndex(demo)) {
    TriangleMesh mesh = readTriangleMesh(r.meshFile);
    mesh.normals.clear();
    mesh.colors.clear();
    // The inverse of what prepareMeshInstance does to each source's file.
    const Eigen::Matrix3d unturn = categoryTurn(r.category).transpose();
    const std::string name = r.name + "_" + suffix;
    if (camera) {
      for (auto& v : mesh.vertices) {
        Eigen::Vector3d p = unturn * v.cast<double>();
        p.z() = -p.z();
        v = p.cast<float>();
      }
      writeObj(root / "obj_models" / suffix / shapeNetSynset(r.category) / name / "model.obj", mesh, true);
    } else {
      for (auto& v : mesh.vertices) v = (unturn * v.cast<double>() * r.metricScale).cast<float>();
      const fs::path dir = root / "obj_models" / ("real_" + suffix);
      writeObj(dir / (name + ".obj"), mesh, false);
      std::ofstream txt(dir / (name + ".txt"));
      txt.precision(9);
      txt << r.metricSize.x() << " " << r.metricSize.y() << " " << r.metricSize.z() << "\n";
    }
  }
}

// The published ground-truth objects of a demo frame: its gt.json poses as NOCS's gt_RTs
// (canonical, diagonal 1 -> camera), gt_scales and the mask box of each instance.
nlohmann::json publishedObjects(const std::string& sourcePrefix) {
  const RgbdFrame f = readNocsFrame(sourcePrefix);
  nlohmann::json objects = nlohmann::json::array();
  for (const GtObject& g : *f.gt) {
    int y1 = f.mask.rows, x1 = f.mask.cols, y2 = 0, x2 = 0;
    for (int v = 0; v < f.mask.rows; ++v)
      for (int u = 0; u < f.mask.cols; ++u)
        if (f.mask.at<uint8_t>(v, u) == g.instanceId) {
          y1 = std::min(y1, v), x1 = std::min(x1, u), y2 = std::max(y2, v + 1), x2 = std::max(x2, u + 1);
        }
    if (y2 == 0) continue;
    const double s = g.pose.scale();
    nlohmann::json sRT = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        sRT.push_back(r == 3 ? (c == 3 ? 1.0 : 0.0) : c == 3 ? g.pose.t[r] : s * g.pose.R(r, c));
    const Eigen::Vector3d scales = g.pose.size / s;
    objects.push_back({{"class_id", static_cast<int>(g.category)},
                       {"bbox", {y1, x1, y2, x2}},
                       {"sRT", sRT},
                       {"scales", {scales.x(), scales.y(), scales.z()}},
                       {"handle_visible", g.handleVisible}});
  }
  return objects;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: dtf_nocs_fixture_tree ROOT FRAMES_PER_SPLIT\n";
    return 2;
  }
  try {
    const fs::path root = argv[1];
    const int frames = std::stoi(argv[2]);
    const auto sources = test::demoFramePrefixes();
    nlohmann::json published = nlohmann::json::object();
    for (const std::string split : {"train", "val"}) {
      writeModels(root, split, true);
      for (int k = 0; k < frames; ++k) {
        const NocsFrameRef ref = test::writeCameraStyleFrame(sources[k % sources.size()], root, split,
                                                             padded(k / 10, 5), padded(k % 10, 4));
        renameModels(ref.prefix.string() + "_meta.txt", split);
        if (split == std::string("val")) published[ref.id] = publishedObjects(sources[k % sources.size()]);
      }
    }
    for (const std::string split : {"train", "test"}) {
      writeModels(root, split, false);
      for (int k = 0; k < frames; ++k) {
        const NocsFrameRef ref = test::writeRealStyleFrame(sources[k % sources.size()], root, split,
                                                           "scene_" + std::to_string(k / 25 + 1), padded(k % 25, 4));
        renameModels(ref.prefix.string() + "_meta.txt", split);
        if (split == std::string("test")) published[ref.id] = publishedObjects(sources[k % sources.size()]);
      }
    }
    const nlohmann::json gts = {{"format", "dtf-nocs-gts"}, {"version", 1}, {"frames", published}};
    writeBytesAtomically(root / "gts.json", gts.dump(1) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "dtf_nocs_fixture_tree: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

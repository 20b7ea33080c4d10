#include "app/viewer/export_actions.h"

#include <algorithm>
#include <cctype>

#include "core/common/error.h"
#include "core/io/gltf_export.h"
#include "core/io/mesh_file.h"

namespace dtf::viewer {
namespace {

struct ExportItem {
  std::string name;
  const TriangleMesh* mesh = nullptr;
  ObjectPose pose;
  Eigen::Vector3f boxColor;
};

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Detections when there are any, else the ground-truth objects that have meshes.
std::vector<ExportItem> sceneItems(const ViewerState& state, bool all) {
  std::vector<ExportItem> items;
  if (!state.predictions.empty()) {
    for (size_t k = 0; k < state.predictions.size(); ++k) {
      if (!all && static_cast<int>(k) != state.selectedPrediction) continue;
      const PredictedObject& p = state.predictions[k];
      items.push_back({"object_" + std::to_string(k) + "_" + categoryName(p.category), &p.mesh, p.pose, {0.95f, 0.2f, 0.2f}});
    }
  } else if (state.scene) {
    for (size_t k = 0; k < state.scene->groundTruth.size(); ++k) {
      if (!all && static_cast<int>(k) != state.selected) continue;
      const SceneObject& o = state.scene->groundTruth[k];
      items.push_back({"truth_" + std::to_string(k) + "_" + categoryName(o.category), &o.mesh, o.pose, {0.2f, 0.9f, 0.3f}});
    }
  }
  return items;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Matrix4d& m) {
  TriangleMesh out = mesh;
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  for (auto& v : out.vertices) v = (r * v.cast<double>() + m.topRightCorner<3, 1>()).cast<float>();
  for (auto& n : out.normals) n = (r * n.cast<double>()).normalized().cast<float>();
  return out;
}

void append(TriangleMesh& into, const TriangleMesh& mesh) {
  const int base = static_cast<int>(into.vertices.size());
  const bool normals = into.vertices.empty() ? !mesh.normals.empty() : (!into.normals.empty() && !mesh.normals.empty());
  const bool colors = into.vertices.empty() ? !mesh.colors.empty() : (!into.colors.empty() && !mesh.colors.empty());
  into.vertices.insert(into.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
  if (normals) into.normals.insert(into.normals.end(), mesh.normals.begin(), mesh.normals.end()); else into.normals.clear();
  if (colors) into.colors.insert(into.colors.end(), mesh.colors.begin(), mesh.colors.end()); else into.colors.clear();
  for (const auto& t : mesh.triangles) into.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

}  // namespace

std::string exportObjects(const ViewerState& state, const ExportRequest& r) {
  const std::string ext = lowerExtension(r.path);
  const bool gltf = ext == ".glb" || ext == ".gltf";
  if (!gltf && ext != ".ply" && ext != ".obj")
    throw InputError(r.path, "unknown export format '" + ext + "' (use .glb, .gltf, .ply or .obj)");
  GltfScene scene;
  scene.frame = r.cameraFrame && state.viewMode == ViewMode::Scene ? GltfFrame::OpenCvCamera : GltfFrame::ObjectCanonical;
  TriangleMesh merged;
  int count = 0;
  if (state.viewMode == ViewMode::Shape) {
    const LiveShape& shape = state.shapeSource == ShapeSource::Editor ? state.editor.shape : state.interpolation.shape;
    if (shape.mesh().empty()) throw InputError(r.path, "the shape view shows no mesh to export");
    scene.nodes.push_back({"shape_" + categoryName(shape.code().category), Eigen::Matrix4d::Identity(), shape.mesh()});
    merged = shape.mesh();
    count = 1;
  } else {
    const std::vector<ExportItem> items = sceneItems(state, r.allObjects);
    if (items.empty())
      throw InputError(r.path, r.allObjects ? "the frame has no objects to export" : "no object selected (click a row of the Objects table)");
    double x = 0;  // canonical export of several objects: side by side along x, 1.2 apart
    for (const ExportItem& item : items) {
      if (item.mesh->empty()) continue;
      Eigen::Matrix4d placement = Eigen::Matrix4d::Identity();
      if (scene.frame == GltfFrame::OpenCvCamera) {
        placement = similarityTransform(item.pose);
      } else {
        placement(0, 3) = x;
        x += 1.2;
      }
      scene.nodes.push_back({item.name, placement, *item.mesh});
      append(merged, transformed(*item.mesh, placement));
      ++count;
      if (r.boxes && gltf) {
        // The box in the mesh's own (diagonal-1) frame, so one placement serves both.
        scene.nodes.push_back({item.name + "_box", placement, boxEdgeLines(item.pose.size / item.pose.scale(), item.boxColor)});
      }
    }
    if (count == 0) throw InputError(r.path, "the chosen objects have no meshes (Detect makes them)");
    if (r.pointCloud && gltf && scene.frame == GltfFrame::OpenCvCamera && state.scene)
      scene.nodes.push_back({"points", Eigen::Matrix4d::Identity(), state.scene->cloud});
  }
  if (gltf)
    exportGltf(r.path, scene);
  else
    writeTriangleMesh(r.path, merged);
  return "wrote " + std::to_string(count) + " object(s) to " + r.path;
}

}  // namespace dtf::viewer

#include "render/scene_renderer.h"

#include <cmath>
#include <limits>

#include "core/data/scene_shading.h"
#include "core/data/scene_shadows.h"
#include "core/data/scene_table.h"

namespace dtf::render {
namespace {

Eigen::Matrix4f toCamera(const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double scale) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = scale * R;
  m.topRightCorner<3, 1>() = t;
  return m.cast<float>();
}

std::vector<Eigen::Vector3f> shadeStatic(const TriangleMesh& mesh, const std::vector<Eigen::Vector3f>& albedo,
                                         const SceneLight& light, const Eigen::Vector3d& eye, float specular,
                                         const std::vector<float>* lit = nullptr) {
  std::vector<Eigen::Vector3f> c(mesh.vertices.size());
  ShadingMaterial material;
  material.specular = specular;
  for (size_t i = 0; i < c.size(); ++i)
    c[i] = lit ? shadePoint(albedo[i], mesh.vertices[i].cast<double>(), mesh.normals[i].cast<double>(), light, eye,
                            material, (*lit)[i])
               : shadePoint(albedo[i], mesh.vertices[i].cast<double>(), mesh.normals[i].cast<double>(), light, eye, specular);
  return c;
}

}  // namespace

SceneRenderer::SceneRenderer(const SceneCatalog& catalog, const CameraIntrinsics& intrinsics)
    : catalog_(catalog), renderer_(intrinsics.width, intrinsics.height) {
  instanceMeshes_.resize(catalog.instances.size());
  distractorMeshes_.resize(catalog.distractors.size());
  // 1.5 cm cells: fine enough for the grain and the soft shadows.
  tableMesh_ = makeTableMesh(layout_.tableHalfSizeM, 120);
  floorMesh_ = makeFloorMesh(layout_.tableHeightM);
  table_.update(tableMesh_);
  floor_.update(floorMesh_);
  renderer_.setBackground(Eigen::Vector3f(0.18f, 0.18f, 0.2f));
}

SceneRenderer::~SceneRenderer() = default;

GpuMesh& SceneRenderer::gpuMesh(const SceneObject& object) {
  auto& slot = object.distractor ? distractorMeshes_.at(object.modelIndex) : instanceMeshes_.at(object.modelIndex);
  if (!slot) {
    const SceneModel& m = sceneModel(catalog_, object);
    slot = std::make_unique<GpuMesh>();
    slot->update(m.mesh, GpuMesh::kPositions | GpuMesh::kNormals | GpuMesh::kTriangles);
    if (!object.distractor) {
      // The NOCS map value: canonical coordinate + 0.5 (0..1), read back and re-centred.
      std::vector<Eigen::Vector3f> nocs(m.mesh.vertices.size());
      for (size_t i = 0; i < nocs.size(); ++i) nocs[i] = m.mesh.vertices[i] + Eigen::Vector3f::Constant(0.5f);
      slot->setAttributes(std::move(nocs));
    }
  }
  return *slot;
}

void SceneRenderer::setLayout(const SceneLayout& layout) {
  if (layout.tableHalfSizeM != layout_.tableHalfSizeM || layout.tableHeightM != layout_.tableHeightM) {
    tableMesh_ = makeTableMesh(layout.tableHalfSizeM, 120);
    floorMesh_ = makeFloorMesh(layout.tableHeightM);
    table_.update(tableMesh_);
    floor_.update(floorMesh_);
  }
  layout_ = layout;
  objectAlbedo_.clear();
  for (const auto& o : layout_.objects) objectAlbedo_.push_back(objectAlbedo(sceneModel(catalog_, o), o.appearance));
  tableAlbedo_ = tableAlbedo(tableMesh_, layout_, catalog_);
  floorAlbedo_ = floorAlbedo(floorMesh_, layout_);
  for (size_t i = 0; i < tableAlbedo_.size() && layout_.room.enabled; ++i)
    if (tableMesh_.vertices[i].y() > -1e-6f)  // the top, not the skirt
      tableAlbedo_[i] = tableAlbedo_[i].cwiseProduct(roomTableTopFactor(layout_.room, tableMesh_.vertices[i]));
  room_ = roomSurfaces(layout_.room);
  roomMeshes_.clear();
  for (const auto& surface : room_) roomMeshes_.push_back(std::make_unique<GpuMesh>(surface.mesh));
  // The main light's cast shadows do not depend on the view: traced once per layout.
  // The top's grid spacing: its first two vertices are neighbours (makeTableMesh).
  const float spacing = tableMesh_.vertices.size() > 1 ? (tableMesh_.vertices[1] - tableMesh_.vertices[0]).norm() : 0.0f;
  SceneShadowMaps shadows = castSceneShadows(catalog_, layout_, tableMesh_, spacing);
  objectLit_ = std::move(shadows.objects);
  tableLit_ = std::move(shadows.table);
}

SceneFrameImages SceneRenderer::render(const SceneView& view) {
  renderer_.setCamera(view.intrinsics, 0.05f, 20.0f);
  renderer_.clear();
  const Eigen::Vector3d eye = view.cameraCentreWorld();
  const MeshStyle unlit{false, std::nullopt};
  const Eigen::Matrix4f worldToCamera = toCamera(view.worldToCameraR, view.worldToCameraT, 1.0);

  TriangleMesh colors;
  colors.colors = shadeStatic(tableMesh_, tableAlbedo_, layout_.light, eye,
                              layout_.room.enabled ? layout_.room.tableSpecular : 0.08f, tableLit_.empty() ? nullptr : &tableLit_);
  table_.update(colors, GpuMesh::kColors);
  renderer_.drawMesh(table_, worldToCamera, 0, unlit);
  if (!layout_.room.enabled) {  // a room brings its own floor
    colors.colors = shadeStatic(floorMesh_, floorAlbedo_, layout_.light, eye, 0.0f);
    floor_.update(colors, GpuMesh::kColors);
    renderer_.drawMesh(floor_, worldToCamera, 0, unlit);
  }
  for (size_t k = 0; k < room_.size(); ++k) {  // background (id 0), with depth
    colors.colors = shadeStatic(room_[k].mesh, room_[k].albedo, layout_.light, eye, room_[k].specular);
    roomMeshes_[k]->update(colors, GpuMesh::kColors);
    renderer_.drawMesh(*roomMeshes_[k], worldToCamera, 0, unlit);
  }

  for (size_t k = 0; k < layout_.objects.size(); ++k) {
    const SceneObject& o = layout_.objects[k];
    const SceneModel& m = sceneModel(catalog_, o);
    GpuMesh& mesh = gpuMesh(o);
    colors.colors = shadeObject(m, o, objectAlbedo_[k], layout_.light, eye, objectLit_.empty() ? nullptr : &objectLit_[k]);
    mesh.update(colors, GpuMesh::kColors);
    const Eigen::Matrix3d R = view.worldToCameraR * objectToWorldRotation(o);
    const Eigen::Vector3d t = view.worldToCameraR * o.positionM + view.worldToCameraT;
    renderer_.drawMesh(mesh, toCamera(R, t, m.scaleM), o.instanceId, unlit);
  }

  SceneFrameImages out;
  out.colorBgr = renderer_.readColor();
  out.depthM = renderer_.readDepthMetres();
  const cv::Mat ids = renderer_.readIds();
  const cv::Mat attribute = renderer_.readAttribute();
  std::vector<bool> isInstance(256, false);
  for (const auto& o : layout_.objects)
    if (!o.distractor && o.instanceId < 255) isInstance[o.instanceId] = true;
  out.instanceId = cv::Mat(ids.size(), CV_8U, cv::Scalar(255));
  out.coord = cv::Mat(ids.size(), CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u) {
      const int id = ids.at<int>(v, u);
      if (id <= 0 || id >= 255) continue;  // nothing, table and floor are background
      out.instanceId.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(id);
      if (isInstance[id]) {
        const cv::Vec3f a = attribute.at<cv::Vec3f>(v, u);
        out.coord.at<cv::Vec3f>(v, u) = cv::Vec3f(a[0] - 0.5f, a[1] - 0.5f, a[2] - 0.5f);
      }
    }
  return out;
}

SceneFrameRendererFactory openGlSceneRenderers() {
  return [](const SceneCatalog& catalog, const CameraIntrinsics& intrinsics) -> std::unique_ptr<SceneFrameRenderer> {
    return std::make_unique<SceneRenderer>(catalog, intrinsics);
  };
}

}  // namespace dtf::render

#include "app/viewer/scene_view.h"

#include <imgui.h>

#include "app/viewer/frame_images.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/shape_camera.h"
#include "core/geometry/object_pose.h"
#include "render/pinhole_projection.h"

namespace dtf::viewer {
namespace {

// The ground: the plane 0.5 m below the sensor (y is down), 4 m x 4 m in front of it, 10 cm cells,
// a darker line every metre.
render::GpuLines makeGrid() {
  std::vector<Eigen::Vector3f> ends, colors;
  const float y = 0.5f, half = 2.f, step = 0.1f;
  for (int i = 0; i <= 40; ++i) {
    float s = -half + i * step;
    Eigen::Vector3f c = (i % 10 == 0) ? Eigen::Vector3f(0.45f, 0.45f, 0.5f) : Eigen::Vector3f(0.3f, 0.3f, 0.34f);
    ends.insert(ends.end(), {{s, y, 0.f}, {s, y, 2 * half}, {-half, y, half + s}, {half, y, half + s}});
    colors.insert(colors.end(), {c, c, c, c});
  }
  return render::GpuLines(ends, colors);
}

const Eigen::Vector3f kAxisColors[3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.2f}, {0.25f, 0.45f, 1.f}};

render::GpuLines makeAxes() {
  const float l = 0.25f;
  std::vector<Eigen::Vector3f> ends, colors;
  for (int a = 0; a < 3; ++a) {
    ends.push_back(Eigen::Vector3f::Zero());
    ends.push_back(Eigen::Vector3f::Unit(a) * l);
    colors.insert(colors.end(), {kAxisColors[a], kAxisColors[a]});
  }
  return render::GpuLines(ends, colors);
}

// The sensor's viewing frustum to 0.3 m: its image corners back-projected.
std::vector<Eigen::Vector3f> sensorEnds(const CameraIntrinsics& k) {
  const float z = 0.3f;
  std::vector<Eigen::Vector3f> corners;
  for (auto [u, v] : {std::pair{-0.5, -0.5}, {k.width - 0.5, -0.5}, {k.width - 0.5, k.height - 0.5}, {-0.5, k.height - 0.5}})
    corners.push_back(k.backProject(u, v, z).cast<float>());
  std::vector<Eigen::Vector3f> ends;
  for (int i = 0; i < 4; ++i) ends.insert(ends.end(), {Eigen::Vector3f::Zero(), corners[i], corners[i], corners[(i + 1) % 4]});
  return ends;
}

Eigen::Vector3f toRgb(const cv::Scalar& bgr) {
  return Eigen::Vector3f(bgr[2] / 255.f, bgr[1] / 255.f, bgr[0] / 255.f);
}

const Eigen::Vector3f kGroundTruthGreen(0.2f, 0.9f, 0.3f), kSelectedYellow(1.f, 0.85f, 0.1f),
    kPredictedRed(0.95f, 0.2f, 0.2f);

Eigen::Matrix4f boxFrame(const ObjectPose& pose) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = pose.R.cast<float>();
  m.topRightCorner<3, 1>() = pose.t.cast<float>();
  return m;
}

void appendAxes(const ObjectPose& pose, std::vector<Eigen::Vector3f>& ends, std::vector<Eigen::Vector3f>& colors) {
  for (int a = 0; a < 3; ++a) {
    ends.push_back(pose.t.cast<float>());
    ends.push_back((pose.t + pose.R.col(a) * (0.5 * pose.size[a] + 0.02)).cast<float>());
    colors.insert(colors.end(), {kAxisColors[a], kAxisColors[a]});
  }
}

// The canonical frame's unit-diagonal working cube [-0.55, 0.55]^3 outline for the shape view.
render::GpuLines makeCanonicalCube() {
  std::vector<Eigen::Vector3f> ends;
  const float b = 0.55f;
  for (int a = 0; a < 3; ++a)
    for (int s1 : {-1, 1})
      for (int s2 : {-1, 1}) {
        Eigen::Vector3f p = Eigen::Vector3f::Zero(), q;
        p[(a + 1) % 3] = s1 * b;
        p[(a + 2) % 3] = s2 * b;
        q = p;
        p[a] = -b;
        q[a] = b;
        ends.insert(ends.end(), {p, q});
      }
  return render::GpuLines(ends);
}

}  // namespace

SceneView::SceneView()
    : grid_(makeGrid()), axes_(makeAxes()), sensor_(sensorEnds(CameraIntrinsics::camera25())), canonicalBox_(makeCanonicalCube()) {}

const LiveShape* SceneView::activeShape(const ViewerState& state) {
  if (state.shapeSource == ShapeSource::Editor && state.editor.active()) return &state.editor.shape;
  if (state.shapeSource == ShapeSource::Interpolation && state.interpolation.ready()) return &state.interpolation.shape;
  return nullptr;
}

void SceneView::handleInput(ViewerState& state, float focalPx) const {
  // The drags come from the gesture (motion since the press, a click moves nothing), not from
  // io.MouseDelta, which holds the pointer's whole jump when it arrives and presses in one frame.
  const ImGuiIO& io = ImGui::GetIO();
  const PointerGesture& pointer = state.pointer;
  render::OrbitCamera& camera = state.viewMode == ViewMode::Shape ? state.shapeCamera : state.camera;
  if (pointer.orbitX != 0.f || pointer.orbitY != 0.f) camera.rotate(pointer.orbitX, pointer.orbitY);
  if (pointer.panX != 0.f || pointer.panY != 0.f) camera.pan(pointer.panX, pointer.panY, focalPx);
  if (!io.WantCaptureMouse && io.MouseWheel != 0.f) camera.zoom(io.MouseWheel);
}

void SceneView::syncPredictions(const ViewerState& state) {
  // The axes follow the score filter, which keeps the selected detection in view.
  if (predictionsVersion_ == state.predictionsVersion && predictedAxesSelection_ == state.selectedPrediction) return;
  if (predictionsVersion_ != state.predictionsVersion) {
    predictedMeshes_.clear();
    for (const PredictedObject& p : state.predictions) {
      predictedMeshes_.push_back(std::make_unique<render::GpuMesh>());
      if (!p.mesh.empty()) predictedMeshes_.back()->update(p.mesh);
    }
  }
  predictionsVersion_ = state.predictionsVersion;
  predictedAxesSelection_ = state.selectedPrediction;
  std::vector<Eigen::Vector3f> ends, colors;
  for (size_t k = 0; k < state.predictions.size(); ++k)
    if (predictionShown(state, k)) appendAxes(state.predictions[k].pose, ends, colors);
  predictedAxes_.update(ends, colors);
}

void SceneView::syncShape(const LiveShape& shape) {
  if (shapeSource_ == &shape && shapeVersion_ == shape.version()) return;
  shapeSource_ = &shape;
  shapeVersion_ = shape.version();
  shapeMesh_.update(shape.mesh());
  std::vector<Eigen::Vector3f> colors;
  for (size_t i = 0; i < shape.offsetEnds().size(); i += 2)
    colors.insert(colors.end(), {Eigen::Vector3f(1.f, 1.f, 1.f), Eigen::Vector3f(1.f, 0.6f, 0.1f)});
  shapeOffsets_.update(shape.offsetEnds(), colors);
  shapeSlice_.update(shape.slice());
}

void SceneView::syncScene(const ViewerState& state) {
  if (sceneVersion_ == state.sceneVersion) return;
  sceneVersion_ = state.sceneVersion;
  meshes_.clear();
  if (!state.scene) return;
  cloud_.update(state.scene->cloud);
  sensor_.update(sensorEnds(state.sensor));
  std::vector<Eigen::Vector3f> ends, colors;
  for (const SceneObject& o : state.scene->groundTruth) {
    for (int a = 0; a < 3; ++a) {
      ends.push_back(o.pose.t.cast<float>());
      ends.push_back((o.pose.t + o.pose.R.col(a) * (0.5 * o.pose.size[a] + 0.02)).cast<float>());
      colors.insert(colors.end(), {kAxisColors[a], kAxisColors[a]});
    }
    meshes_.push_back(std::make_unique<render::GpuMesh>());
    if (!o.mesh.vertices.empty()) meshes_.back()->update(o.mesh);
  }
  objectAxes_.update(ends, colors);
}

void SceneView::draw(render::OffscreenRenderer& renderer, const ViewerState& state) {
  syncScene(state);
  syncPredictions(state);
  CameraIntrinsics view = render::intrinsicsForFov(renderer.width(), renderer.height(), kVerticalFovDegrees);
  // One shape: centred between the panels rather than behind one of them.
  // (In window pixels: a supersampled screenshot draws at a multiple of the window's size.)
  if (state.viewMode == ViewMode::Shape && state.layout.freeCentreX() > 0 && state.layout.width() > 0)
    view.cx = state.layout.freeCentreX() * renderer.width() / state.layout.width() - 0.5;
  renderer.setCamera(view, 0.01f, 50.f);
  renderer.setBackground({0.13f, 0.14f, 0.16f});
  renderer.clear();
  if (state.viewMode == ViewMode::Shape) {
    // The canonical frame is +y up, the view's world is the OpenCV frame (+y down): turn it over.
    drawShape(renderer, state, state.shapeCamera.worldToCamera() * canonicalToWorld());
  } else {
    drawScene(renderer, state, state.camera.worldToCamera());
  }
}

void SceneView::drawShape(render::OffscreenRenderer& renderer, const ViewerState& state, const Eigen::Matrix4f& worldToCamera) {
  // Nothing chosen: an empty frame says nothing (the app shows what to do instead).
  const LiveShape* shape = activeShape(state);
  if (!shape) return;
  if (state.showAxes) renderer.drawLines(axes_, worldToCamera, 3.f);
  renderer.drawLines(canonicalBox_, worldToCamera, 1.f, -1, Eigen::Vector3f(0.4f, 0.42f, 0.48f));
  syncShape(*shape);
  if (shapeMesh_.triangleCount() > 0 && !UserMeshLayer::replacesShape(state)) {
    render::MeshStyle style;
    if (!shape->options.correspondenceColors) style.color = Eigen::Vector3f(0.85f, 0.55f, 0.25f);
    renderer.drawMesh(shapeMesh_, worldToCamera, 0, style);
  }
  userMesh_.draw(renderer, state, worldToCamera);
  if (shapeOffsets_.segmentCount() > 0) renderer.drawLines(shapeOffsets_, worldToCamera, 1.5f);
  if (shapeSlice_.size() > 0) renderer.drawPoints(shapeSlice_, worldToCamera, 4.f);
}

void SceneView::drawScene(render::OffscreenRenderer& renderer, const ViewerState& state, const Eigen::Matrix4f& worldToCamera) {
  if (state.showGrid) renderer.drawLines(grid_, worldToCamera, 1.f);
  if (state.showAxes) renderer.drawLines(axes_, worldToCamera, 3.f);
  if (state.showSensor) renderer.drawLines(sensor_, worldToCamera, 1.5f, -1, Eigen::Vector3f(0.95f, 0.8f, 0.3f));
  if (!state.scene) return;
  if (state.showPoints && cloud_.size() > 0) renderer.drawPoints(cloud_, worldToCamera, state.pointSizePx);
  const bool predictions = state.showPredictions && !state.predictions.empty();
  if (state.showGroundTruth) {
    const auto& objects = state.scene->groundTruth;
    for (size_t k = 0; k < objects.size(); ++k) {
      const SceneObject& o = objects[k];
      // With detections on screen their meshes stand for the objects; the truth keeps its boxes.
      if (!predictions && state.showMeshes && k < meshes_.size() && meshes_[k]->triangleCount() > 0) {
        render::MeshStyle style;
        style.color = toRgb(instanceColor(o.instanceId));
        renderer.drawMesh(*meshes_[k], worldToCamera * similarityTransform(o.pose).cast<float>(), static_cast<int>(k), style);
      }
      if (state.showBoxes) {
        const bool selected = static_cast<int>(k) == state.selected;
        renderer.drawBoxLines(worldToCamera * boxFrame(o.pose), o.pose.size.cast<float>(),
                              selected ? kSelectedYellow : kGroundTruthGreen, selected ? 4.f : 2.f, static_cast<int>(k));
      }
    }
    if (state.showBoxes && !predictions && objectAxes_.segmentCount() > 0) renderer.drawLines(objectAxes_, worldToCamera, 2.5f);
  }
  if (!predictions) return;
  for (size_t k = 0; k < state.predictions.size(); ++k) {
    if (!predictionShown(state, k)) continue;
    const PredictedObject& p = state.predictions[k];
    const bool selected = static_cast<int>(k) == state.selectedPrediction;
    if (state.showMeshes && k < predictedMeshes_.size() && predictedMeshes_[k]->triangleCount() > 0) {
      render::MeshStyle style;
      style.color = selected ? Eigen::Vector3f(1.f, 0.8f, 0.35f) : Eigen::Vector3f(0.85f, 0.6f, 0.55f);
      renderer.drawMesh(*predictedMeshes_[k], worldToCamera * similarityTransform(p.pose).cast<float>(), 1000 + static_cast<int>(k), style);
    }
    if (state.showBoxes)
      renderer.drawBoxLines(worldToCamera * boxFrame(p.pose), p.pose.size.cast<float>(), selected ? kSelectedYellow : kPredictedRed,
                            selected ? 4.f : 2.f, 1000 + static_cast<int>(k));
  }
  if (state.showBoxes && predictedAxes_.segmentCount() > 0) renderer.drawLines(predictedAxes_, worldToCamera, 2.5f);
}

const ImageTexture& SceneView::frameImage(const ViewerState& state) {
  if (!state.scene) return image_;
  const long key = ((((state.sceneVersion * 64 + state.predictionsVersion % 64) * 2 + (state.imageMode == ImageMode::Depth)) * 2 +
                     state.imageMasks) * 2 + state.imageBoxes) * 4096 + (state.selected + 1) * 64 + (state.selectedPrediction + 1) % 64;
  if (key == imageKey_ && !image_.empty()) return image_;
  imageKey_ = key;
  const FrameScene& s = *state.scene;
  cv::Mat picture = state.imageMode == ImageMode::Depth
                        ? colorizeDepth(s.frame.depthMm, s.depthMinM, s.depthMaxM)
                        : (state.imageMasks ? overlayMasks(s.frame.colorBgr, s.frame.mask) : s.frame.colorBgr.clone());
  if (state.imageBoxes && state.showGroundTruth)
    for (size_t k = 0; k < s.groundTruth.size(); ++k) {
      const bool selected = static_cast<int>(k) == state.selected;
      drawProjectedBox(picture, s.groundTruth[k].pose, s.frame.intrinsics,
                       selected ? cv::Scalar(25, 215, 255) : cv::Scalar(80, 230, 50), selected ? 3 : 2);
    }
  if (state.imageBoxes && state.showPredictions)
    for (size_t k = 0; k < state.predictions.size(); ++k) {
      if (!predictionShown(state, k)) continue;
      const bool selected = static_cast<int>(k) == state.selectedPrediction;
      drawProjectedBox(picture, state.predictions[k].pose, s.frame.intrinsics,
                       selected ? cv::Scalar(25, 215, 255) : cv::Scalar(50, 50, 240), selected ? 3 : 2);
    }
  image_.upload(picture);
  return image_;
}

const ImageTexture& SceneView::depthLegend() {
  if (legend_.empty()) legend_.upload(dtf::viewer::depthLegend(256, 12));
  return legend_;
}

}  // namespace dtf::viewer

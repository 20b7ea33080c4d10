#include "app/viewer/viewer_app.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "app/viewer/camera_json.h"
#include "app/viewer/camera_views.h"
#include "app/viewer/edit_script.h"
#include "app/viewer/frame_actions.h"
#include "app/viewer/history_panel.h"
#include "app/viewer/open_path.h"
#include "app/viewer/path_kinds.h"
#include "app/viewer/picking.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/screenshot.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/shortcuts.h"
#include "app/viewer/text_fit.h"
#include "app/viewer/viewer_host.h"
#include "core/common/error.h"
#include "core/common/median.h"
#include "core/common/number_format.h"
#include "core/io/frame_warnings.h"
#include "core/io/image_file.h"
#include "render/gl_api.h"
#include "render/pinhole_projection.h"

namespace dtf::viewer {

namespace {

// The field weights beside the models (assets/field/field.dtfw), for the code editor and the
// interpolation; a missing or bad file leaves those panels explaining why.
void loadFieldWeights(ViewerState& state, const ModelFolders& folders) {
  if (folders.field.empty()) {
    state.fieldStatus = "No assets folder found: the code editor and interpolation need assets/field/field.dtfw.";
    return;
  }
  const std::filesystem::path file = folders.field.parent_path() / "field.dtfw";
  try {
    state.field = std::make_shared<const field::FieldWeights>(field::readFieldWeights(file));
  } catch (const InputError& e) {
    state.fieldStatus = e.what();
  }
}

// Waits for the GPU (llvmpipe on CPUs) so a frame's time includes its drawing.
void glFinishForBench(ViewerHost&) { render::gl::Finish(); }

// The shape view with nothing in it: what to do instead of an empty frame, in the band between
// the panel columns.
void drawEmptyShapeViewHint(const PanelLayout& layout) {
  const float width = std::max(160.f * layout.scale, layout.centreRight() - layout.centreLeft() - 16 * layout.scale);
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(0.5f * (layout.centreLeft() + layout.centreRight()), 0.45f * viewport->Size.y), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(width, 420.f * layout.scale), 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  if (ImGui::Begin("##empty shape view", nullptr, flags))
    ImGui::TextWrapped(
        "No shape chosen. Pick a template or a detected object in Latent code, or two codes in Interpolation "
        "(View menu). Tab: back to the scene.");
  ImGui::End();
}

}  // namespace

ViewerApp::ViewerApp(ViewerOptions options, bool persistSettings)
    : options_(std::move(options)), stateReport_(options_.stateOut) {
  state_.persistSettings = persistSettings;
  std::error_code ec;
  if (!options_.assets.empty() && !std::filesystem::is_directory(options_.assets, ec))
    state_.error = options_.assets + ": --assets must be a folder holding detector/, pose/ and field/";
  ModelFolders folders = options_.assets.empty() ? findModelFolders() : modelFoldersIn(options_.assets);
  // --detector, --pose, --field and --classifier are taken even when wrong, so that Detect reports
  // it too instead of quietly using the default.
  auto overrideFolder = [&](const std::string& chosen, std::filesystem::path& folder, const char* flag,
                            const char* kind, const char* weights) {
    if (chosen.empty()) return;
    folder = chosen;
    if (!std::filesystem::exists(folder / weights, ec))
      state_.error = chosen + ": " + flag + " must be a " + kind + " model folder (no " + weights + " in it)";
  };
  const nets::PipelineSettings& pipeline = options_.pipeline;
  overrideFolder(pipeline.detector, folders.detector, "--detector", "detector", "detector.pt");
  overrideFolder(pipeline.pose, folders.pose, "--pose", "pose", "pose_manifest.json");
  overrideFolder(pipeline.field, folders.field, "--field", "field", "manifest.json");
  if (!pipeline.pointClassifier) folders.classifier.clear();
  else overrideFolder(pipeline.classifier, folders.classifier, "--classifier", "point classifier", "classifier_manifest.json");
  detection_ = std::make_unique<DetectionJob>(folders, pipeline);
  loadFieldWeights(state_, folders);
  userMeshFit_ = std::make_unique<UserMeshFitJob>(folders.field, state_.field);
  if (persistSettings && !settingsFolder().empty()) state_.settings = loadSettings(settingsFolder() / "settings.json");
  // --intrinsics and --depth-scale apply to every frame opened; a bad one opens nothing, since a
  // frame read with another camera or other units would look plausible.
  bool cameraFlagsRead = true;
  try {
    state_.frameRead = captureReadOptions(options_.capture, FrameAnnotations::Auto);
    state_.frameRead.colorFile.clear();
    state_.frameRead.depthFile.clear();
  } catch (const std::exception& e) {
    state_.error = e.what();
    cameraFlagsRead = false;
  }
  if (!cameraFlagsRead) {
    // Nothing opens; state_.error says why.
  } else if (!options_.capture.color.empty() || !options_.capture.depth.empty()) {
    CaptureSpec spec = options_.capture;
    spec.frame = options_.framePrefix;
    openCapture(state_, spec);
  } else if (!options_.framePrefix.empty()) {
    openInput(state_, options_.framePrefix);
  } else if (!options_.noDemo) {
    const std::filesystem::path demo = findDemoFolder();
    if (!demo.empty())
      openInput(state_, demo.string());
    else
      state_.status = "No bundled demo (assets/demo) found: open a frame or a folder.";
  }
  if (options_.detect && state_.scene) {
    detection_->start(state_.scene, state_.sceneVersion, pipeline.refineIterations);
    finishDetection();
    // A scripted start (--detect) shows the finished scene: every mesh, not the first few.
    for (size_t k = 0; k < state_.predictions.size(); ++k) updateShapes(state_, 0.f);
  }
  state_.refineIterations = pipeline.refineIterations;
  // --select K counts the detections after --detect (in score order, as the table lists them),
  // else the ground truth; a K that is not there is an error, not a silent "nothing selected".
  if (options_.select >= 0 && state_.scene && state_.error.empty()) {
    const int detected = static_cast<int>(state_.predictions.size());
    const int truth = static_cast<int>(state_.scene->groundTruth.size());
    const int n = options_.detect ? detected : truth;
    if (options_.select >= n)
      state_.error = "--select " + std::to_string(options_.select) + ": the frame has " + std::to_string(n) +
                     (options_.detect ? " detected object(s)" : " ground-truth object(s)") +
                     (n > 0 ? " (0.." + std::to_string(n - 1) + ")" : std::string()) +
                     (options_.detect ? "" : "; with --detect, K counts the detections");
  }
  if (options_.detect)
    selectPrediction(state_, options_.select);
  else
    selectObject(state_, options_.select);
  if (!options_.edit.empty()) {
    if (options_.edit.rfind("object:", 0) == 0) {
      if (!editPrediction(state_, std::atoi(options_.edit.c_str() + 7)) && state_.error.empty())
        state_.error = "--edit " + options_.edit + ": no such detected object (add --detect)";
    } else if (auto c = categoryFromName(options_.edit); c && *c != Category::Distractor) {
      editTemplate(state_, *c);
    } else {
      state_.error = "--edit " + options_.edit + ": expected object:K or a category name";
    }
    editorOpen_ = true;
    state_.viewMode = ViewMode::Shape;
  }
  if (!options_.mesh.empty()) {
    state_.userMesh.up = options_.meshUp == "z" ? MeshUpAxis::Z : MeshUpAxis::Y;
    if (openUserMesh(state_, options_.mesh)) {
      if (!options_.meshCategory.empty()) setUserMeshCategory(state_, *categoryFromName(options_.meshCategory));
      finishUserMeshFit(state_, *userMeshFit_);
      if (state_.userMesh.fitted) std::cout << "dtf-viewer: " << state_.userMesh.file << ": " << state_.userMesh.fitStatus << "\n";
      editorOpen_ = true;
    }
  }
  if (!options_.editSteps.empty() || options_.undo > 0) runEditSteps(state_, options_.editSteps, options_.undo);
  // --camera after what aims the shape camera (--edit, --interp, --mesh); --view still decides.
  if (!options_.camera.empty()) {
    try {
      applyCamera(state_, readCameraArgument(options_.camera));
    } catch (const InputError& e) {
      state_.error = e.what();
    }
  }
  state_.screenshot = {options_.screenshotScope == "view" ? ScreenshotScope::View : ScreenshotScope::Full,
                       options_.transparent, options_.supersample};
  if (!options_.interp.empty()) {
    LiveShapeOptions& shape = state_.interpolation.shape.options;
    shape.offsets = options_.offsets;
    shape.slice = options_.sliceZ >= -0.55f;
    if (shape.slice) shape.sliceZ = options_.sliceZ;
    startInterpolation(state_, options_.interp);
    interpolationOpen_ = true;
  }
  if (options_.view == "scene") state_.viewMode = ViewMode::Scene;
  if (options_.view == "shape") state_.viewMode = ViewMode::Shape;
  // The shape view with no shape: the code editor's panel lists what to pick.
  if (state_.viewMode == ViewMode::Shape && !SceneView::activeShape(state_)) editorOpen_ = true;
  if (options_.imageMode == "depth") state_.imageMode = ImageMode::Depth;
  if (!options_.panels.empty()) {
    auto wanted = [&](const char* name) {
      for (const std::string& p : options_.panels)
        if (p == name) return true;
      return false;
    };
    sceneOpen_ = wanted("scene");
    frameOpen_ = wanted("frame");
    imageOpen_ = wanted("image");
    objectsOpen_ = wanted("objects");
    helpOpen_ = wanted("help");
    editorOpen_ = wanted("editor");
    interpolationOpen_ = wanted("interp");
    exportOpen_ = wanted("export");
    state_.browserOpen = wanted("browser");
    state_.historyOpen = wanted("history");
  }
  if (!options_.browse.empty()) {
    if (classifyPath(options_.browse).kind == PathKind::Missing)
      state_.error = options_.browse + ": --browse: no such folder, frame or file";
    browserPanel_.showFolder(options_.browse);
    state_.browserOpen = true;
  }
}

void ViewerApp::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) state_.browserOpen = true;
    if (ImGui::MenuItem("Previous frame", "PageUp")) stepFrame(state_, -1);
    if (ImGui::MenuItem("Next frame", "PageDown")) stepFrame(state_, +1);
    if (ImGui::MenuItem("Export...", nullptr)) exportOpen_ = true;
    if (ImGui::MenuItem("Save screenshot", "F12")) state_.screenshotRequest = exportPanel_.screenshot;
    if (ImGui::BeginMenu("Recent", !state_.settings.recent.empty())) {
      for (const std::string& r : std::vector<std::string>(state_.settings.recent))
        if (ImGui::MenuItem(r.c_str())) openInput(state_, r);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Esc")) quit_ = true;
    ImGui::EndMenu();
  }
  drawEditMenu(state_);
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Scene", nullptr, &sceneOpen_);
    ImGui::MenuItem("Frame", nullptr, &frameOpen_);
    ImGui::MenuItem("Image", nullptr, &imageOpen_);
    ImGui::MenuItem("Objects", nullptr, &objectsOpen_);
    ImGui::MenuItem("Latent code", nullptr, &editorOpen_);
    ImGui::MenuItem("Interpolation", nullptr, &interpolationOpen_);
    ImGui::MenuItem("Export", nullptr, &exportOpen_);
    ImGui::MenuItem("Help", "F1", &helpOpen_);
    ImGui::Separator();
    bool shapeView = state_.viewMode == ViewMode::Shape;
    if (ImGui::MenuItem("Shape view", "Tab", &shapeView)) state_.viewMode = shapeView ? ViewMode::Shape : ViewMode::Scene;
    ImGui::Separator();
    ImGui::MenuItem("Arrange panels", nullptr, &state_.layout.arrange);
    ImGui::Separator();
    if (ImGui::MenuItem("Reset view", "R")) resetView(state_);
    if (ImGui::MenuItem("Sensor view", "C")) snapToSensor(state_);
    ImGui::Separator();
    drawCameraViewsMenu(state_);
    ImGui::EndMenu();
  }
  drawScreenshotMenu(state_, exportPanel_.screenshot);
  if (!state_.framePrefix.empty()) {
    // Right-aligned after the menus, its front elided when the window is narrow.
    const float from = ImGui::GetCursorPosX() + 40, room = ImGui::GetWindowWidth() - from - 20;
    const std::string shown = elidePathFront(state_.framePrefix, room, [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; });
    ImGui::SameLine(std::max(from, ImGui::GetWindowWidth() - ImGui::CalcTextSize(shown.c_str()).x - 20));
    ImGui::TextDisabled("%s", shown.c_str());
  }
  ImGui::EndMainMenuBar();
}

bool ViewerApp::frame(ViewerHost& host, SceneView& scene, float deltaSeconds) {
  if (!host.beginFrame(deltaSeconds)) return false;
  trackPointer(state_.pointer, ImGui::GetIO(), host.inputEvents());
  state_.uiItems.clear();
  openDrops(host);
  // User UI first: it may change what the panels and the scene show.
  drawMenuBar();
  if (handleShortcuts(state_, &helpOpen_)) {
    if (state_.browserOpen) state_.browserOpen = false;  // Esc closes the file browser before it quits
    else quit_ = true;
  }
  pollDetection();
  pollUserMeshFit(state_, *userMeshFit_);
  state_.interacting = ImGui::IsAnyItemActive();
  updateShapes(state_, deltaSeconds);
  // Panels, column by column in the layout's order (panel_layout.h): each is placed below the
  // ones drawn before it in its column.
  // The shape view is about one shape: the frame's panels step aside for the shape's.
  const bool sceneView = state_.viewMode == ViewMode::Scene;
  const std::array<bool, kPanelCount> shown = {sceneOpen_ && sceneView, frameOpen_ && sceneView, editorOpen_, exportOpen_,
                                               imageOpen_ && sceneView, interpolationOpen_, objectsOpen_};
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  state_.layout.scale = host.imgui().uiScale();
  state_.layout.beginFrame(viewport->Size.x, viewport->Size.y, ImGui::GetFrameHeight(), shown);
  if (shown[0]) scenePanel_.draw(state_, &sceneOpen_);
  if (shown[1]) framePanel_.draw(state_, &frameOpen_);
  if (shown[2]) editorPanel_.draw(state_, &editorOpen_);
  if (shown[3]) exportPanel_.draw(state_, &exportOpen_);
  if (shown[4]) imagePanel_.draw(state_, scene, &imageOpen_);
  if (shown[5]) interpolationPanel_.draw(state_, &interpolationOpen_);
  if (shown[6]) objectsPanel_.draw(state_, &objectsOpen_);
  if (helpOpen_) helpPanel_.draw(state_, &helpOpen_);
  drawHistoryPanel(state_);
  if (state_.browserOpen) browserPanel_.draw(state_, &state_.browserOpen);
  state_.browserFolder = browserPanel_.folder().string();
  if (!sceneView && !SceneView::activeShape(state_)) drawEmptyShapeViewHint(state_.layout);
  // Editing or interpolating opens its panel.
  if (state_.editor.active() && state_.shapeSource == ShapeSource::Editor && state_.viewMode == ViewMode::Shape) editorOpen_ = true;
  drawErrorPopup(state_);
  // Scene.
  render::OffscreenRenderer& renderer = host.renderer();
  scene.handleInput(state_, static_cast<float>(render::intrinsicsForFov(renderer.width(), renderer.height(),
                                                                        SceneView::kVerticalFovDegrees).fy));
  pickInSceneView(state_, renderer);  // reads the id target of the picture on screen: before drawing
  state_.history.observe(state_, ImGui::IsAnyItemActive());  // after every UI change of this frame
  ScreenshotCapture shot(state_, renderer);  // a requested screenshot: before, during and after the panels
  scene.draw(renderer, state_);
  shot.afterScene(scene, state_);
  // ImGui::Render over the scene, then show.
  host.endFrame();
  shot.save(state_);
  ++state_.frameNumber;
  state_.frameSeconds = deltaSeconds;
  stateReport_.write(state_, detection_->running());
  return !quit_;
}

void ViewerApp::openDrops(ViewerHost& host) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('O', false)) state_.browserOpen = true;
  for (const std::vector<std::string>& drop : host.takeDroppedPaths()) {
    std::string folder;
    const OpenOutcome outcome = openDroppedPaths(state_, drop, &folder);
    if (outcome == OpenOutcome::Browse) {
      browserPanel_.showFolder(folder);
      state_.browserOpen = true;
    }
    if (outcome == OpenOutcome::Opened) state_.browserOpen = false;
  }
}

void ViewerApp::pollDetection() {
  if (state_.detectRequested) {
    state_.detectRequested = false;
    if (state_.scene) detection_->start(state_.scene, state_.sceneVersion, state_.refineIterations);
  }
  if (std::optional<DetectionOutcome> outcome = detection_->take()) applyDetections(state_, std::move(*outcome));
  objectsPanel_.busy = detection_->running();
  objectsPanel_.progress = objectsPanel_.busy ? detection_->progress() : "";
}

void ViewerApp::finishDetection() {
  detection_->wait();
  if (std::optional<DetectionOutcome> outcome = detection_->take()) applyDetections(state_, std::move(*outcome));
}

// --bench: what the issue asks the viewer to measure, medians over repeated runs on this machine.
int ViewerApp::runBench(ViewerHost& host, SceneView& scene) {
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
  std::vector<double> frameMs;
  for (int i = 0; i < 30; ++i) {
    const auto t0 = clock::now();
    frame(host, scene, 1.f / 60.f);
    glFinishForBench(host);
    frameMs.push_back(ms(t0, clock::now()));
  }
  std::cout << "bench: 3D view frame (full demo scene, " << host.renderer().width() << "x" << host.renderer().height()
            << "): median " << duration(median(frameMs)) << " over 30 frames\n";
  if (state_.field) {
    std::vector<double> coarse, fine;
    CodeEditor editor;
    editor.begin(*state_.field, Category::Mug, {}, -1);
    for (int i = 0; i < 7; ++i) {
      editor.setCoefficient(0, -1.f + 0.3f * static_cast<float>(i));
      editor.shape.update(*state_.field, true);
      coarse.push_back(editor.shape.lastMeshMs());
      editor.shape.update(*state_.field, false);
      fine.push_back(editor.shape.lastMeshMs());
    }
    std::cout << "bench: code slider re-mesh (mug, 2 threads, correspondence colours): coarse "
              << editor.shape.options.coarseResolution << "^3 median " << duration(median(coarse)) << ", fine "
              << editor.shape.options.fineResolution << "^3 median " << duration(median(fine)) << "\n";
  }
  if (state_.scene) {
    std::vector<double> boxesMs, meshesMs;
    auto pending = [&] {
      for (const PredictedObject& p : state_.predictions)
        if (p.meshPending) return true;
      return false;
    };
    for (int i = 0; i < 4; ++i) {
      const auto t0 = clock::now();
      detection_->start(state_.scene, state_.sceneVersion, state_.refineIterations);
      while (detection_->running()) frame(host, scene, 1.f / 60.f);
      frame(host, scene, 1.f / 60.f);  // takes the outcome and draws the boxes
      glFinishForBench(host);
      const auto boxes = clock::now();
      while (pending()) frame(host, scene, 1.f / 60.f);
      glFinishForBench(host);
      if (!state_.error.empty()) {
        std::cout << "bench: Detect: " << state_.error << "\n";
        break;
      }
      if (i == 0) continue;  // the first run loads the models
      boxesMs.push_back(ms(t0, boxes));
      meshesMs.push_back(ms(t0, clock::now()));
    }
    if (!boxesMs.empty())
      std::cout << "bench: Detect (refine " << state_.refineIterations << ", " << state_.predictions.size()
                << " objects): boxes on screen after median " << duration(median(boxesMs)) << ", every mesh ("
                << kDetectionMeshResolution << "^3) after " << duration(median(meshesMs)) << ", over " << boxesMs.size()
                << " runs\n";
  }
  return 0;
}

int ViewerApp::run() {
  std::unique_ptr<ViewerHost> host;
  if (!options_.headless) {
    try {
      host = makeWindowHost(options_.width, options_.height,
                            settingsFolder().empty() ? "" : (settingsFolder() / "imgui.ini").string());
    } catch (const render::GlUnavailable& e) {
      std::cerr << "dtf-viewer: no window (" << e.what() << "); rendering headless\n";
      options_.headless = true;
      if (options_.screenshotPath.empty()) options_.screenshotPath = "dtf-viewer.png";
    }
  }
  if (!host) host = makeHeadlessHost(options_.width, options_.height);
  host->imgui().setUiScale(options_.uiScale);
  state_.timedFrames = !options_.headless;
  std::cout << "dtf-viewer: " << (options_.headless ? "headless" : "window") << ", OpenGL "
            << host->context().description() << "\n";
  // Headless runs are scripted: a frame that failed to open must fail the run, not give an empty picture.
  const bool failedToOpen = !state_.error.empty();
  if (failedToOpen) std::cerr << "dtf-viewer: " << state_.error << "\n";
  // The opened frame's warnings (legal but suspicious input, also on the status line) go to
  // stderr too, as `dtf` prints them, so that a scripted run sees what a person sees.
  if (state_.scene)
    for (const std::string& w : frameWarnings(state_.scene->frame)) std::cerr << "dtf-viewer: warning: " << w << "\n";
  // Headless with no frame count: enough frames for ImGui to lay its windows out.
  const long frames = options_.frames > 0 ? options_.frames : (options_.headless ? 3 : 0);

  SceneView scene;
  // The browser's thumbnails are GL textures: freed while the host's context still lives.
  struct ReleaseThumbnails {
    FileBrowserPanel& panel;
    ~ReleaseThumbnails() { panel.releaseTextures(); }
  } releaseThumbnails{browserPanel_};
  if (options_.bench) return runBench(*host, scene);
  auto last = std::chrono::steady_clock::now();
  // Headless frames advance a fixed 1/60 s, so pictures do not depend on timing.
  float delta = 1.f / 60.f;
  // --screenshot with a frame count is the last frame's screenshot request (its scope,
  // transparency and supersampling); a window closed by the user leaves only its last picture.
  const bool lastFrameShot = frames > 0 && !options_.screenshotPath.empty();
  while (frames == 0 || state_.frameNumber < frames) {
    if (lastFrameShot && state_.frameNumber == frames - 1) state_.screenshotRequest = options_.screenshotPath;
    if (!frame(*host, scene, delta)) break;
    if (options_.frameSleepMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(options_.frameSleepMs));
    auto now = std::chrono::steady_clock::now();
    if (!options_.headless) delta = std::chrono::duration<float>(now - last).count();
    last = now;
  }
  if (lastFrameShot && state_.status != "saved " + options_.screenshotPath) {
    std::cerr << "dtf-viewer: error: " << state_.error << "\n";
    return 1;
  }
  if (!options_.screenshotPath.empty()) {
    if (!lastFrameShot) writePngAtomically(options_.screenshotPath, host->renderer().readColor());
    std::cout << "dtf-viewer: wrote " << options_.screenshotPath << "\n";
  }
  return options_.headless && failedToOpen ? 1 : 0;
}

}  // namespace dtf::viewer

#include "app/viewer/user_mesh_fit_job.h"

#include <chrono>

#include "app/viewer/user_mesh.h"
#include "app/viewer/viewer_state.h"
#include "core/common/error.h"
#include "core/field/field_evaluator.h"
#include "core/field/field_mesh.h"
#include "core/field/shape_code.h"
#include "core/geometry/chamfer_distance.h"
#include "core/geometry/surface_sampling.h"
#include "nets/field/model_io.h"
#include "nets/training/torch_runtime.h"

namespace dtf::viewer {
namespace {

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

double userMeshChamferX1e3(const field::FieldWeights& weights, const TriangleMesh& mesh, Category category,
                           const std::vector<float>& v) {
  const field::FieldEvaluator evaluator(weights, field::deformedTemplate(weights, category, v));
  const TriangleMesh reconstruction = field::extractShapeMesh(evaluator, {kUserMeshChamferResolution, true, 1.5f, 1, false, 0});
  // An empty reconstruction counts as a point at the centre, as the shape benchmark counts it.
  const std::vector<Eigen::Vector3f> a = reconstruction.empty()
                                             ? std::vector<Eigen::Vector3f>{Eigen::Vector3f::Zero()}
                                             : sampleSurfaceUniform(reconstruction, kUserMeshChamferPoints, 11);
  const std::vector<Eigen::Vector3f> b = sampleSurfaceUniform(mesh, kUserMeshChamferPoints, 12);
  return chamferDistance(a, b).total() * 1e3;
}

UserMeshFitOutcome fitUserMesh(nets::FieldModel& model, const field::FieldWeights& weights, const TriangleMesh& mesh,
                               Category category, const nets::CodeFitProgress& progress) {
  UserMeshFitOutcome out;
  const std::vector<Eigen::Vector3f> points = sampleSurfaceUniform(mesh, kUserMeshFitPoints, 7);
  // A whole surface has no single viewing direction: surface targets only.
  const nets::CodeFitData data = nets::fitDataFromObservedPoints(points, std::nullopt);
  const nets::CodeFitResult fit =
      nets::fitCode(model, category, nets::FitTarget::DeformationCode, data, torch::kCPU, 1, progress);
  out.code = fit.code.deformCode;
  out.steps = fit.steps;
  out.fitMs = fit.milliseconds;
  const auto t0 = std::chrono::steady_clock::now();
  out.chamferX1e3 = userMeshChamferX1e3(weights, mesh, category, out.code);
  out.chamferMs = msSince(t0);
  return out;
}

UserMeshFitJob::UserMeshFitJob(std::filesystem::path fieldFolder, std::shared_ptr<const field::FieldWeights> weights)
    : fieldFolder_(std::move(fieldFolder)), weights_(std::move(weights)) {}

UserMeshFitJob::~UserMeshFitJob() { wait(); }

void UserMeshFitJob::wait() {
  if (worker_.joinable()) worker_.join();
}

bool UserMeshFitJob::start(TriangleMesh mesh, Category category, long version) {
  if (running_) return false;
  wait();
  running_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_ = model_ ? "fitting" : "loading the field model";
  }
  worker_ = std::thread(&UserMeshFitJob::work, this, std::move(mesh), category, version);
  return true;
}

std::string UserMeshFitJob::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

std::optional<UserMeshFitOutcome> UserMeshFitJob::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<UserMeshFitOutcome> out = std::move(outcome_);
  outcome_.reset();
  return out;
}

void UserMeshFitJob::work(TriangleMesh mesh, Category category, long version) {
  UserMeshFitOutcome outcome;
  try {
    if (!weights_) throw InputError(fieldFolder_.string(), "no field weights (field.dtfw) loaded: the fit needs them");
    if (!model_) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!std::filesystem::exists(fieldFolder_ / "manifest.json"))
        throw InputError(fieldFolder_.string(), "no trained field model (manifest.json) here: see assets/field/COMMAND.md");
      // One torch thread: the other core keeps the window drawing.
      nets::configureTorchThreads(1);
      model_ = std::make_unique<nets::FieldModel>(nets::loadFieldModel(fieldFolder_));
      outcome.loadMs = msSince(t0);
    }
    const nets::CodeFitProgress progress = [this](int done, int total) {
      std::lock_guard<std::mutex> lock(mutex_);
      progress_ = "fitting: step " + std::to_string(done) + " of " + std::to_string(total);
    };
    const double loadMs = outcome.loadMs;
    outcome = fitUserMesh(*model_, *weights_, mesh, category, progress);
    outcome.loadMs = loadMs;
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  outcome.version = version;
  std::lock_guard<std::mutex> lock(mutex_);
  outcome_ = std::move(outcome);
  progress_.clear();
  running_ = false;
}

void pollUserMeshFit(ViewerState& state, UserMeshFitJob& job) {
  UserMesh& u = state.userMesh;
  if (u.fitRequested && !job.running() && !u.file.empty()) {
    u.fitRequested = false;
    u.fitting = job.start(u.mesh, u.category, u.version);
  }
  if (std::optional<UserMeshFitOutcome> outcome = job.take()) {
    if (!applyUserMeshFit(state, *outcome) && outcome->version != u.version) u.fitting = u.fitRequested || job.running();
  }
  if (job.running() && u.fitting) u.fitStatus = job.progress();
}

void finishUserMeshFit(ViewerState& state, UserMeshFitJob& job) {
  job.wait();
  pollUserMeshFit(state, job);  // starts the requested fit
  job.wait();
  pollUserMeshFit(state, job);  // takes it
}

}  // namespace dtf::viewer

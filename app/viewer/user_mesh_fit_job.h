// The fit of the field's deformation code to a user's mesh (user_mesh.h): surface points of the
// normalised mesh as observed points (code inference, nets/field/code_inference.h), then the
// Chamfer distance between the fitted code's reconstruction and the mesh, as docs/PROTOCOL.md
// section 6 reports shapes. UserMeshFitJob runs it on a worker so the window keeps drawing; the
// field model is loaded there at the first run and kept.
#pragma once
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/common/category.h"
#include "core/field/field_weights.h"
#include "core/geometry/triangle_mesh.h"
#include "nets/field/code_inference.h"

namespace dtf::viewer {

struct UserMeshFitOutcome {
  long version = -1;            // UserMesh::version it was fitted to (a stale outcome is dropped)
  std::vector<float> code;      // v under the category template
  double chamferX1e3 = -1;      // 1024 points a side, uniform (floor ~0.75-0.9 on diagonal 1)
  int steps = 0;
  double fitMs = 0, chamferMs = 0, loadMs = 0;
  std::string error;            // non-empty: the fit failed
};

// Surface points the fit uses, seeded: the mesh's area-uniform samples.
constexpr int kUserMeshFitPoints = 4096;
constexpr int kUserMeshChamferPoints = 1024;
constexpr int kUserMeshChamferResolution = 128;

// The fit itself, synchronous: `mesh` normalised (normaliseUserMesh). The reconstruction for the
// Chamfer distance comes from `weights` (the libtorch-free evaluator the shape view draws with).
UserMeshFitOutcome fitUserMesh(nets::FieldModel& model, const field::FieldWeights& weights, const TriangleMesh& mesh,
                               Category category, const nets::CodeFitProgress& progress = {});
// The Chamfer distance x1e3 between the reconstruction of (category, v) and `mesh`.
double userMeshChamferX1e3(const field::FieldWeights& weights, const TriangleMesh& mesh, Category category,
                           const std::vector<float>& v);

class UserMeshFitJob {
 public:
  UserMeshFitJob(std::filesystem::path fieldFolder, std::shared_ptr<const field::FieldWeights> weights);
  ~UserMeshFitJob();  // waits for a running fit
  UserMeshFitJob(const UserMeshFitJob&) = delete;
  UserMeshFitJob& operator=(const UserMeshFitJob&) = delete;

  // Starts a fit unless one is running (returns false then).
  bool start(TriangleMesh mesh, Category category, long version);
  bool running() const { return running_; }
  std::string progress() const;
  std::optional<UserMeshFitOutcome> take();  // the finished fit, once
  void wait();

 private:
  void work(TriangleMesh mesh, Category category, long version);

  std::filesystem::path fieldFolder_;
  std::shared_ptr<const field::FieldWeights> weights_;
  std::unique_ptr<nets::FieldModel> model_;
  std::thread worker_;
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;
  std::string progress_;
  std::optional<UserMeshFitOutcome> outcome_;
};

struct ViewerState;
// Once per frame: starts the fit state.userMesh asks for (when none runs), takes a finished one
// into the editor (applyUserMeshFit) and keeps fitStatus showing the progress.
void pollUserMeshFit(ViewerState& state, UserMeshFitJob& job);
// Headless and scripted starts: the requested fit, waited for.
void finishUserMeshFit(ViewerState& state, UserMeshFitJob& job);

}  // namespace dtf::viewer

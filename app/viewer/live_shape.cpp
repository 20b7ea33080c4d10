#include "app/viewer/live_shape.h"

#include <algorithm>
#include <chrono>

#include "core/field/field_evaluator.h"
#include "core/field/field_mesh.h"

namespace dtf::viewer {
namespace {

bool sameCode(const field::ShapeCode& a, const field::ShapeCode& b) {
  return a.category == b.category && a.deformed == b.deformed && a.templateCode == b.templateCode &&
         a.deformCode == b.deformCode;
}

bool samePicture(const LiveShapeOptions& a, const LiveShapeOptions& b) {
  return a.correspondenceColors == b.correspondenceColors && a.templateGrid == b.templateGrid &&
         a.walkSurface == b.walkSurface && a.offsets == b.offsets && a.offsetStride == b.offsetStride &&
         a.slice == b.slice && a.sliceZ == b.sliceZ && a.sliceResolution == b.sliceResolution &&
         a.fineResolution == b.fineResolution && a.coarseResolution == b.coarseResolution;
}

}  // namespace

Eigen::Vector3f sdfColor(float sdf, float range) {
  const float s = std::clamp(sdf / range, -1.f, 1.f);
  const Eigen::Vector3f white(0.96f, 0.96f, 0.96f), inside(0.15f, 0.35f, 0.9f), outside(0.9f, 0.25f, 0.15f);
  return s < 0 ? white + (inside - white) * (-s) : white + (outside - white) * s;
}

void LiveShape::setCode(const field::ShapeCode& code) {
  if (hasCode_ && sameCode(code, code_)) return;
  code_ = code;
  hasCode_ = true;
  dirty_ = true;
}

bool LiveShape::update(const field::FieldWeights& weights, bool interacting) {
  if (!hasCode_) return false;
  const bool optionsChanged = !samePicture(options, built_);
  const bool refine = !interacting && meshResolution_ != options.fineResolution;
  if (!dirty_ && !optionsChanged && !refine) return false;
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  const bool wantGrid = options.templateGrid && code_.deformed;
  if (!wantGrid || (grid_ && grid_->templateCode() != code_.templateCode)) grid_.reset();
  if (wantGrid && !grid_ && previousTemplateCode_ == code_.templateCode) {
    const auto t0 = std::chrono::steady_clock::now();
    grid_ = field::FieldEvaluator::buildTemplateGrid(weights, code_.templateCode, {}, options.threads);
    lastGridMs_ = since(t0);
  }
  previousTemplateCode_ = code_.templateCode;
  const field::FieldEvaluator field(weights, code_, grid_);
  const int resolution = interacting ? options.coarseResolution : options.fineResolution;
  const auto t0 = std::chrono::steady_clock::now();
  mesh_ = field::extractShapeMesh(field, {resolution, true, 1.5f, options.threads, true, options.walkSurface ? 1 : 0});
  lastMeshMs_ = since(t0);
  meshResolution_ = resolution;
  offsetEnds_.clear();
  if (options.correspondenceColors || options.offsets) {
    const std::vector<Eigen::Vector3f> templ = field.templateCoordinates(mesh_.vertices);
    if (options.correspondenceColors) {
      mesh_.colors.resize(templ.size());
      for (size_t i = 0; i < templ.size(); ++i)
        mesh_.colors[i] = (templ[i].array() + 0.5f).min(1.f).max(0.f).matrix();
    }
    if (options.offsets)
      for (size_t i = 0; i < templ.size(); i += static_cast<size_t>(std::max(1, options.offsetStride)))
        offsetEnds_.insert(offsetEnds_.end(), {mesh_.vertices[i], templ[i]});
  }
  slice_ = {};
  if (options.slice) {
    const int n = std::max(2, options.sliceResolution);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        slice_.points.push_back({-0.55f + 1.1f * i / (n - 1), -0.55f + 1.1f * j / (n - 1), options.sliceZ});
    std::vector<float> sdf;
    field.sdf(slice_.points, sdf);
    for (float s : sdf) slice_.colors.push_back(sdfColor(s, weights.sdfClamp));
  }
  built_ = options;
  dirty_ = false;
  ++version_;
  return true;
}

}  // namespace dtf::viewer

#include "core/geometry/thin_structure_coverage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/mesh_components.h"
#include "core/geometry/mesh_distance.h"
#include "core/geometry/surface_sampling.h"

namespace dtf {

ThinStructureResult measureThinStructure(const ThinStructureTruth& truth, const TriangleMesh& reconstruction,
                                         const ThinStructureOptions& options, const BatchedField* reconstructionField) {
  if (!truth.mesh || !truth.sdf) throw std::invalid_argument("measureThinStructure: the truth needs a mesh and an SDF");
  if (!(truth.metricScale > 0)) throw std::invalid_argument("measureThinStructure: the metric scale must be positive");
  ThinStructureResult r;
  const MeshComponents truthPieces = meshComponents(*truth.mesh), reconPieces = meshComponents(reconstruction);
  r.truthPieces = truthPieces.countAtLeast(options.speckFraction);
  r.reconPieces = reconPieces.countAtLeast(options.speckFraction);
  r.truthPiecesAll = truthPieces.count();
  r.reconPiecesAll = reconPieces.count();

  // Canonical lengths of the metric thresholds.
  const float thin = static_cast<float>(options.thinMm * 1e-3 / truth.metricScale);
  const float within = static_cast<float>(options.withinMm * 1e-3 / truth.metricScale);
  std::vector<Eigen::Vector3f> normals;
  const std::vector<Eigen::Vector3f> points = sampleSurfaceUniform(*truth.mesh, options.surfaceSamples, options.seed, &normals);
  const MeshDistanceIndex recon(reconstruction, std::max(within, 1e-4f));
  r.parts.resize(truth.part ? truth.partNames.size() : 0);
  for (size_t i = 0; i < r.parts.size(); ++i) r.parts[i].name = truth.partNames[i];
  SdfThicknessOptions trace;
  trace.maxThickness = thin;
  // Wall segments of the thin samples, for the field test.
  std::vector<Eigen::Vector3f> across;
  std::vector<float> segment;  // each thin sample's segment length
  for (size_t i = 0; i < points.size(); ++i) {
    const bool hit = recon.distanceWithin(points[i], within) <= within;
    ++r.samples;
    r.covered += hit;
    const float t = thicknessAlongInwardNormal(truth.sdf, points[i], normals[i], trace);
    if (!(t < thin)) continue;
    ++r.thinSamples;
    r.thinCovered += hit;
    if (!r.parts.empty()) {
      const int part = truth.part(points[i]);
      if (part >= 0 && static_cast<size_t>(part) < r.parts.size()) {
        ++r.parts[static_cast<size_t>(part)].thinSamples;
        r.parts[static_cast<size_t>(part)].thinCovered += hit;
      }
    }
    if (reconstructionField) {
      const Eigen::Vector3f start = points[i] + within * normals[i];
      const float length = t + 2 * within;
      segment.push_back(length / t);
      for (int s = 0; s < options.wallSamples; ++s)
        across.push_back(start - length * (s + 0.5f) / options.wallSamples * normals[i]);
    }
  }
  if (reconstructionField) {
    std::vector<float> sdf;
    (*reconstructionField)(across, sdf);
    if (sdf.size() != across.size()) throw std::runtime_error("measureThinStructure: the field returned the wrong count");
    r.thinFieldOpen = 0;
    std::vector<double> ratio, minimum;
    const size_t n = static_cast<size_t>(options.wallSamples);
    for (size_t w = 0; w < sdf.size(); w += n) {
      const auto begin = sdf.begin() + static_cast<long>(w), end = begin + static_cast<long>(n);
      const float lowest = *std::min_element(begin, end);
      r.thinFieldOpen += lowest >= 0;
      minimum.push_back(lowest * truth.metricScale * 1e3);
      ratio.push_back(static_cast<double>(std::count_if(begin, end, [](float v) { return v < 0; })) / options.wallSamples *
                      segment[w / n]);
    }
    auto median = [](std::vector<double> v) {
      if (v.empty()) return 0.0;
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    r.fieldWallRatioMedian = median(ratio);
    r.fieldMinMmMedian = median(minimum);
  }
  return r;
}

}  // namespace dtf

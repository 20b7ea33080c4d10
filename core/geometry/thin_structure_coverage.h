// How well a reconstruction keeps the thin parts of its truth (walls, lids, handles), in metric
// units: the truth's surface is sampled, each sample's local thickness is traced through the
// truth's SDF (sdf_thickness.h), and the samples thinner than `thinMm` count as thin structure.
// Reported: the fraction of thin samples (and of all samples) within `withinMm` of the
// reconstruction's surface, per truth part, and the connected pieces of both meshes
// (mesh_components.h). Optionally, for a reconstruction that came from a field, whether that
// field goes negative anywhere across each thin wall: where it does not, no sampling grid,
// however fine, can mesh the wall, so a miss there is the field's and not the extraction's.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/marching_cubes_grid.h"
#include "core/geometry/sdf_thickness.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct ThinStructureTruth {
  const TriangleMesh* mesh = nullptr;          // canonical frame
  PointSdf sdf;                                // canonical signed distance, negative inside
  std::function<int(const Eigen::Vector3f&)> part;  // optional: part index of a point
  std::vector<std::string> partNames;
  double metricScale = 1;  // metres per canonical unit (the metric box diagonal)
};

struct ThinStructureOptions {
  int surfaceSamples = 20000;
  double thinMm = 12;      // local thickness below this is thin structure
  double withinMm = 1;     // a truth sample this close to the reconstruction is covered
  double speckFraction = 0.01;  // pieces under this share of their mesh's area are not counted
  uint32_t seed = 1;
  // Samples across each thin wall for the field test (from 1 mm outside one side to 1 mm
  // outside the other).
  int wallSamples = 24;
};

struct ThinStructureResult {
  int truthPieces = 0, reconPieces = 0;        // at least speckFraction of the area
  int truthPiecesAll = 0, reconPiecesAll = 0;  // every piece
  int samples = 0, covered = 0;                // all truth samples
  int thinSamples = 0, thinCovered = 0;
  struct Part {
    std::string name;
    int thinSamples = 0, thinCovered = 0;
  };
  std::vector<Part> parts;  // per truth part (empty without ThinStructureTruth::part)
  // With a field: thin samples where the field stays >= 0 across the whole wall.
  int thinFieldOpen = -1;   // -1: no field given
  // With a field, medians over the thin samples: the length of the field's negative run across
  // the wall over the truth's thickness (1: as thick as the truth; a wall thinner than the grid
  // spacing falls between grid points), and the field's minimum across the wall in metric mm.
  double fieldWallRatioMedian = 0, fieldMinMmMedian = 0;
  double thinCoverage() const { return thinSamples ? static_cast<double>(thinCovered) / thinSamples : 0; }
  double coverage() const { return samples ? static_cast<double>(covered) / samples : 0; }
};

// Throws std::invalid_argument when the truth has no mesh or no SDF, or its mesh has no area.
ThinStructureResult measureThinStructure(const ThinStructureTruth& truth, const TriangleMesh& reconstruction,
                                         const ThinStructureOptions& options = {},
                                         const BatchedField* reconstructionField = nullptr);

}  // namespace dtf

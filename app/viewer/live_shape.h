// A shape of the field that follows a code being edited: re-meshed with the libtorch-free
// evaluator (core/field) whenever the code changes, coarse while the user is dragging and fine
// once they let go, so a slider stays interactive. Optionally also the dense correspondence
// (vertex colours from template coordinates p + o), offset glyphs (p -> p + o) and an SDF slice.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/field/field_weights.h"
#include "core/field/shape_code.h"
#include "core/field/template_grid.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf::viewer {

struct LiveShapeOptions {
  int coarseResolution = 32;  // while dragging
  // Once released. 64^3 falls between the points of thin walls (laptop lids, mug walls) and
  // shows them as slats; 128^3 keeps them whole (`dtf field thin-parts`, assets/field/COMMAND.md)
  // for about 100 ms a re-mesh instead of 40.
  int fineResolution = 128;
  int threads = 2;
  bool correspondenceColors = true;  // colour by template coordinate (+0.5 as RGB), else none
  bool offsets = false;              // glyphs from every `offsetStride`-th vertex p to p + o
  int offsetStride = 12;
  bool slice = false;  // the SDF on the plane z = sliceZ (canonical frame), a grid of coloured points
  float sliceZ = 0.f;
  int sliceResolution = 96;
  // Faster re-meshing of an edited deformation code (both on by default; the shape panels say so):
  // T read from a 128^3 grid of the template (core/field/template_grid.h), built once the
  // template code has stayed the same for two updates, so editing v or interpolating between
  // instances of one category pays for it once and a cross-category blend never does; and the
  // surface walk on the finest level (SparseMarchingCubesOptions::walkLevels).
  bool templateGrid = true;
  bool walkSurface = true;
};

class LiveShape {
 public:
  void setCode(const field::ShapeCode& code);
  const field::ShapeCode& code() const { return code_; }
  bool hasCode() const { return hasCode_; }

  // Re-meshes if the code (or an option that changes the picture) changed since the last mesh,
  // or if a coarse mesh is showing and the user stopped interacting. Returns true when anything
  // visible changed. Throws InputError when the code does not fit the weights.
  bool update(const field::FieldWeights& weights, bool interacting);

  LiveShapeOptions options;
  const TriangleMesh& mesh() const { return mesh_; }
  const std::vector<Eigen::Vector3f>& offsetEnds() const { return offsetEnds_; }  // pairs p, p + o
  const PointCloud& slice() const { return slice_; }
  long version() const { return version_; }  // bumped on every visible change
  int meshResolution() const { return meshResolution_; }
  double lastMeshMs() const { return lastMeshMs_; }  // the extraction time of the current mesh
  bool usedTemplateGrid() const { return grid_ != nullptr; }  // whether the current mesh read T from the grid
  double lastGridMs() const { return lastGridMs_; }     // the last template grid's build time (0: none built)

 private:
  field::ShapeCode code_;
  bool hasCode_ = false;
  bool dirty_ = false;
  LiveShapeOptions built_;  // the options the current picture was made with
  TriangleMesh mesh_;
  std::vector<Eigen::Vector3f> offsetEnds_;
  PointCloud slice_;
  long version_ = 0;
  int meshResolution_ = 0;
  double lastMeshMs_ = 0;
  std::shared_ptr<const field::TemplateGrid> grid_;
  std::vector<float> previousTemplateCode_;  // of the last update: a grid is built when it repeats
  double lastGridMs_ = 0;
};

// Diverging colours for SDF values: blue inside, white on the surface, red outside, saturating at
// +-range.
Eigen::Vector3f sdfColor(float sdf, float range);

}  // namespace dtf::viewer

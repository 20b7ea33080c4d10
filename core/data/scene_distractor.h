// Distractors (NOCS class 0): simple procedural solids that clutter a scene without belonging to
// any evaluated category, as the CAMERA25 scenes have. They appear in the mask and meta.txt with
// class 0 but carry no pose ground truth.
#pragma once
#include <string>

#include "core/data/random.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Board..Carton are the clutter kinds (makeSceneCatalog's clutter pool): they carry their own
// printed pattern as per-vertex colours in mesh.colors (flat per face or per printed cell, so
// the edges of marker squares, text lines and keys stay sharp).
enum class DistractorKind { Box, Sphere, Cylinder, Torus, Cone, Board, Paper, Book, Keyboard, Carton };

struct DistractorShape {
  DistractorKind kind = DistractorKind::Box;
  std::string name;    // "distractor_torus_03"
  TriangleMesh mesh;   // canonical frame: centred on its tight box, +y up, diagonal 1, with normals
  double scaleM = 0.1; // metric length of the box diagonal
};

// A random distractor (box, sphere, torus or cone; never a cylinder, which could pass for a
// can); `index` only names it.
DistractorShape sampleDistractor(Rng& rng, int index);

// A random clutter object (marker board, paper with text lines, book lying or standing, keyboard,
// mug-sized printed carton) with its pattern in mesh.colors; `index` only names it.
DistractorShape sampleClutterDistractor(Rng& rng, int index);

// The solid with its own proportions (before normalisation): box half extents, or radius and
// height, or torus radii (major, minor); watertight, outward normals, flat faces with their own
// vertices so edges stay sharp.
TriangleMesh makeBoxMesh(const Eigen::Vector3f& halfExtents);
TriangleMesh makeSphereMesh(float radius, int slices, int stacks);
TriangleMesh makeCylinderMesh(float radius, float height, int slices);
TriangleMesh makeConeMesh(float radius, float height, int slices);
TriangleMesh makeTorusMesh(float majorRadius, float minorRadius, int slices, int sides);

// Moves and scales a mesh into the NOCS convention: tight box centred on the origin, diagonal 1.
void normalizeToUnitDiagonal(TriangleMesh& mesh);

const char* distractorKindName(DistractorKind kind);

}  // namespace dtf

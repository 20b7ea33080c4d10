// DeepSDF-style training samples of one canonical shape (docs/PROTOCOL.md section 7): points near the
// surface at two perturbation scales, points uniform in the cube, each with its true signed
// distance from the analytic SDF, and points on the surface with outward normals.
//
// Scales: DeepSDF perturbs with variance 0.005 and 0.0005 (std 0.071 and 0.022) shapes normalised
// to the unit sphere (radius 1). Our frame has diagonal 1, i.e. a bounding-sphere radius of 0.5,
// so the same relative spread is std 0.035 and 0.011; the cube is [-0.55, 0.55]^3, which holds
// every canonical shape with a margin.
#pragma once
#include <cstdint>

#include "core/data/sdf_samples.h"
#include "core/data/shape_instance.h"

namespace dtf {

struct SdfSampleOptions {
  int volumeSamples = 25000;    // near-surface + uniform
  int surfaceSamples = 10000;   // points with normals
  double uniformFraction = 0.06;  // of the volume samples; the rest is split evenly between the scales
  float coarseStd = 0.035f;
  float fineStd = 0.011f;
  float cubeHalfExtent = 0.55f;
};

// Volume samples: first the coarse-scale ones, then the fine-scale ones, then the uniform ones.
// Surface samples: area-uniform on the mesh, then moved onto the analytic surface along its
// gradient (one Newton step; the mesh lies within a fraction of a cell of it); normals are the
// analytic SDF gradient there (outward). Deterministic for a given shape and seed.
SdfSamples sampleSdf(const ShapeInstance& shape, const SdfSampleOptions& options, uint64_t seed);

// Unit outward normal of the canonical SDF at p by central differences.
Eigen::Vector3f sdfGradient(const ShapeInstance& shape, const Eigen::Vector3f& p, float step = 2e-4f);

}  // namespace dtf

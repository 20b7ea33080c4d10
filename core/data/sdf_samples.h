// Signed-distance training samples of one shape in its canonical NOCS frame (diagonal 1), as the
// field trainer reads them. Negative inside, positive outside, in the same units as the frame.
// File format (.sdf, little-endian), written by writeSdfSamples and read by readSdfSamples:
//   char[8]  magic "DTFSDF01"
//   uint32   number of volume samples N, uint32 number of surface samples M
//   float32  N x 4 (x, y, z, sdf)   near-surface and uniform points with their true distance
//   float32  M x 6 (x, y, z, nx, ny, nz)   points on the surface with outward unit normals
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace dtf {

struct SdfSamples {
  std::vector<Eigen::Vector3f> points;  // volume samples
  std::vector<float> sdf;               // signed distance of each volume sample
  std::vector<Eigen::Vector3f> surfacePoints;
  std::vector<Eigen::Vector3f> surfaceNormals;
};

// Atomic write (temporary name, then rename). Throws InputError naming the file on failure.
void writeSdfSamples(const std::filesystem::path& file, const SdfSamples& samples);
// Throws InputError naming the file when it is missing, truncated or not an .sdf file.
SdfSamples readSdfSamples(const std::filesystem::path& file);

}  // namespace dtf

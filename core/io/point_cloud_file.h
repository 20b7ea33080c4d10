// Coloured point clouds as PLY through OpenMesh: written binary little-endian, float xyz and,
// when the cloud has colours, uchar red/green/blue (what MeshLab and CloudCompare open).
#pragma once
#include <filesystem>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Reads the vertices (and colours when present, scaled to 0..1) of any PLY file; faces are
// ignored. Throws InputError naming the file when it is missing, empty, truncated, not a PLY file
// or has no vertices, or the extension is not .ply.
PointCloud readPointCloudPly(const std::filesystem::path& file);

// Atomic write. Throws InputError when the extension is not .ply or the colour count differs from
// the point count.
void writePointCloudPly(const std::filesystem::path& file, const PointCloud& cloud);

}  // namespace dtf

// Benchmark (not a test): dense vs sparse marching cubes on analytic fields. Prints, per field
// and resolution, the median of 5 runs in milliseconds, the field evaluations of each and their
// ratio, and for the sphere the largest vertex radius error. Usage: dtf_bench_marching_cubes
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/marching_cubes_dense.h"
#include "core/geometry/marching_cubes_sparse.h"

namespace {

using namespace dtf;

constexpr float kRadius = 0.3f;

void sphere(const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
  sdf.resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) sdf[i] = pts[i].norm() - kRadius;
}

void torus(const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
  sdf.resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) sdf[i] = std::hypot(std::hypot(pts[i].x(), pts[i].z()) - 0.3f, pts[i].y()) - 0.1f;
}

template <class F>
double medianMs(F&& run) {
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[2];
}

}  // namespace

int main() {
  std::printf("%-7s %4s | %10s %10s | %10s %10s %7s | %9s %12s\n", "field", "N", "dense ms", "sparse ms", "dense ev",
              "sparse ev", "ratio", "triangles", "max |r-R|");
  const std::vector<std::pair<std::string, BatchedField>> fields = {{"sphere", sphere}, {"torus", torus}};
  for (const auto& [name, field] : fields)
    for (int n : {64, 128}) {
      const MarchingCubesGrid grid{0.55f, n};
      MarchingCubesStats dense, sparse;
      TriangleMesh a, b;
      const double denseMs = medianMs([&] { a = marchingCubesDense(field, grid, 0, &dense); });
      const double sparseMs = medianMs([&] { b = marchingCubesSparse(field, grid, {}, &sparse); });
      const bool same = a.vertices == b.vertices && a.triangles == b.triangles;
      std::string error = "-";
      if (name == "sphere") {
        double worst = 0;
        for (const auto& v : b.vertices) worst = std::max(worst, std::abs(double(v.norm()) - kRadius));
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2e (%.4f cell)", worst, worst / grid.cellSize());
        error = buf;
      }
      std::printf("%-7s %4d | %10.2f %10.2f | %10zu %10zu %7.1f | %9zu %12s%s\n", name.c_str(), n, denseMs, sparseMs,
                  dense.fieldEvaluations, sparse.fieldEvaluations,
                  double(dense.fieldEvaluations) / double(sparse.fieldEvaluations), b.triangles.size(), error.c_str(),
                  same ? "" : "  MESHES DIFFER");
    }
  return 0;
}

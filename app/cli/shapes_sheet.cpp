#include "app/cli/shapes_sheet.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "core/data/instance_set.h"
#include "render/gl_context.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_renderer.h"

namespace dtf::cli {

namespace {
// Part colours, in the order of each category's partNames (body first).
const Eigen::Vector3f kPartColors[] = {{0.72f, 0.74f, 0.78f}, {0.86f, 0.45f, 0.22f}, {0.30f, 0.62f, 0.35f},
                                       {0.55f, 0.35f, 0.70f}, {0.85f, 0.75f, 0.25f}};

// Object (canonical, y up) to OpenCV camera: the camera sits at azimuth `az` from +z towards +x
// and elevation `el`, at `distance` from the centre, looking at it.
Eigen::Matrix4f viewFrom(float az, float el, float distance) {
  const Eigen::Vector3f eye = distance * Eigen::Vector3f(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  const Eigen::Vector3f forward = (-eye).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f down = forward.cross(right);
  Eigen::Matrix3f R;
  R.row(0) = right;
  R.row(1) = down;
  R.row(2) = forward;
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = -R * eye;
  return T;
}
}  // namespace

cv::Mat renderShapeSheet(int perCategory, uint64_t seed, int cellPx, ShapeFamilies families) {
  auto context = render::createOffscreenContext();
  render::OffscreenRenderer renderer(cellPx, cellPx);
  CameraIntrinsics camera{1.0 * cellPx, 1.0 * cellPx, 0.5 * (cellPx - 1), 0.5 * (cellPx - 1), cellPx, cellPx};
  renderer.setCamera(camera, 0.05f, 10.f);
  renderer.setBackground({1.f, 1.f, 1.f});
  const int labelPx = 22;
  cv::Mat sheet(kNumCategories * (cellPx + labelPx), perCategory * cellPx, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto ids = listInstances(Split::Train, InstanceCounts::same(perCategory), seed, families);
  for (size_t i = 0; i < ids.size(); ++i) {
    ShapeInstance s = generateInstance(ids[i]);
    s.mesh.colors.resize(s.mesh.vertices.size());
    for (size_t v = 0; v < s.mesh.vertices.size(); ++v) s.mesh.colors[v] = kPartColors[s.vertexParts[v] % 5];
    render::GpuMesh gpu(s.mesh);
    renderer.clear();
    renderer.drawMesh(gpu, viewFrom(0.6f, 0.42f, 1.25f));
    cv::Mat image = renderer.readColor();
    const int row = categoryIndex(ids[i].category), col = ids[i].number % perCategory;
    const int y0 = row * (cellPx + labelPx);
    image.copyTo(sheet(cv::Rect(col * cellPx, y0 + labelPx, cellPx, cellPx)));
    cv::putText(sheet, ids[i].name, {col * cellPx + 6, y0 + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {40, 40, 40}, 1,
                cv::LINE_AA);
  }
  return sheet;
}

}  // namespace dtf::cli

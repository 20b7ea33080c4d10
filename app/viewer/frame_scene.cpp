#include "app/viewer/frame_scene.h"

#include <algorithm>
#include <filesystem>

#include "core/geometry/depth_back_projection.h"
#include "core/io/mesh_file.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::viewer {
namespace fs = std::filesystem;

std::string findInstanceMesh(const std::string& prefix, const std::string& model) {
  if (model.empty()) return {};
  const fs::path root = fs::path(prefix).parent_path().parent_path().parent_path() / "instances";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return {};
  const fs::path split = fs::path(prefix).parent_path().filename();
  if (fs::exists(root / split / (model + ".ply"), ec)) return (root / split / (model + ".ply")).string();
  for (const auto& entry : fs::directory_iterator(root, ec))
    if (entry.is_directory() && fs::exists(entry.path() / (model + ".ply"), ec))
      return (entry.path() / (model + ".ply")).string();
  return {};
}

FrameReadOptions viewerReadOptions() {
  FrameReadOptions o;
  o.annotations = FrameAnnotations::Auto;
  return o;
}

FrameScene loadFrameScene(const std::string& prefix, const FrameReadOptions& read, int pointStride) {
  FrameScene scene;
  scene.frame = readNocsFrame(prefix, read);
  const RgbdFrame& f = scene.frame;

  cv::Mat select(f.depthMm.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < select.rows; v += pointStride)
    for (int u = 0; u < select.cols; u += pointStride) select.at<uint8_t>(v, u) = 1;
  std::vector<Eigen::Vector2i> pixels;
  scene.cloud.points = backProjectDepth(f.depthMm, f.intrinsics, select, &pixels);
  scene.cloud.colors.reserve(pixels.size());
  for (const Eigen::Vector2i& p : pixels) {
    const cv::Vec3b bgr = f.colorBgr.at<cv::Vec3b>(p.y(), p.x());
    scene.cloud.colors.emplace_back(bgr[2] / 255.f, bgr[1] / 255.f, bgr[0] / 255.f);
  }
  // The colour map's range: the 1st to 99th percentile of the valid readings, so a few far
  // background pixels (walls metres away) do not squeeze the objects into one colour.
  std::vector<uint16_t> valid;
  for (int v = 0; v < f.depthMm.rows; ++v)
    for (int u = 0; u < f.depthMm.cols; ++u)
      if (uint16_t d = f.depthMm.at<uint16_t>(v, u)) valid.push_back(d);
  if (!valid.empty()) {
    auto at = [&](double q) {
      auto it = valid.begin() + static_cast<long>(q * (valid.size() - 1));
      std::nth_element(valid.begin(), it, valid.end());
      return *it / 1000.f;
    };
    scene.depthMinM = at(0.01);
    scene.depthMaxM = std::max(at(0.99), scene.depthMinM + 0.01f);
  }
  if (f.gt) {
    for (const GtObject& g : *f.gt) {
      SceneObject o;
      o.category = g.category;
      o.pose = g.pose;
      o.instanceId = g.instanceId;
      o.model = g.model;
      const std::string meshFile = findInstanceMesh(prefix, g.model);
      if (!meshFile.empty()) o.mesh = readTriangleMesh(meshFile);
      scene.groundTruth.push_back(std::move(o));
    }
  }
  return scene;
}

}  // namespace dtf::viewer

#include "nocs_fixture.h"

#include <map>
#include <memory>
#include <opencv2/core.hpp>

#include "core/io/depth_encoding.h"
#include "core/io/image_file.h"
#include "core/io/meta_file.h"
#include "core/io/nocs_frame_reader.h"

namespace fs = std::filesystem;

namespace dtf::test {

const std::string& nocsSynset(Category c) {
  static const std::map<Category, std::string> synsets = {
      {Category::Bottle, "02876657"}, {Category::Bowl, "02880940"}, {Category::Camera, "02942699"},
      {Category::Can, "02946921"},    {Category::Laptop, "03642806"}, {Category::Mug, "03797390"},
      {Category::Distractor, "00000000"}};
  return synsets.at(c);
}

std::vector<std::string> demoFramePrefixes() {
  std::vector<std::string> out;
  for (int i = 0; i < 4; ++i) out.push_back(std::string(DTF_SOURCE_DIR) + "/assets/demo/clean/000" + std::to_string(i));
  return out;
}

namespace {
cv::Mat threeChannelMask(const cv::Mat& mask) {
  const cv::Mat zeros = cv::Mat::zeros(mask.size(), CV_8UC1);
  cv::Mat out;
  cv::merge(std::vector<cv::Mat>{zeros, zeros, mask}, out);
  return out;
}

void copyFile(const fs::path& from, const fs::path& to) { fs::copy_file(from, to, fs::copy_options::overwrite_existing); }

NocsFrameRef writeStyleFrame(const std::string& sourcePrefix, const fs::path& root, NocsSource source,
                             const std::string& split, const std::string& folder, const std::string& frame) {
  const RgbdFrame f = readNocsFrame(sourcePrefix);
  const bool camera = source == NocsSource::Camera;
  const std::string frameFolder = std::string(camera ? "camera/" : "real/") + split;
  const fs::path dir = root / frameFolder / folder;
  fs::create_directories(dir);
  NocsFrameRef ref;
  ref.id = frameFolder + "/" + folder + "/" + frame;
  ref.prefix = dir / frame;
  ref.source = source;
  const std::string p = ref.prefix.string();
  copyFile(sourcePrefix + "_color.png", p + "_color.png");
  copyFile(sourcePrefix + "_coord.png", p + "_coord.png");
  writePngAtomically(p + "_mask.png", threeChannelMask(f.mask));
  std::vector<MetaEntry> meta = f.meta;
  if (camera)
    for (MetaEntry& e : meta) e.synset = nocsSynset(e.category);
  else
    for (MetaEntry& e : meta) e.synset.clear();
  writeMetaFile(p + "_meta.txt", meta);
  if (camera) {
    const fs::path depthDir = root / ("camera_full_depths/" + split) / folder;
    fs::create_directories(depthDir);
    ref.depthFile = depthDir / (frame + "_composed.png");
    writePngAtomically(ref.depthFile, f.depthMm);
    writePngAtomically(p + "_depth.png",
                       encodeDepthMm(cv::Mat::zeros(f.depthMm.size(), CV_16UC1), DepthEncoding::ThreeChannel));
  } else {
    ref.depthFile = p + "_depth.png";
    writePngAtomically(ref.depthFile, f.depthMm);
  }
  return ref;
}
}  // namespace

NocsFrameRef writeCameraStyleFrame(const std::string& sourcePrefix, const fs::path& root, const std::string& split,
                                   const std::string& folder, const std::string& frame) {
  return writeStyleFrame(sourcePrefix, root, NocsSource::Camera, split, folder, frame);
}

NocsFrameRef writeRealStyleFrame(const std::string& sourcePrefix, const fs::path& root, const std::string& split,
                                 const std::string& scene, const std::string& frame) {
  return writeStyleFrame(sourcePrefix, root, NocsSource::Real, split, scene, frame);
}

CanonicalExtentsLookup extentsFromGt(const std::vector<std::string>& sourcePrefixes) {
  auto table = std::make_shared<std::map<std::string, Eigen::Vector3d>>();
  for (const std::string& prefix : sourcePrefixes) {
    const RgbdFrame f = readNocsFrame(prefix);
    if (!f.gt) continue;
    for (const GtObject& g : *f.gt) (*table)[g.model] = g.pose.size / g.pose.size.norm();
  }
  return [table](const std::string& model) -> std::optional<Eigen::Vector3d> {
    auto it = table->find(model);
    if (it == table->end()) return std::nullopt;
    return it->second;
  };
}

}  // namespace dtf::test

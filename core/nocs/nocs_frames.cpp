#include "core/nocs/nocs_frames.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/geometry/pose_from_nocs.h"
#include "core/io/coord_map.h"
#include "core/io/depth_encoding.h"
#include "core/io/image_file.h"
#include "core/io/meta_file.h"
#include "core/nocs/mug_handle_visibility.h"

namespace dtf {

namespace fs = std::filesystem;

namespace {
bool endsWith(const std::string& s, const std::string& end) {
  return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// "scene_2" before "scene_10": runs of digits compare by value, so ids sort in frame order
// whether or not a folder's number is zero-padded (CAMERA's are, REAL's scene_N are not).
bool naturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      std::string na = a.substr(i, ie - i), nb = b.substr(j, je - j);
      na.erase(0, std::min(na.find_first_not_of('0'), na.size()));
      nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size()));
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;  // equal up to zero padding: any fixed order
}

std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void requireSameSize(const cv::Mat& reference, const cv::Mat& m, const fs::path& referenceFile, const fs::path& file) {
  if (m.size() != reference.size())
    throw InputError(file.string(), "is " + sizeText(m) + " but " + referenceFile.filename().string() + " is " +
                                        sizeText(reference));
}

cv::Mat readColor(const fs::path& file, int* channels) {
  cv::Mat raw = readImageFile(file);
  *channels = raw.channels();
  if (raw.depth() != CV_8U) throw InputError(file.string(), "colour image must be 8-bit");
  cv::Mat bgr;
  if (raw.channels() == 3) bgr = raw;
  else if (raw.channels() == 4) cv::cvtColor(raw, bgr, cv::COLOR_BGRA2BGR);
  else if (raw.channels() == 1) cv::cvtColor(raw, bgr, cv::COLOR_GRAY2BGR);
  else throw InputError(file.string(), "colour image has " + std::to_string(raw.channels()) + " channels");
  return bgr;
}

// The published masks are 3-channel PNGs; the NOCS loader takes imread(...)[:, :, 2].
cv::Mat readMask(const fs::path& file) {
  cv::Mat raw = readImageFile(file);
  if (raw.depth() != CV_8U) throw InputError(file.string(), "mask must be 8-bit (instance id per pixel, 255 = background)");
  if (raw.channels() == 1) return raw;
  if (raw.channels() < 3) throw InputError(file.string(), "mask has " + std::to_string(raw.channels()) + " channels");
  cv::Mat channel;
  cv::extractChannel(raw, channel, 2);
  return channel;
}

std::string objectName(const MetaEntry& e) {
  return "instance " + std::to_string(e.instanceId) + " (" + categoryName(e.category) + ", model " + e.model + ")";
}

struct InstancePixels {
  int count = 0;                          // mask pixels
  Eigen::Vector4i box{1 << 30, 1 << 30, -1, -1};  // y1, x1, y2, x2 (exclusive), as the NOCS code's extract_bboxes
  std::vector<Eigen::Vector3d> nocs, camera;  // pixels with a coord value and a depth reading
};

double boxIou(const Eigen::Vector4i& a, const Eigen::Vector4i& b) {
  const double ih = std::max(0, std::min(a[2], b[2]) - std::max(a[0], b[0]));
  const double iw = std::max(0, std::min(a[3], b[3]) - std::max(a[1], b[1]));
  const double inter = ih * iw;
  const double areaA = double(a[2] - a[0]) * (a[3] - a[1]), areaB = double(b[2] - b[0]) * (b[3] - b[1]);
  const double uni = areaA + areaB - inter;
  return uni > 0 ? inter / uni : 0;
}

// A published object belongs to the mask instance of its class whose box it overlaps this much:
// both boxes come from the same mask, so a true pair overlaps almost exactly.
constexpr double kMinMatchIou = 0.5;
}  // namespace

std::vector<NocsFrameRef> listNocsSplitFrames(const fs::path& root, const NocsSplit& split) {
  const fs::path folder = root / split.frameFolder;
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(folder.string(), "split folder not found (split " + split.name + " lies in ROOT/" +
                                          split.frameFolder + " of the NOCS layout)");
  std::vector<std::string> subfolders;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    std::error_code typeEc;
    if (entry.is_directory(typeEc)) subfolders.push_back(entry.path().filename().string());
  }
  if (ec) throw InputError(folder.string(), "cannot list the folder: " + ec.message());
  const std::string suffix = "_color.png";
  std::vector<NocsFrameRef> refs;
  for (const std::string& sub : subfolders) {
    const fs::path dir = folder / sub;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (!endsWith(name, suffix)) continue;
      const std::string stem = name.substr(0, name.size() - suffix.size());
      NocsFrameRef ref;
      ref.id = split.frameFolder + "/" + sub + "/" + stem;
      ref.prefix = dir / stem;
      ref.source = split.source;
      ref.depthFile = split.source == NocsSource::Camera ? root / split.depthFolder / sub / (stem + "_composed.png")
                                                         : dir / (stem + "_depth.png");
      refs.push_back(std::move(ref));
    }
    if (ec) throw InputError(dir.string(), "cannot list the folder: " + ec.message());
  }
  std::sort(refs.begin(), refs.end(), [](const NocsFrameRef& a, const NocsFrameRef& b) { return naturalLess(a.id, b.id); });
  return refs;
}

NocsFrameResult readPublishedNocsFrame(const NocsFrameRef& ref, const CanonicalExtentsLookup& extents,
                                       const PublishedGtTable* published) {
  NocsFrameResult out;
  RgbdFrame& frame = out.frame;
  frame.prefix = ref.prefix.string();
  const fs::path colorFile = frame.prefix + "_color.png", maskFile = frame.prefix + "_mask.png",
                 coordFile = frame.prefix + "_coord.png", metaFile = frame.prefix + "_meta.txt";

  frame.colorBgr = readColor(colorFile, &frame.colorFileChannels);
  // The published frames carry no intrinsics.json: the camera is the source's (a CAMERA composed
  // depth is 16-bit like REAL's, so the encoding cannot tell them apart).
  const bool camera = ref.source == NocsSource::Camera;
  frame.intrinsics = camera ? CameraIntrinsics::camera25() : CameraIntrinsics::real275();
  frame.intrinsicsSource = {camera ? IntrinsicsSource::Kind::Camera25Default : IntrinsicsSource::Kind::Real275Default, {}};
  if (frame.colorBgr.cols != frame.intrinsics.width || frame.colorBgr.rows != frame.intrinsics.height)
    throw InputError(colorFile.string(), "is " + sizeText(frame.colorBgr) + ", not the 640x480 of the published " +
                                             std::string(camera ? "CAMERA25" : "REAL275") + " frames");

  ImageFormat depthFormat = ImageFormat::Other;
  std::error_code ec;
  if (camera && !fs::exists(ref.depthFile, ec))
    throw InputError(ref.depthFile.string(), "file not found: CAMERA25's depth is the composed depth of "
                                             "camera_full_depths/ (download it beside camera/)");
  const cv::Mat rawDepth = readImageFile(ref.depthFile, &depthFormat);
  if (depthFormat == ImageFormat::Jpeg)
    throw InputError(ref.depthFile.string(), "holds JPEG data: depth must be a lossless PNG");
  frame.depthMm = decodeDepthMm(rawDepth, ref.depthFile.string());
  const cv::Mat saturated = frame.depthMm == 65535;
  frame.saturatedDepthPixels = cv::countNonZero(saturated);
  frame.depthMm.setTo(0, saturated);
  requireSameSize(frame.colorBgr, frame.depthMm, colorFile, ref.depthFile);

  frame.mask = readMask(maskFile);
  requireSameSize(frame.colorBgr, frame.mask, colorFile, maskFile);
  frame.meta = readMetaFile(metaFile);
  const cv::Mat rawCoord = readImageFile(coordFile);
  requireSameSize(frame.colorBgr, rawCoord, colorFile, coordFile);
  frame.coord = decodeCoordMap(rawCoord, frame.mask, coordFile.string());

  // One pass over the pixels: per instance its box, and its (canonical, camera) point pairs.
  std::array<InstancePixels, 256> inst;
  for (int v = 0; v < frame.mask.rows; ++v) {
    const uint8_t* m = frame.mask.ptr<uint8_t>(v);
    const uint16_t* d = frame.depthMm.ptr<uint16_t>(v);
    const cv::Vec3f* c = frame.coord.ptr<cv::Vec3f>(v);
    for (int u = 0; u < frame.mask.cols; ++u) {
      if (m[u] == 255) continue;
      InstancePixels& p = inst[m[u]];
      ++p.count;
      p.box = Eigen::Vector4i(std::min(p.box[0], v), std::min(p.box[1], u), std::max(p.box[2], v + 1), std::max(p.box[3], u + 1));
      if (d[u] == 0 || !std::isfinite(c[u][0])) continue;
      p.nocs.emplace_back(c[u][0], c[u][1], c[u][2]);
      p.camera.push_back(frame.intrinsics.backProject(u, v, d[u] / 1000.0));
    }
  }
  for (int id = 0; id < 255; ++id)
    if (inst[id].count > 0 && !frame.metaFor(id))
      throw InputError(maskFile.string(), "instance id " + std::to_string(id) + " has pixels but no line in " +
                                              metaFile.filename().string());

  // Published objects, matched to the mask instances of their class by box overlap, greedily in
  // order of overlap (each used once).
  const std::vector<PublishedGtObject>* pub = published ? published->find(ref.id) : nullptr;
  std::array<const PublishedGtObject*, 256> pubFor{};
  if (pub) {
    struct Pair { double iou; size_t object; int id; };
    std::vector<Pair> pairs;
    for (size_t k = 0; k < pub->size(); ++k)
      for (const MetaEntry& e : frame.meta)
        if (e.category == (*pub)[k].category && inst[e.instanceId].count > 0) {
          const double iou = boxIou((*pub)[k].bbox, inst[e.instanceId].box);
          if (iou >= kMinMatchIou) pairs.push_back({iou, k, e.instanceId});
        }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
    std::vector<bool> used(pub->size(), false);
    for (const Pair& p : pairs)
      if (!used[p.object] && !pubFor[p.id]) {
        used[p.object] = true;
        pubFor[p.id] = &(*pub)[p.object];
      }
    for (size_t k = 0; k < pub->size(); ++k)
      if (!used[k])
        out.warnings.push_back("published object " + std::to_string(k) + " (" +
                               categoryName((*pub)[k].category) + ") matches no instance of its class in " +
                               maskFile.filename().string());
  }

  std::vector<GtObject> gt;
  for (const MetaEntry& e : frame.meta) {
    const InstancePixels& p = inst[e.instanceId];
    if (p.count == 0) {
      frame.instancesWithoutPixels.push_back(e.instanceId);
      if (e.category != Category::Distractor)
        out.warnings.push_back(objectName(e) + " has no pixel in " + maskFile.filename().string() +
                               ", no ground truth");
      continue;
    }
    if (e.category == Category::Distractor) continue;
    GtObject g;
    g.category = e.category;
    g.instanceId = e.instanceId;
    g.model = e.model;
    if (const PublishedGtObject* o = pubFor[e.instanceId]) {
      g.pose = o->pose();
      g.handleVisible = e.category == Category::Mug ? o->handleVisible : true;
      gt.push_back(std::move(g));
      continue;
    }
    if (pub)
      out.warnings.push_back(objectName(e) + " is not in the published ground truth: pose derived");
    const int valid = static_cast<int>(p.nocs.size());
    if (valid < kMinDerivedPosePixels) {
      out.warnings.push_back(objectName(e) + ": " + std::to_string(valid) + " of " +
                             std::to_string(p.count) + " pixels have a coordinate and a depth reading (at least " +
                             std::to_string(kMinDerivedPosePixels) + " needed), no pose");
      continue;
    }
    const std::optional<Eigen::Vector3d> modelExtents = extents ? extents(e.model) : std::nullopt;
    if (!modelExtents)
      out.warnings.push_back(objectName(e) +
                             ": model extents unknown, size from the visible coordinates (may be too small)");
    RansacOptions ransac;
    ransac.seed = static_cast<uint32_t>(e.instanceId + 1);
    const std::optional<NocsPoseFit> fit = poseFromNocs(p.nocs, p.camera, ransac, modelExtents);
    if (!fit) {
      out.warnings.push_back(objectName(e) + ": no RANSAC consensus between coord and depth over " +
                             std::to_string(valid) + " pixels, no pose");
      continue;
    }
    g.pose = fit->pose;
    if (e.category == Category::Mug) g.handleVisible = mugHandleVisibleFromNocs(p.nocs, fit->pose.size);
    gt.push_back(std::move(g));
  }
  frame.gt = std::move(gt);
  return out;
}

}  // namespace dtf

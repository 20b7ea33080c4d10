#include "core/io/nocs_frame_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/io/coord_map.h"
#include "core/io/depth_encoding.h"
#include "core/io/gt_file.h"
#include "core/io/image_file.h"
#include "core/io/intrinsics_file.h"

namespace dtf {

namespace fs = std::filesystem;

namespace {
std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

// A frame this small cannot hold an object (the detector asks for more: DetectorModel::detect).
constexpr int kMinFrameSide = 8;

cv::Mat readColor(const std::string& file, int* channels) {
  cv::Mat raw = readImageFile(file);
  *channels = raw.channels();
  if (raw.cols < kMinFrameSide || raw.rows < kMinFrameSide)
    throw InputError(file, "image is " + sizeText(raw) + "; a frame must be at least " + std::to_string(kMinFrameSide) +
                               "x" + std::to_string(kMinFrameSide) + " pixels");
  if (raw.depth() != CV_8U)
    throw InputError(file, "colour image must be 8-bit, got " + std::string(raw.depth() == CV_16U ? "16-bit" : "non-8-bit"));
  cv::Mat bgr;
  if (raw.channels() == 3) bgr = raw;
  else if (raw.channels() == 4) cv::cvtColor(raw, bgr, cv::COLOR_BGRA2BGR);
  else if (raw.channels() == 1) cv::cvtColor(raw, bgr, cv::COLOR_GRAY2BGR);
  else throw InputError(file, "colour image has " + std::to_string(raw.channels()) + " channels");
  return bgr;
}

cv::Mat readMask(const std::string& file) {
  cv::Mat raw = readImageFile(file);
  if (raw.depth() != CV_8U) throw InputError(file, "mask must be 8-bit (instance id per pixel, 255 = background)");
  if (raw.channels() == 1) return raw;
  if (raw.channels() < 3) throw InputError(file, "mask has " + std::to_string(raw.channels()) + " channels");
  cv::Mat channel;
  cv::extractChannel(raw, channel, 2);  // what the NOCS loader takes: imread(...)[:, :, 2]
  return channel;
}

void requireSameSize(const cv::Mat& reference, const cv::Mat& m, const std::string& referenceFile, const std::string& file) {
  if (m.size() != reference.size())
    throw InputError(file, "is " + sizeText(m) + " but " + fs::path(referenceFile).filename().string() + " is " +
                               sizeText(reference));
}

// Every mask id must be described by meta.txt; meta ids without pixels are only recorded.
void checkMaskAgainstMeta(RgbdFrame& frame, const std::string& maskFile, const std::string& metaFile) {
  std::array<bool, 256> present{};
  for (int v = 0; v < frame.mask.rows; ++v) {
    const uint8_t* row = frame.mask.ptr<uint8_t>(v);
    for (int u = 0; u < frame.mask.cols; ++u) present[row[u]] = true;
  }
  for (int id = 0; id < 255; ++id)
    if (present[id] && !frame.metaFor(id))
      throw InputError(maskFile, "instance id " + std::to_string(id) + " has pixels but no line in " +
                                     fs::path(metaFile).filename().string());
  for (const MetaEntry& e : frame.meta)
    if (!present[e.instanceId]) frame.instancesWithoutPixels.push_back(e.instanceId);
}

void resolveIntrinsics(RgbdFrame& frame, const std::string& depthFile, DepthEncoding encoding,
                       const std::optional<std::array<double, 4>>& pinhole) {
  if (pinhole) {
    const auto& [fx, fy, cx, cy] = *pinhole;
    frame.intrinsics = {fx, fy, cx, cy, frame.colorBgr.cols, frame.colorBgr.rows};
    frame.intrinsicsSource = {IntrinsicsSource::Kind::CommandLine, {}};
    validateIntrinsics(frame.intrinsics, "--intrinsics");
    return;
  }
  fs::path folder = fs::path(frame.prefix).parent_path();
  fs::path file = findIntrinsicsFile(folder);
  if (!file.empty()) {
    frame.intrinsics = readIntrinsicsFile(file);
    frame.intrinsicsSource = {IntrinsicsSource::Kind::File, file};
    if (frame.intrinsics.width != frame.colorBgr.cols || frame.intrinsics.height != frame.colorBgr.rows)
      throw InputError(file.string(), "is for " + std::to_string(frame.intrinsics.width) + "x" +
                                          std::to_string(frame.intrinsics.height) + " images but " + frame.prefix +
                                          " is " + sizeText(frame.colorBgr));
    return;
  }
  bool camera = encoding == DepthEncoding::ThreeChannel;
  frame.intrinsics = camera ? CameraIntrinsics::camera25() : CameraIntrinsics::real275();
  frame.intrinsicsSource = {camera ? IntrinsicsSource::Kind::Camera25Default : IntrinsicsSource::Kind::Real275Default, {}};
  if (frame.colorBgr.cols != frame.intrinsics.width || frame.colorBgr.rows != frame.intrinsics.height)
    throw InputError(depthFile, "no intrinsics.json in " + (folder.empty() ? std::string(".") : folder.string()) +
                                    " or above, and the images are " + sizeText(frame.colorBgr) +
                                    ", not the 640x480 of the NOCS default cameras: write an intrinsics.json "
                                    "{\"fx\", \"fy\", \"cx\", \"cy\", \"width\", \"height\"}");
}
// Stored units -> millimetres. 65535 ("no reading") was taken out before, so it cannot become a
// distance; a reading that does not fit 16 bits after the conversion is out of range, a hole too.
void convertDepthUnits(cv::Mat& depthMm, double unitsPerMetre) {
  if (unitsPerMetre == 1000) return;
  cv::Mat scaled;
  depthMm.convertTo(scaled, CV_32F, 1000.0 / unitsPerMetre);
  cv::Mat out;
  scaled.convertTo(out, CV_16U);  // rounds to nearest, saturates at 65535
  out.setTo(0, scaled >= 65534.5f);
  depthMm = out;
}

bool fileIsThere(const std::string& file) {
  std::error_code ec;
  // A broken link counts: it is meant to be there, and reading it says what is wrong.
  return fs::exists(fs::symlink_status(file, ec));
}

// With Auto: whether the frame has annotations to read; one of mask and meta without the other is
// an error naming the missing one.
bool hasAnnotations(const std::string& maskFile, const std::string& metaFile) {
  const bool mask = fileIsThere(maskFile), meta = fileIsThere(metaFile);
  if (mask && !meta)
    throw InputError(metaFile, "file not found (" + fs::path(maskFile).filename().string() +
                                   " is there: a mask needs its meta.txt; remove the mask to read the frame "
                                   "without annotations)");
  if (meta && !mask)
    throw InputError(maskFile, "file not found (" + fs::path(metaFile).filename().string() +
                                   " is there: meta.txt needs its mask; remove the meta.txt to read the frame "
                                   "without annotations)");
  return mask;
}
}  // namespace

std::string colorFileOf(const std::string& prefix) {
  const std::string png = prefix + "_color.png";
  if (fileIsThere(png)) return png;
  for (const char* ext : {"_color.jpg", "_color.jpeg"})
    if (fileIsThere(prefix + ext)) return prefix + ext;
  return png;
}

RgbdFrame readNocsFrame(const std::string& prefix, const FrameReadOptions& options) {
  std::error_code ec;
  if (!prefix.empty() && fs::is_directory(prefix, ec))
    throw InputError(prefix, "is a folder; a frame is named by its prefix DIR/NNNN (for DIR/NNNN_color.png, "
                             "DIR/NNNN_depth.png, ...)");
  RgbdFrame frame;
  frame.prefix = prefix;
  if (options.colorFile.empty() != options.depthFile.empty())
    throw InputError(options.colorFile.empty() ? options.depthFile : options.colorFile,
                     "a colour file and a depth file are named together (--color FILE --depth FILE), or neither");
  if (!(std::isfinite(options.depthUnitsPerMetre) && options.depthUnitsPerMetre > 0))
    throw InputError("--depth-scale", "must be a positive number of depth units per metre (1000: millimetres), got " +
                                          std::to_string(options.depthUnitsPerMetre));
  const std::string colorFile = options.colorFile.empty() ? colorFileOf(prefix) : options.colorFile,
                    depthFile = options.depthFile.empty() ? prefix + "_depth.png" : options.depthFile,
                    maskFile = prefix + "_mask.png", coordFile = prefix + "_coord.png",
                    metaFile = prefix + "_meta.txt", gtFile = prefix + "_gt.json";

  frame.colorFile = colorFile;
  frame.depthFile = depthFile;
  frame.colorBgr = readColor(colorFile, &frame.colorFileChannels);
  ImageFormat depthFormat = ImageFormat::Other;
  cv::Mat rawDepth = readImageFile(depthFile, &depthFormat);
  // Lossy compression scrambles both encodings (a changed high byte is metres off), so a JPEG,
  // whatever its name, is a photo or a ruined depth map.
  if (depthFormat == ImageFormat::Jpeg)
    throw InputError(depthFile, "holds JPEG data: depth must be a lossless PNG (16-bit millimetres, or CAMERA's "
                                "3-channel encoding), and JPEG compression destroys depth values");
  DepthEncoding encoding = detectDepthEncoding(rawDepth, depthFile);
  frame.depthMm = decodeDepthMm(rawDepth, depthFile);
  const cv::Mat saturated = frame.depthMm == 65535;
  frame.saturatedDepthPixels = cv::countNonZero(saturated);
  frame.depthMm.setTo(0, saturated);
  convertDepthUnits(frame.depthMm, options.depthUnitsPerMetre);
  requireSameSize(frame.colorBgr, frame.depthMm, colorFile, depthFile);
  resolveIntrinsics(frame, depthFile, encoding, options.pinhole);
  if (options.annotations == FrameAnnotations::None) return frame;
  if (options.annotations == FrameAnnotations::Auto && !hasAnnotations(maskFile, metaFile)) return frame;

  frame.mask = readMask(maskFile);
  requireSameSize(frame.colorBgr, frame.mask, colorFile, maskFile);
  frame.meta = readMetaFile(metaFile);
  checkMaskAgainstMeta(frame, maskFile, metaFile);

  if (fs::exists(coordFile)) {
    cv::Mat rawCoord = readImageFile(coordFile);
    requireSameSize(frame.colorBgr, rawCoord, colorFile, coordFile);
    frame.coord = decodeCoordMap(rawCoord, frame.mask, coordFile);
  }
  if (fs::exists(gtFile)) {
    frame.gt = readGtFile(gtFile);
    for (size_t i = 0; i < frame.gt->size(); ++i) {
      int id = (*frame.gt)[i].instanceId;
      if (id < 0) continue;
      const std::string where = gtFile + " object " + std::to_string(i);
      const MetaEntry* entry = frame.metaFor(id);
      if (!entry) throw InputError(where, "instance_id " + std::to_string(id) + " is not in " + fs::path(metaFile).filename().string());
      if (entry->category != (*frame.gt)[i].category)
        throw InputError(where, "category " + categoryName((*frame.gt)[i].category) + " but " +
                                    fs::path(metaFile).filename().string() + " says " + categoryName(entry->category));
    }
  }
  return frame;
}

std::vector<std::string> listNocsFrames(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "not a folder");
  const std::string depthSuffix = "_depth.png";
  auto endsWith = [](const std::string& name, const std::string& end) {
    return name.size() > end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0;
  };
  std::vector<std::string> prefixes, depthPrefixes;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string name = entry.path().filename().string();
    for (const std::string suffix : {"_color.png", "_color.jpg", "_color.jpeg"})
      if (endsWith(name, suffix)) prefixes.push_back((dir / name.substr(0, name.size() - suffix.size())).string());
    if (endsWith(name, depthSuffix))
      depthPrefixes.push_back((dir / name.substr(0, name.size() - depthSuffix.size())).string());
  }
  if (ec) throw InputError(dir.string(), "cannot list the folder: " + ec.message());
  std::sort(prefixes.begin(), prefixes.end());
  prefixes.erase(std::unique(prefixes.begin(), prefixes.end()), prefixes.end());  // NNNN_color.png and .jpg
  // A frame whose colour image is missing would otherwise drop out of a data set without a word.
  for (const std::string& p : depthPrefixes)
    if (!std::binary_search(prefixes.begin(), prefixes.end(), p))
      throw InputError(p + "_color.png", "file not found (" + fs::path(p).filename().string() +
                                             "_depth.png is there: a frame without its colour image)");
  return prefixes;
}

}  // namespace dtf

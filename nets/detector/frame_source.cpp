#include "nets/detector/frame_source.h"

#include <stdexcept>

#include "core/common/error.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::nets {

std::vector<std::shared_ptr<const DetectorFrame>> InMemoryFrameSource::frames(const std::vector<size_t>& indices) {
  std::vector<std::shared_ptr<const DetectorFrame>> out;
  out.reserve(indices.size());
  // Non-owning pointers: the caller's vector holds the frames.
  for (size_t i : indices) out.emplace_back(std::shared_ptr<const DetectorFrame>(), &frames_.at(i));
  return out;
}

StreamedFrameSource::StreamedFrameSource(const std::filesystem::path& sceneDir, const DetectorConfig& config,
                                         const FieldCodeTable* codes, int maxFrames)
    : prefixes_(listNocsFrames(sceneDir)), config_(config), codes_(codes) {
  if (maxFrames > 0 && static_cast<int>(prefixes_.size()) > maxFrames) prefixes_.resize(maxFrames);
  if (prefixes_.empty()) throw InputError(sceneDir.string(), "no frames (NNNN_color.png) in this folder");
}

StreamedFrameSource::~StreamedFrameSource() {
  // A prefetch still reading is waited for (the future's destructor would too); its error, if any,
  // is of no interest once training has ended.
  if (pending_.valid()) try {
      pending_.get();
    } catch (...) {
    }
}

std::vector<std::shared_ptr<const DetectorFrame>> StreamedFrameSource::load(const std::vector<size_t>& indices) const {
  std::vector<std::shared_ptr<const DetectorFrame>> out;
  out.reserve(indices.size());
  for (size_t i : indices)
    out.push_back(std::make_shared<const DetectorFrame>(makeDetectorFrame(readNocsFrame(prefixes_.at(i)), config_, codes_)));
  return out;
}

std::vector<std::shared_ptr<const DetectorFrame>> StreamedFrameSource::frames(const std::vector<size_t>& indices) {
  if (pending_.valid()) {
    const bool hit = pendingIndices_ == indices;
    auto ready = pending_.get();  // rethrows the background read's InputError
    if (hit) return ready;
  }
  return load(indices);
}

void StreamedFrameSource::prefetch(const std::vector<size_t>& indices) {
  if (pending_.valid()) pending_.wait();  // one batch in flight at most: memory stays two batches
  pendingIndices_ = indices;
  pending_ = std::async(std::launch::async, [this, indices] { return load(indices); });
}

FrameHolding parseFrameHolding(const std::string& text) {
  if (text == "memory") return FrameHolding::Memory;
  if (text == "stream") return FrameHolding::Stream;
  if (text == "auto") return FrameHolding::Auto;
  throw std::invalid_argument("frames must be memory, stream or auto, not '" + text + "'");
}

size_t preparedFrameBytes(const DetectorConfig& config) {
  // colour 3 bytes, depth 2, foreground 1 per input pixel; the instances' few floats are negligible.
  return size_t(config.inputWidth) * size_t(config.inputHeight) * 6;
}

bool streamFrames(FrameHolding holding, size_t frameCount, const DetectorConfig& config) {
  if (holding != FrameHolding::Auto) return holding == FrameHolding::Stream;
  return frameCount * preparedFrameBytes(config) > kInMemoryFrameBytesLimit;
}

}  // namespace dtf::nets

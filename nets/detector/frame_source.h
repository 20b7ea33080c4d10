// Where the detector trainer takes its frames from, by index: a vector already in memory, or a
// scene folder read from disk batch by batch (a set of 275,000 frames does not fit in memory; the
// streamed source keeps only the frames' prefixes and the batches in flight, so its memory does not
// grow with the number of frames). Both give the same DetectorFrame for the same index, so a
// training run gives the same losses and weights from either.
#pragma once
#include <cstddef>
#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "nets/detector/config.h"
#include "nets/detector/dataset.h"

namespace dtf::nets {

class DetectorFrameSource {
 public:
  virtual ~DetectorFrameSource() = default;
  virtual size_t size() const = 0;
  // The frames of `indices`, in that order (an index may repeat). Throws InputError naming the file
  // of a frame that cannot be read.
  virtual std::vector<std::shared_ptr<const DetectorFrame>> frames(const std::vector<size_t>& indices) = 0;
  // A hint that `indices` are asked for next: a streamed source starts reading them in the
  // background. The default does nothing.
  virtual void prefetch(const std::vector<size_t>&) {}
};

// Frames held by the caller (they must outlive the source).
class InMemoryFrameSource : public DetectorFrameSource {
 public:
  explicit InMemoryFrameSource(const std::vector<DetectorFrame>& frames) : frames_(frames) {}
  size_t size() const override { return frames_.size(); }
  std::vector<std::shared_ptr<const DetectorFrame>> frames(const std::vector<size_t>& indices) override;

 private:
  const std::vector<DetectorFrame>& frames_;
};

// The frames of a scene folder, read and prepared (makeDetectorFrame) when a batch asks for them;
// with prefetch(), the next batch is read by one background thread while the current one trains.
class StreamedFrameSource : public DetectorFrameSource {
 public:
  // Lists the folder once (listNocsFrames; maxFrames > 0: the first ones only). `codes` may be null
  // and must outlive the source. Throws InputError when the folder has no frames.
  StreamedFrameSource(const std::filesystem::path& sceneDir, const DetectorConfig& config, const FieldCodeTable* codes,
                      int maxFrames = 0);
  ~StreamedFrameSource() override;
  size_t size() const override { return prefixes_.size(); }
  const std::vector<std::string>& prefixes() const { return prefixes_; }
  std::vector<std::shared_ptr<const DetectorFrame>> frames(const std::vector<size_t>& indices) override;
  void prefetch(const std::vector<size_t>& indices) override;

 private:
  std::vector<std::shared_ptr<const DetectorFrame>> load(const std::vector<size_t>& indices) const;

  std::vector<std::string> prefixes_;
  DetectorConfig config_;
  const FieldCodeTable* codes_;
  std::vector<size_t> pendingIndices_;
  std::future<std::vector<std::shared_ptr<const DetectorFrame>>> pending_;
};

// How `dtf train detector` holds its frames: "memory", "stream", or "auto" (stream when the frames
// prepared at the config's input size would take more than kInMemoryFrameBytesLimit).
enum class FrameHolding { Memory, Stream, Auto };
FrameHolding parseFrameHolding(const std::string& text);  // throws std::invalid_argument
inline constexpr size_t kInMemoryFrameBytesLimit = size_t(4) << 30;
// The bytes one frame takes in memory once prepared (colour, depth, foreground at the input size).
size_t preparedFrameBytes(const DetectorConfig& config);
bool streamFrames(FrameHolding holding, size_t frameCount, const DetectorConfig& config);

}  // namespace dtf::nets

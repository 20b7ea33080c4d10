// Small pictures of frames' colour images for the file browser, decoded on a worker thread so
// that listing a folder of large frames never holds the frame loop; the GL upload of a decoded
// one (a few kilobytes) happens in get(), on the thread that draws. Headless runs decode in
// get() itself, so a picture shows the same thumbnails every time.
#pragma once
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <set>
#include <string>
#include <thread>

#include "app/viewer/image_texture.h"

namespace dtf::viewer {

class ThumbnailCache {
 public:
  explicit ThumbnailCache(int maxSide = 64) : maxSide_(maxSide) {}
  ~ThumbnailCache();
  ThumbnailCache(const ThumbnailCache&) = delete;
  ThumbnailCache& operator=(const ThumbnailCache&) = delete;

  // The thumbnail of `file` when it is ready, else null (it is queued; an unreadable file stays
  // null). synchronous: decode it now. Needs the GL context current.
  const ImageTexture* get(const std::string& file, bool synchronous);
  // Frees the textures (with the GL context still current) and forgets the queue.
  void clear();

  // `file`'s colour image shrunk to at most maxSide pixels a side (BGR); empty when unreadable.
  static cv::Mat decode(const std::string& file, int maxSide);

 private:
  void work();

  const int maxSide_;
  std::map<std::string, std::unique_ptr<ImageTexture>> textures_;  // drawing thread only
  std::set<std::string> failed_;                                     // drawing thread only
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::string> queue_;             // under mutex_
  std::set<std::string> queued_;              // under mutex_
  std::map<std::string, cv::Mat> decoded_;    // under mutex_
  bool stop_ = false;                         // under mutex_
  std::thread worker_;                        // started by the first asynchronous get()
};

}  // namespace dtf::viewer

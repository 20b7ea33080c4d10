#include "app/viewer/thumbnail_cache.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/io/image_file.h"

namespace dtf::viewer {

ThumbnailCache::~ThumbnailCache() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

cv::Mat ThumbnailCache::decode(const std::string& file, int maxSide) {
  cv::Mat image;
  try {
    image = readImageFile(file);
  } catch (const std::exception&) {
    return {};  // the browser lists the frame anyway; opening it names what is wrong
  }
  if (image.empty() || image.depth() != CV_8U) return {};
  cv::Mat bgr;
  if (image.channels() == 1) cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else if (image.channels() == 4) cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  else if (image.channels() == 3) bgr = image;
  else return {};
  const double scale = static_cast<double>(maxSide) / std::max(bgr.cols, bgr.rows);
  if (scale >= 1.0) return bgr.clone();
  cv::Mat small;
  cv::resize(bgr, small, cv::Size(std::max(1, static_cast<int>(bgr.cols * scale + 0.5)), std::max(1, static_cast<int>(bgr.rows * scale + 0.5))),
             0, 0, cv::INTER_AREA);
  return small;
}

const ImageTexture* ThumbnailCache::get(const std::string& file, bool synchronous) {
  if (auto it = textures_.find(file); it != textures_.end()) return it->second.get();
  if (failed_.count(file)) return nullptr;
  cv::Mat picture;
  bool ready = false;
  if (synchronous) {
    picture = decode(file, maxSide_);
    ready = true;
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = decoded_.find(file); it != decoded_.end()) {
      picture = std::move(it->second);
      decoded_.erase(it);
      ready = true;
    } else if (queued_.insert(file).second) {
      queue_.push_back(file);
      if (!worker_.joinable()) worker_ = std::thread(&ThumbnailCache::work, this);
      wake_.notify_one();
    }
  }
  if (!ready) return nullptr;
  if (picture.empty()) {
    failed_.insert(file);
    return nullptr;
  }
  auto texture = std::make_unique<ImageTexture>();
  texture->upload(picture);
  return (textures_[file] = std::move(texture)).get();
}

void ThumbnailCache::clear() {
  textures_.clear();
  failed_.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.clear();
  queued_.clear();
  decoded_.clear();
}

void ThumbnailCache::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    const std::string file = queue_.front();
    queue_.pop_front();
    lock.unlock();
    cv::Mat picture = decode(file, maxSide_);
    lock.lock();
    // A clear() while decoding forgot the request: the picture would never be asked for.
    if (queued_.erase(file)) decoded_[file] = std::move(picture);
  }
}

}  // namespace dtf::viewer

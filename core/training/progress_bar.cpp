#include "core/training/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <ostream>

namespace dtf {

TrainingProgressBar::TrainingProgressBar(std::string label, int total, std::ostream& out, Clock clock, Style style)
    : label_(std::move(label)), total_(std::max(1, total)), out_(out), clock_(std::move(clock)) {
  if (!clock_) clock_ = [] { return std::chrono::steady_clock::now(); };
  if (style == Style::Auto) {
    const int fd = &out == &std::cout ? STDOUT_FILENO : &out == &std::cerr ? STDERR_FILENO : -1;
    lines_ = fd >= 0 && !::isatty(fd);
  } else {
    lines_ = style == Style::Lines;
  }
}

TrainingProgressBar::~TrainingProgressBar() { endLine(); }

void TrainingProgressBar::endLine() {
  if (!lineOpen_) return;
  lineOpen_ = false;
  out_ << "\n" << std::flush;
}

void TrainingProgressBar::update(int done, const std::string& suffix) {
  auto now = clock_();
  if (firstDone_ < 0) {
    firstDone_ = done, firstTime_ = now;
    // A log's first line comes after kLineSeconds, when there is a rate for the ETA.
    if (lines_) lastDraw_ = now, drawn_ = true;
  }
  const auto interval = lines_ ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(kLineSeconds))
                               : std::chrono::steady_clock::duration(std::chrono::milliseconds(100));
  // The last step is left to finish(): a log would otherwise get the final line twice.
  if (drawn_ && now - lastDraw_ < interval && (lines_ || done < total_)) return;
  if (lines_ && done >= total_) return;
  lastDraw_ = now;
  drawn_ = true;
  draw(done, suffix);
}

void TrainingProgressBar::finish(const std::string& suffix) {
  draw(total_, suffix);
  if (!lines_) out_ << "\n" << std::flush;
  lineOpen_ = false;
}

std::string TrainingProgressBar::eta(int done) const {
  if (done >= total_) return "0:00";
  // Until two updates have been seen there is no rate to extrapolate from.
  if (firstDone_ < 0 || done <= firstDone_) return "--:--";
  double elapsed = std::chrono::duration<double>(clock_() - firstTime_).count();
  double seconds = elapsed * (total_ - done) / (done - firstDone_);
  int s = static_cast<int>(seconds + 0.5);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(text, sizeof text, "%d:%02d", s / 60, s % 60);
  return text;
}

void TrainingProgressBar::draw(int done, const std::string& suffix) {
  if (lines_) {
    out_ << label_ << " " << done << "/" << total_ << " (" << static_cast<int>(100.0 * done / total_) << "%) " << suffix
         << (suffix.empty() ? "" : " ") << "ETA " << eta(done) << std::endl;
    return;
  }
  lineOpen_ = true;
  const int width = 30;
  int filled = static_cast<int>(static_cast<double>(done) / total_ * width);
  out_ << "\r" << label_ << " [" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
       << total_ << " " << suffix << " ETA " << eta(done) << "   " << std::flush;
}

}  // namespace dtf

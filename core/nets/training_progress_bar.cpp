#include "core/nets/training_progress_bar.h"

#include <cstdio>
#include <ostream>

namespace dtf::nets {

TrainingProgressBar::TrainingProgressBar(std::string label, int total, std::ostream& out)
    : label_(std::move(label)), total_(std::max(1, total)), out_(out), start_(std::chrono::steady_clock::now()) {}

void TrainingProgressBar::update(int done, const std::string& suffix) {
  auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100) && done < total_) return;
  lastDraw_ = now;
  drawn_ = true;
  draw(done, suffix);
}

void TrainingProgressBar::finish(const std::string& suffix) {
  draw(total_, suffix);
  out_ << "\n" << std::flush;
}

void TrainingProgressBar::draw(int done, const std::string& suffix) {
  const int width = 30;
  int filled = static_cast<int>(static_cast<double>(done) / total_ * width);
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double eta = done > 0 ? elapsed * (total_ - done) / done : 0;
  char time[32];
  std::snprintf(time, sizeof time, "%d:%02d", static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
  out_ << "\r" << label_ << " [" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
       << total_ << " " << suffix << " ETA " << time << "   " << std::flush;
}

}  // namespace dtf::nets

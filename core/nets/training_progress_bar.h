// A one-line terminal progress bar for long training and evaluation loops ("stage 1 [#####   ]
// 512/3000 loss 0.0123 130k pts/s ETA 3:12"), redrawn in place with '\r' at most ~10 times a
// second so it costs nothing next to the work it reports on.
#pragma once
#include <chrono>
#include <iosfwd>
#include <string>

namespace dtf::nets {

class TrainingProgressBar {
 public:
  TrainingProgressBar(std::string label, int total, std::ostream& out);
  // done of total, with a free-form suffix (loss, throughput).
  void update(int done, const std::string& suffix = "");
  // Draws the final state and ends the line.
  void finish(const std::string& suffix = "");

 private:
  void draw(int done, const std::string& suffix);
  std::string label_;
  int total_;
  std::ostream& out_;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  bool drawn_ = false;
};

}  // namespace dtf::nets

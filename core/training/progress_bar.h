// A one-line terminal progress bar for long training and evaluation loops ("stage 1 [#####   ]
// 512/3000 loss 0.0123 130k pts/s ETA 3:12"), redrawn in place with '\r' at most ~10 times a
// second so it costs nothing next to the work it reports on. Written to std::cout or std::cerr
// when that is not a terminal (a log file, CI), it prints a whole line every few seconds instead
// ("stage 1 512/3000 (17%) loss 0.0123 ETA 3:12"), so logs get progress without '\r' redraws.
#pragma once
#include <chrono>
#include <functional>
#include <iosfwd>
#include <string>

namespace dtf {

class TrainingProgressBar {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  // Auto: Lines for std::cout or std::cerr when their file descriptor is not a terminal, else
  // Redraw (any other stream, e.g. a test's ostringstream).
  enum class Style { Auto, Redraw, Lines };
  // The clock is injectable so the ETA can be tested without waiting; it defaults to steady_clock.
  TrainingProgressBar(std::string label, int total, std::ostream& out, Clock clock = nullptr,
                      Style style = Style::Auto);
  // Ends a redrawn line that finish() did not (a loop left by an exception or an interrupt), so
  // that what is printed next starts on a line of its own.
  ~TrainingProgressBar();
  void endLine();
  // The seconds between two lines in the Lines style.
  static constexpr double kLineSeconds = 5.0;
  // done of total, with a free-form suffix (loss, throughput).
  void update(int done, const std::string& suffix = "");
  // Draws the final state and ends the line.
  void finish(const std::string& suffix = "");

 private:
  void draw(int done, const std::string& suffix);
  std::string eta(int done) const;
  std::string label_;
  int total_;
  std::ostream& out_;
  Clock clock_;
  bool lines_ = false;
  bool lineOpen_ = false;  // a redrawn line not ended yet
  std::chrono::steady_clock::time_point lastDraw_;
  // The rate is measured from the first update, not from construction: a resumed run starts at
  // its checkpoint's step, and counting those steps as done in this run's time made the ETA of a
  // run resumed at step 200 of 4500 read 7 minutes instead of 55.
  std::chrono::steady_clock::time_point firstTime_;
  int firstDone_ = -1;
  bool drawn_ = false;
};

}  // namespace dtf

// The progress bar in a log (stdout or stderr not a terminal): whole lines every few seconds with
// an ETA instead of '\r' redraws, so a CI log of a long command shows progress without a flood.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/training/progress_bar.h"

namespace {

using dtf::TrainingProgressBar;
using namespace std::chrono_literals;

TEST(TrainingProgressLines, ALineEveryFewSecondsWithAnEtaAndNoCarriageReturns) {
  auto now = std::chrono::steady_clock::time_point{};
  std::ostringstream out;
  TrainingProgressBar bar("frames", 100, out, [&] { return now; }, TrainingProgressBar::Style::Lines);
  bar.update(0);
  for (int done = 1; done <= 30; ++done) {
    now += 1s;  // one frame a second
    bar.update(done, "2 frames/s");
  }
  bar.finish("done");
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  // A line at 5 s, 10 s, ... 30 s, then the final one.
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 7) << text;
  EXPECT_NE(text.find("frames 5/100 (5%) 2 frames/s ETA 1:35\n"), std::string::npos) << text;
  EXPECT_NE(text.find("frames 100/100 (100%) done ETA 0:00\n"), std::string::npos) << text;
}

TEST(TrainingProgressLines, ARedrawnLineLeftUnfinishedIsEndedSoTheNextMessageStartsALine) {
  std::ostringstream out;
  {
    TrainingProgressBar bar("stage 1", 300, out, nullptr, TrainingProgressBar::Style::Redraw);
    bar.update(37, "loss 0.1");
  }  // left by an exception or an interrupt
  out << "dtf: interrupted";
  EXPECT_NE(out.str().find("\ndtf: interrupted"), std::string::npos) << out.str();
}

}  // namespace

#include "core/training/progress_bar.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

using dtf::TrainingProgressBar;
using namespace std::chrono_literals;

// The text after the last "ETA " of what the bar drew last.
std::string lastEta(const std::ostringstream& out) {
  std::string s = out.str();
  size_t at = s.rfind("ETA ");
  if (at == std::string::npos) return "";
  std::string rest = s.substr(at + 4);
  return rest.substr(0, rest.find(' '));
}

TEST(TrainingProgressBar, AResumedRunEstimatesFromItsOwnStepsNotTheCheckpointed) {
  auto now = std::chrono::steady_clock::time_point{};
  std::ostringstream out;
  TrainingProgressBar bar("detector", 4500, out, [&] { return now; });
  bar.update(201);  // first step after resuming at 200
  EXPECT_EQ(lastEta(out), "--:--");
  // 100 steps in 80 s: 0.8 s a step, 4199 steps to go -> 3359 s = 55:59.
  now += 80s;
  bar.update(301);
  EXPECT_EQ(lastEta(out), "55:59");
}

TEST(TrainingProgressBar, ShowsHoursAndFinishesAtZero) {
  auto now = std::chrono::steady_clock::time_point{};
  std::ostringstream out;
  TrainingProgressBar bar("pose", 10000, out, [&] { return now; });
  bar.update(0);
  now += 10s;
  bar.update(10);  // 1 s a step, 9990 to go
  EXPECT_EQ(lastEta(out), "2:46:30");
  bar.finish("done");
  EXPECT_EQ(lastEta(out), "0:00");
  EXPECT_NE(out.str().find("10000/10000 done"), std::string::npos);
}

}  // namespace

// The input queue's trickle: every press and release of a key or button shows in some frame,
// however many events arrive between two frames.
#include "render/input_queue.h"

#include <gtest/gtest.h>

#include <map>

namespace dtf::render {
namespace {

InputEvent key(int code, bool down) {
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.code = code;
  e.down = down;
  return e;
}
InputEvent button(int code, bool down) {
  InputEvent e = key(code, down);
  e.kind = InputEvent::Kind::MouseButton;
  return e;
}
InputEvent move(float x, float y) {
  InputEvent e;
  e.kind = InputEvent::Kind::MousePos;
  e.x = x;
  e.y = y;
  return e;
}
InputEvent character(int c) {
  InputEvent e;
  e.kind = InputEvent::Kind::Char;
  e.code = c;
  return e;
}

// Steps frames as the backend does (state after each frame's events) and counts, per key, the
// frames in which it went from up to down: what ImGui::IsKeyPressed(key, false) reports.
std::map<int, int> pressesSeen(InputQueue& queue, int* frames) {
  std::map<int, bool> down;
  std::map<int, int> presses;
  *frames = 0;
  while (!queue.empty()) {
    std::map<int, bool> before = down;
    for (const InputEvent& e : queue.takeFrame())
      if (e.kind == InputEvent::Kind::Key) down[e.code] = e.down;
    for (auto [k, d] : down)
      if (d && !before[k]) ++presses[k];
    ++*frames;
  }
  return presses;
}

TEST(InputQueue, ATapBetweenTwoFramesIsPressedForOneFrame) {
  InputQueue queue;
  queue.push(key('D', true));
  queue.push(key('D', false));
  std::vector<InputEvent> first = queue.takeFrame();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(first[0].down);
  std::vector<InputEvent> second = queue.takeFrame();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_FALSE(second[0].down);
  EXPECT_TRUE(queue.empty());
}

TEST(InputQueue, EveryTapOfManyCountsOnce) {
  InputQueue queue;
  for (int i = 0; i < 3; ++i) {
    queue.push(key('G', true));
    queue.push(key('G', false));
  }
  queue.push(key('E', true));
  queue.push(key('E', false));
  int frames = 0;
  std::map<int, int> presses = pressesSeen(queue, &frames);
  EXPECT_EQ(presses['G'], 3);
  EXPECT_EQ(presses['E'], 1);
  EXPECT_LE(frames, 7);  // G down | G up, G down | ... | E up: no frame is wasted either
}

TEST(InputQueue, ModifierAndKeyArriveInOneFrameInOrder) {
  // ctrl-Z: ctrl and Z go down in the same frame (so Z is seen with ctrl held), Z's release waits.
  const int ctrl = 341, z = 'Z';
  InputQueue queue;
  for (InputEvent e : {key(ctrl, true), key(z, true), key(z, false), key(ctrl, false)}) queue.push(e);
  std::vector<InputEvent> first = queue.takeFrame();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].code, ctrl);
  EXPECT_EQ(first[1].code, z);
  std::vector<InputEvent> second = queue.takeFrame();
  ASSERT_EQ(second.size(), 2u);
  EXPECT_FALSE(second[0].down);
  EXPECT_FALSE(second[1].down);
}

TEST(InputQueue, AClickHappensWhereThePointerWasPressed) {
  // The pointer jumps in, presses, moves on and releases, all between two frames: the press frame
  // ends at the press (the pointer at the press position), the motion and release come after.
  InputQueue queue;
  for (InputEvent e : {move(10, 10), move(300, 200), button(0, true), move(320, 210), button(0, false)}) queue.push(e);
  std::vector<InputEvent> first = queue.takeFrame();
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[1].x, 300.f);
  EXPECT_EQ(first[2].kind, InputEvent::Kind::MouseButton);
  std::vector<InputEvent> second = queue.takeFrame();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].x, 320.f);
  std::vector<InputEvent> third = queue.takeFrame();
  ASSERT_EQ(third.size(), 1u);
  EXPECT_FALSE(third[0].down);
}

TEST(InputQueue, ADragEndsWithTheButtonStillDownAtItsLastPosition) {
  // A slider dragged and let go between two frames: the moves show with the button down, the
  // release in a frame after them (else the slider never sees the last position).
  InputQueue queue;
  for (InputEvent e : {button(0, true), move(110, 50), move(150, 50), button(0, false)}) queue.push(e);
  EXPECT_EQ(queue.takeFrame().size(), 1u);
  std::vector<InputEvent> moves = queue.takeFrame();
  ASSERT_EQ(moves.size(), 2u);
  EXPECT_EQ(moves[1].x, 150.f);
  std::vector<InputEvent> release = queue.takeFrame();
  ASSERT_EQ(release.size(), 1u);
  EXPECT_FALSE(release[0].down);
}

TEST(InputQueue, TypedTextKeepsItsOrder) {
  InputQueue queue;
  for (int c : {'a', 'b', 'a'}) {
    queue.push(key(c - 32, true));
    queue.push(character(c));
    queue.push(key(c - 32, false));
  }
  std::string text;
  while (!queue.empty())
    for (const InputEvent& e : queue.takeFrame())
      if (e.kind == InputEvent::Kind::Char) text += static_cast<char>(e.code);
  EXPECT_EQ(text, "aba");
}

}  // namespace
}  // namespace dtf::render

// The 3D view's mouse gestures from ImGui's io, stepped without a window: a click does not orbit,
// a drag orbits by the motion since the press, a double click is timed by its events.
#include "app/viewer/pointer_gesture.h"

#include <gtest/gtest.h>
#include <imgui.h>

namespace dtf::viewer {
namespace {

class PointerGestureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    io.DeltaTime = 1.f / 5.f;  // a slow machine
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // NewFrame needs a built font atlas
  }
  void TearDown() override { ImGui::DestroyContext(context_); }

  // One frame with the pointer at (x, y) and the left button `down`; `fed`: the window events.
  void frame(float x, float y, bool down, const std::vector<render::InputEvent>& fed = {}) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    trackPointer(gesture_, io, fed);
    if (panel_) {  // a panel over the top-left 300 x 300
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(300, 300));
      ImGui::Begin("panel");
      ImGui::End();
    }
    ImGui::EndFrame();
  }
  static render::InputEvent press(double seconds) {
    render::InputEvent e;
    e.kind = render::InputEvent::Kind::MouseButton;
    e.down = true;
    e.seconds = seconds;
    return e;
  }

  ImGuiContext* context_ = nullptr;
  PointerGesture gesture_;
  bool panel_ = false;
};

TEST_F(PointerGestureTest, AClickArrivingFromElsewhereDoesNotOrbit) {
  frame(10, 10, false);
  frame(400, 300, true);  // the pointer jumps and presses in one frame
  // ImGui's own delta holds the whole jump: orbiting by it was the bug.
  EXPECT_NEAR(ImGui::GetIO().MouseDelta.x, 390.f, 1e-3f);
  EXPECT_EQ(gesture_.orbitX, 0.f);
  EXPECT_EQ(gesture_.orbitY, 0.f);
  EXPECT_FALSE(gesture_.clicked);
  frame(402, 301, true);  // within the slop: still a click
  EXPECT_EQ(gesture_.orbitX, 0.f);
  frame(402, 301, false);
  EXPECT_TRUE(gesture_.clicked);
  EXPECT_EQ(gesture_.clickX, 400.f);
  EXPECT_EQ(gesture_.clickY, 300.f);
  EXPECT_EQ(gesture_.clicks, 1);
  frame(402, 301, false);
  EXPECT_FALSE(gesture_.clicked);  // once
}

TEST_F(PointerGestureTest, ADragOrbitsByTheMotionSinceThePress) {
  frame(0, 0, false);
  frame(100, 100, true);
  frame(110, 104, true);  // beyond the slop: the whole motion since the press
  EXPECT_EQ(gesture_.orbitX, 10.f);
  EXPECT_EQ(gesture_.orbitY, 4.f);
  frame(115, 104, true);
  EXPECT_EQ(gesture_.orbitX, 5.f);
  EXPECT_EQ(gesture_.orbitY, 0.f);
  frame(115, 104, false);
  EXPECT_FALSE(gesture_.clicked);  // a drag is not a click
  EXPECT_EQ(gesture_.clicks, 0);
}

TEST_F(PointerGestureTest, ADoubleClickIsTimedByItsEventsNotByFrames) {
  // At 5 frames a second the two presses are four frames apart, 0.8 s of frame time; their
  // events are 0.15 s apart.
  frame(200, 200, false);
  frame(200, 200, true, {press(10.0)});
  frame(200, 200, false);
  EXPECT_TRUE(gesture_.clicked);
  EXPECT_FALSE(gesture_.doubleClicked);
  frame(200, 200, true, {press(10.15)});
  frame(200, 200, false);
  EXPECT_TRUE(gesture_.clicked);
  EXPECT_TRUE(gesture_.doubleClicked);
  // A click long after is a single one again.
  frame(200, 200, true, {press(12.0)});
  frame(200, 200, false);
  EXPECT_TRUE(gesture_.clicked);
  EXPECT_FALSE(gesture_.doubleClicked);
}

TEST_F(PointerGestureTest, APressOverAPanelIsThePanels) {
  panel_ = true;
  frame(0, 0, false);
  frame(50, 50, false);  // hovering the panel
  frame(50, 50, true);
  EXPECT_TRUE(ImGui::GetIO().WantCaptureMouse);
  frame(200, 200, true);
  EXPECT_EQ(gesture_.orbitX, 0.f);
  frame(200, 200, false);
  EXPECT_FALSE(gesture_.clicked);
}

}  // namespace
}  // namespace dtf::viewer

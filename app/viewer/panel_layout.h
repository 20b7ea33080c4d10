// Where the viewer's panels go, computed from the window size each frame so that they fit any
// window from 800x600 up without overlapping: a left column (Scene, Frame, Latent code, Export)
// and a right column (Image, Interpolation, Objects) over the 3D view. Each column stacks its
// open panels top-down; a panel takes the height its content needs, at most what is left above
// the minimum heights of the open panels below it, and scrolls beyond that. CPU only: the panels
// ask it for their slot before ImGui::Begin and report their height after drawing
// (panel_window.h), and the tests check the geometry without a picture.
#pragma once
#include <array>

namespace dtf::viewer {

// In column order, left column first: the order the app draws them in.
enum class PanelId { Scene, Frame, Editor, Export, Image, Interpolation, Objects };
constexpr int kPanelCount = 7;

struct PanelSlot {
  float x = 0, y = 0, width = 0;
  float maxHeight = 0;  // taller content scrolls
};

class PanelLayout {
 public:
  // On (the default) the panels are placed every frame; off (a panel was dragged, or View >
  // Arrange panels unticked) they stay where the user put them.
  bool arrange = true;
  // The UI scale (high-DPI, --ui-scale): widths, margins and minimum heights are multiplied by it,
  // as ImGui's font and style are.
  float scale = 1.f;

  // Starts a frame: the window size, the height of the menu bar above the columns, and which
  // panels will be drawn this frame.
  void beginFrame(float width, float height, float menuHeight, const std::array<bool, kPanelCount>& open);
  // The slot of panel p: its column's next free y and the height left for it there.
  PanelSlot slot(PanelId p) const;
  // Panel p was drawn `height` pixels tall (collapsed: its title bar): the panels below follow it.
  void placed(PanelId p, float height);

  float leftWidth() const { return leftWidth_; }
  float rightWidth() const { return rightWidth_; }
  float rightX() const { return width_ - margin_ - rightWidth_; }
  // The band between the columns, where the 3D view is not covered.
  float centreLeft() const { return 2 * margin_ + leftWidth_; }
  float centreRight() const { return rightX() - margin_; }
  // The middle of what the open panels leave of the window's width (the shape view centres its
  // shape there); the window's middle before the first frame.
  float freeCentreX() const;
  float top() const { return top_; }
  float width() const { return width_; }
  float bottom() const { return height_ - margin_; }

  // The height kept free for each open panel below the one being placed (its title bar and
  // first rows), so that a tall panel above cannot push it off the window.
  static float minHeight(PanelId p);
  static bool inLeftColumn(PanelId p) { return static_cast<int>(p) < static_cast<int>(PanelId::Image); }

 private:
  float width_ = 0, height_ = 0, top_ = 0, margin_ = 8;
  float leftWidth_ = 0, rightWidth_ = 0;
  std::array<bool, kPanelCount> open_{};
  float nextY_[2] = {0, 0};  // per column
};

}  // namespace dtf::viewer

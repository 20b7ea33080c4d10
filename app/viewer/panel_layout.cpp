#include "app/viewer/panel_layout.h"

#include <algorithm>

namespace dtf::viewer {
namespace {
int column(PanelId p) { return PanelLayout::inLeftColumn(p) ? 0 : 1; }
}  // namespace

float PanelLayout::minHeight(PanelId p) {
  switch (p) {
    case PanelId::Scene: return 60;
    case PanelId::Frame: return 90;
    case PanelId::Editor: return 120;
    case PanelId::Export: return 110;
    case PanelId::Image: return 150;
    case PanelId::Interpolation: return 120;
    case PanelId::Objects: return 160;
  }
  return 60;
}

void PanelLayout::beginFrame(float width, float height, float menuHeight, const std::array<bool, kPanelCount>& open) {
  width_ = width;
  height_ = height;
  open_ = open;
  margin_ = 8 * scale;
  top_ = menuHeight + margin_;
  // The left column holds checkboxes and short text; the right one the picture and the object
  // tables, whose seven columns need about 340 px. Both grow with the window, to a point.
  leftWidth_ = std::clamp(0.22f * width, 260.f * scale, 340.f * scale);
  rightWidth_ = std::clamp(0.34f * width, 340.f * scale, 560.f * scale);
  const float room = width - 3 * margin_;
  if (leftWidth_ + rightWidth_ > room) {  // under 800 px wide: both shrink alike
    const float s = std::max(room, 0.f) / (leftWidth_ + rightWidth_);
    leftWidth_ *= s;
    rightWidth_ *= s;
  }
  nextY_[0] = nextY_[1] = top_;
}

PanelSlot PanelLayout::slot(PanelId p) const {
  const int c = column(p);
  PanelSlot s;
  s.x = c == 0 ? margin_ : rightX();
  s.width = c == 0 ? leftWidth_ : rightWidth_;
  s.y = nextY_[c];
  float reserved = 0;
  for (int q = static_cast<int>(p) + 1; q < kPanelCount; ++q)
    if (open_[static_cast<size_t>(q)] && column(static_cast<PanelId>(q)) == c) reserved += minHeight(static_cast<PanelId>(q)) * scale + margin_;
  s.maxHeight = std::max(bottom() - s.y - reserved, 40.f * scale);
  return s;
}

float PanelLayout::freeCentreX() const {
  bool left = false, right = false;
  for (int p = 0; p < kPanelCount; ++p)
    if (open_[static_cast<size_t>(p)]) (inLeftColumn(static_cast<PanelId>(p)) ? left : right) = true;
  return 0.5f * ((left ? centreLeft() : 0.f) + (right ? centreRight() : width_));
}

void PanelLayout::placed(PanelId p, float height) {
  const int c = column(p);
  nextY_[c] = std::max(nextY_[c], slot(p).y + height + margin_);
}

}  // namespace dtf::viewer

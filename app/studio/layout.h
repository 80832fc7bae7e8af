// The studio's fixed arrangement (ImGui 1.86 has no docking): the Scene fills what a side
// area (right) and a bottom area leave, each area a tab bar of panels, the areas resized by
// splitters. Which area holds which panels in which order, which show, where the splitters
// are and which tabs are selected persist as text (the default is shipped the same way, as
// assets/layout-default.txt); a text from an older or broken file falls back to the default.
// No ImGui here.
#pragma once

#include <string>
#include <vector>

namespace gdch::studio {

/// A rectangle in window pixels, y down.
struct LayoutRect {
  float x = 0, y = 0, w = 0, h = 0;
};

enum class PanelArea { kSide, kBottom };

/// One panel: its name (the tab's label), where it lives and whether it shows.
struct PanelSlot {
  std::string name;
  PanelArea area = PanelArea::kSide;
  bool visible = true;
};

/// Where the Scene and the two areas are this frame (an area with no visible panel has zero
/// size and the Scene takes its room).
struct LayoutRects {
  LayoutRect scene, side, bottom;
  /// The splitters' grab strips: between Scene and side, and above the bottom area.
  LayoutRect side_splitter, bottom_splitter;
};

class Layout {
 public:
  /// Width of a splitter's strip [px].
  static constexpr float kSplitter_px = 6.0f;
  /// The built-in default: Inspector, Game and Road at the side; Tree, Beliefs, History,
  /// Utilities, Sweep and Population at the bottom; every panel shown; the side 30 % of the width, the
  /// bottom 30 % of the height.
  Layout();
  /// The layout a text describes; `fallback` when the text is empty, of another version or
  /// broken in any line (an unknown panel, a panel listed twice, a fraction out of range).
  /// Lines: `side=P,...` and `bottom=P,...` (the areas' panels in tab order; both or neither;
  /// a panel they leave out joins the end of its area in `fallback`), `hidden=P` (every panel not named shows), `side_fraction=F`, `bottom_fraction=F`, `side_tab=P`,
  /// `bottom_tab=P`, `ui_scale=S`, comments after `#`; the other settings a text leaves
  /// out are `fallback`'s.
  static Layout Parse(const std::string& text, const Layout& fallback = Layout());
  /// Parse's reading: true with `out` when the text is a layout (what it leaves out taken
  /// from `base`), false when it is empty, of another version or broken.
  static bool TryParse(const std::string& text, const Layout& base, Layout* out);
  std::string Serialize() const;

  /// The rectangles for a window of `width` x `height` px whose top `top` px are the menu
  /// bar. Fractions are clamped so that the Scene and each shown area keep a usable size.
  LayoutRects Arrange(float width, float height, float top) const;

  const std::vector<PanelSlot>& panels() const { return panels_; }
  /// The panels of an area in tab order, visible ones only.
  std::vector<std::string> VisibleIn(PanelArea area) const;
  bool visible(const std::string& panel) const;
  /// Shows or hides a panel (an unknown name does nothing).
  void SetVisible(const std::string& panel, bool visible);
  /// Shows a panel and selects its tab (the caller's tab bar reads and clears the request).
  void Show(const std::string& panel);
  /// Moves a panel to the end of the other area's tabs, shown and selected there.
  void MoveToOtherArea(const std::string& panel);
  /// The area a panel is in (kSide for an unknown name).
  PanelArea AreaOf(const std::string& panel) const;
  /// The tab a bar should select this frame ("" none), cleared once read.
  std::string TakeSelectRequest(PanelArea area);
  /// The selected tab of each area, as the tab bar reports it (kept in the saved layout).
  std::string selected[2];

  /// The interface's size: text and widgets scaled by this (View > Text size), 0.75 to 2.5;
  /// 0 until chosen (the studio then starts at the monitor's content scale).
  float ui_scale = 0.0f;
  static constexpr float kMinUiScale = 0.75f, kMaxUiScale = 2.5f;

  /// Splitter positions: the side area's share of the width, the bottom's of the height
  /// below the menu bar.
  float side_fraction = 0.30f;
  float bottom_fraction = 0.30f;
  /// Moves a splitter by a mouse drag of `delta_px` (positive: right / down) in a window of
  /// the given size.
  void DragSideSplitter(float delta_px, float width);
  void DragBottomSplitter(float delta_px, float height_below_menu);

 private:
  std::vector<PanelSlot> panels_;
  std::string select_request_[2];
};

}  // namespace gdch::studio

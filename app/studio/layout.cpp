#include "app/studio/layout.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace gdch::studio {

namespace {

// the first line of a saved layout; a file of another version is not read
constexpr const char* kHeader = "gdch-studio layout 1";
// the smallest share an area or the Scene keeps
constexpr float kMinFraction = 0.12f, kMaxFraction = 0.70f;

int AreaIndex(PanelArea a) { return a == PanelArea::kSide ? 0 : 1; }

bool ParseFraction(const std::string& text, float* out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end || !(v >= kMinFraction && v <= kMaxFraction)) return false;
  *out = static_cast<float>(v);
  return true;
}

}  // namespace

Layout::Layout() {
  for (const char* p : {"Inspector", "Game", "Road"}) panels_.push_back({p, PanelArea::kSide, true});
  for (const char* p : {"Tree", "Beliefs", "History", "Utilities", "Sweep"})
    panels_.push_back({p, PanelArea::kBottom, true});
}

Layout Layout::Parse(const std::string& text) {
  Layout out;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return Layout();
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) return Layout();
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "side_fraction") {
      if (!ParseFraction(value, &out.side_fraction)) return Layout();
    } else if (key == "bottom_fraction") {
      if (!ParseFraction(value, &out.bottom_fraction)) return Layout();
    } else if (key == "ui_scale") {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end || !(v >= kMinUiScale && v <= kMaxUiScale)) return Layout();
      out.ui_scale = static_cast<float>(v);
    } else if (key == "hidden") {
      if (std::none_of(out.panels_.begin(), out.panels_.end(), [&](const PanelSlot& p) { return p.name == value; }))
        return Layout();
      out.SetVisible(value, false);
    } else if (key == "side_tab" || key == "bottom_tab") {
      out.selected[key == "side_tab" ? 0 : 1] = value;
    } else {
      return Layout();
    }
  }
  return out;
}

std::string Layout::Serialize() const {
  std::ostringstream out;
  out << kHeader << "\n"
      << "side_fraction=" << side_fraction << "\n"
      << "bottom_fraction=" << bottom_fraction << "\n";
  if (ui_scale > 0.0f) out << "ui_scale=" << ui_scale << "\n";
  for (const PanelSlot& p : panels_)
    if (!p.visible) out << "hidden=" << p.name << "\n";
  if (!selected[0].empty()) out << "side_tab=" << selected[0] << "\n";
  if (!selected[1].empty()) out << "bottom_tab=" << selected[1] << "\n";
  return out.str();
}

LayoutRects Layout::Arrange(float width, float height, float top) const {
  LayoutRects r;
  const float below = std::max(0.0f, height - top);
  const bool side = !VisibleIn(PanelArea::kSide).empty(), bottom = !VisibleIn(PanelArea::kBottom).empty();
  const float side_w = side ? std::clamp(side_fraction, kMinFraction, kMaxFraction) * width : 0.0f;
  const float bottom_h = bottom ? std::clamp(bottom_fraction, kMinFraction, kMaxFraction) * below : 0.0f;
  const float gap_x = side ? kSplitter_px : 0.0f, gap_y = bottom ? kSplitter_px : 0.0f;
  const float left_w = std::max(0.0f, width - side_w - gap_x);
  // the side runs the full height; the bottom spans the Scene's width
  r.scene = {0, top, left_w, std::max(0.0f, below - bottom_h - gap_y)};
  r.bottom = {0, top + r.scene.h + gap_y, left_w, bottom_h};
  r.side = {left_w + gap_x, top, side_w, below};
  r.side_splitter = {left_w, top, gap_x, below};
  r.bottom_splitter = {0, top + r.scene.h, left_w, gap_y};
  return r;
}

std::vector<std::string> Layout::VisibleIn(PanelArea area) const {
  std::vector<std::string> out;
  for (const PanelSlot& p : panels_)
    if (p.area == area && p.visible) out.push_back(p.name);
  return out;
}

bool Layout::visible(const std::string& panel) const {
  for (const PanelSlot& p : panels_)
    if (p.name == panel) return p.visible;
  return false;
}

void Layout::SetVisible(const std::string& panel, bool visible) {
  for (PanelSlot& p : panels_)
    if (p.name == panel) p.visible = visible;
}

void Layout::Show(const std::string& panel) {
  for (PanelSlot& p : panels_)
    if (p.name == panel) {
      p.visible = true;
      select_request_[AreaIndex(p.area)] = panel;
    }
}

std::string Layout::TakeSelectRequest(PanelArea area) {
  std::string out;
  std::swap(out, select_request_[AreaIndex(area)]);
  return out;
}

void Layout::DragSideSplitter(float delta_px, float width) {
  if (width <= 0) return;
  side_fraction = std::clamp(side_fraction - delta_px / width, kMinFraction, kMaxFraction);
}

void Layout::DragBottomSplitter(float delta_px, float height_below_menu) {
  if (height_below_menu <= 0) return;
  bottom_fraction = std::clamp(bottom_fraction - delta_px / height_below_menu, kMinFraction, kMaxFraction);
}

}  // namespace gdch::studio

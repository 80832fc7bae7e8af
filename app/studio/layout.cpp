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
  for (const char* p : {"Tree", "Beliefs", "History", "Utilities", "Sweep", "Population"})
    panels_.push_back({p, PanelArea::kBottom, true});
}

namespace {

// "A,B,C" -> {A, B, C} (an empty list for "")
std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

// the areas' panels from `side=` and `bottom=` lists: each listed panel known and listed
// once; a known panel the lists leave out (a layout saved before the panel existed) is added
// at the end of its area in `known`
bool ArrangePanels(const std::vector<PanelSlot>& known, const std::vector<std::string> lists[2],
                   std::vector<PanelSlot>* out) {
  std::vector<PanelSlot> arranged;
  for (int a = 0; a < 2; ++a)
    for (const std::string& name : lists[a]) {
      const auto it = std::find_if(known.begin(), known.end(), [&](const PanelSlot& p) { return p.name == name; });
      const bool twice = std::any_of(arranged.begin(), arranged.end(), [&](const PanelSlot& p) { return p.name == name; });
      if (it == known.end() || twice) return false;
      arranged.push_back({name, a == 0 ? PanelArea::kSide : PanelArea::kBottom, it->visible});
    }
  for (const PanelSlot& k : known)
    if (std::none_of(arranged.begin(), arranged.end(), [&](const PanelSlot& p) { return p.name == k.name; }))
      arranged.push_back(k);
  *out = arranged;
  return true;
}

}  // namespace

bool Layout::TryParse(const std::string& text, const Layout& base, Layout* result) {
  Layout out = base;
  for (PanelSlot& p : out.panels_) p.visible = true;  // hidden= lines say which are not
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return false;
  std::vector<std::string> lists[2];
  bool listed[2] = {false, false};
  std::vector<std::string> hidden;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) return false;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "side_fraction") {
      if (!ParseFraction(value, &out.side_fraction)) return false;
    } else if (key == "bottom_fraction") {
      if (!ParseFraction(value, &out.bottom_fraction)) return false;
    } else if (key == "ui_scale") {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end || !(v >= kMinUiScale && v <= kMaxUiScale)) return false;
      out.ui_scale = static_cast<float>(v);
    } else if (key == "side" || key == "bottom") {
      const int a = key == "side" ? 0 : 1;
      if (listed[a]) return false;
      listed[a] = true;
      lists[a] = SplitList(value);
    } else if (key == "hidden") {
      if (std::none_of(out.panels_.begin(), out.panels_.end(), [&](const PanelSlot& p) { return p.name == value; }))
        return false;
      hidden.push_back(value);
    } else if (key == "side_tab" || key == "bottom_tab") {
      out.selected[key == "side_tab" ? 0 : 1] = value;
    } else {
      return false;
    }
  }
  if (listed[0] != listed[1]) return false;
  if (listed[0] && !ArrangePanels(out.panels_, lists, &out.panels_)) return false;
  // every panel the text does not hide shows
  for (const std::string& name : hidden) out.SetVisible(name, false);
  *result = out;
  return true;
}

Layout Layout::Parse(const std::string& text, const Layout& fallback) {
  Layout out;
  return TryParse(text, fallback, &out) ? out : fallback;
}

std::string Layout::Serialize() const {
  std::ostringstream out;
  out << kHeader << "\n";
  for (PanelArea area : {PanelArea::kSide, PanelArea::kBottom}) {
    out << (area == PanelArea::kSide ? "side=" : "bottom=");
    const char* sep = "";
    for (const PanelSlot& p : panels_)
      if (p.area == area) {
        out << sep << p.name;
        sep = ",";
      }
    out << "\n";
  }
  out << "side_fraction=" << side_fraction << "\n"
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

void Layout::MoveToOtherArea(const std::string& panel) {
  const auto it = std::find_if(panels_.begin(), panels_.end(), [&](const PanelSlot& p) { return p.name == panel; });
  if (it == panels_.end()) return;
  PanelSlot moved = *it;
  panels_.erase(it);
  moved.area = moved.area == PanelArea::kSide ? PanelArea::kBottom : PanelArea::kSide;
  // after the last panel of its new area, so that it is that area's last tab
  auto at = panels_.end();
  for (auto p = panels_.begin(); p != panels_.end(); ++p)
    if (p->area == moved.area) at = p + 1;
  panels_.insert(at, moved);
  Show(panel);
}

PanelArea Layout::AreaOf(const std::string& panel) const {
  for (const PanelSlot& p : panels_)
    if (p.name == panel) return p.area;
  return PanelArea::kSide;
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

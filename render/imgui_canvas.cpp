#include "render/imgui_canvas.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace gdch::render {
namespace {

ImU32 Col(Color c) { return IM_COL32(c.r, c.g, c.b, c.a); }
ImVec2 V(const Vec2& p) { return ImVec2(static_cast<float>(p.x()), static_cast<float>(p.y())); }

double Area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += Cross(p[j], p[i]);
  return 0.5 * a;
}

bool Inside(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return Cross(b - a, p - a) >= 0 && Cross(c - b, p - b) >= 0 && Cross(a - c, p - c) >= 0;
}

}  // namespace

std::vector<int> TriangulatePolygon(const std::vector<Vec2>& poly) {
  std::vector<int> idx, out;
  if (poly.size() < 3) return out;
  for (size_t i = 0; i < poly.size(); ++i) idx.push_back(static_cast<int>(i));
  if (Area(poly) < 0) std::reverse(idx.begin(), idx.end());  // counter-clockwise
  size_t guard = 0;
  while (idx.size() > 3 && guard++ < 4 * poly.size() * poly.size()) {
    bool clipped = false;
    for (size_t k = 0; k < idx.size(); ++k) {
      const int a = idx[(k + idx.size() - 1) % idx.size()], b = idx[k], c = idx[(k + 1) % idx.size()];
      if (Cross(poly[b] - poly[a], poly[c] - poly[b]) <= 0) continue;  // reflex
      bool ear = true;
      for (int q : idx)
        if (q != a && q != b && q != c && Inside(poly[q], poly[a], poly[b], poly[c])) {
          ear = false;
          break;
        }
      if (!ear) continue;
      out.insert(out.end(), {a, b, c});
      idx.erase(idx.begin() + static_cast<long>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate input: give up on the rest
  }
  if (idx.size() == 3) out.insert(out.end(), {idx[0], idx[1], idx[2]});
  return out;
}

void ImGuiCanvas::Polyline(const std::vector<Vec2>& px, Color color, double width, bool closed) {
  std::vector<ImVec2> pts;
  for (const Vec2& p : px) pts.push_back(V(p));
  list_->AddPolyline(pts.data(), static_cast<int>(pts.size()), Col(color), closed ? ImDrawFlags_Closed : ImDrawFlags_None,
                     static_cast<float>(width));
}

namespace {

bool Convex(const std::vector<Vec2>& p) {
  int sign = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double c = Cross(p[(i + 1) % p.size()] - p[i], p[(i + 2) % p.size()] - p[(i + 1) % p.size()]);
    if (std::abs(c) < 1e-12) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

}  // namespace

void ImGuiCanvas::Polygon(const std::vector<Vec2>& px, Color color) {
  // convex polygons in one piece: triangles would show anti-aliasing seams along diagonals
  if (Convex(px)) {
    std::vector<ImVec2> pts;
    for (const Vec2& p : px) pts.push_back(V(p));
    list_->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), Col(color));
    return;
  }
  const std::vector<int> tri = TriangulatePolygon(px);
  for (size_t k = 0; k + 2 < tri.size(); k += 3)
    list_->AddTriangleFilled(V(px[tri[k]]), V(px[tri[k + 1]]), V(px[tri[k + 2]]), Col(color));
}

void ImGuiCanvas::Disc(const Vec2& c, double r, Color color) { list_->AddCircleFilled(V(c), static_cast<float>(r), Col(color), 16); }

void ImGuiCanvas::Text(const Vec2& p, const std::string& text, Color color, double size, bool align_right) {
  ImVec2 at = V(p);
  if (align_right) at.x -= ImGui::GetFont()->CalcTextSizeA(static_cast<float>(size), FLT_MAX, 0.0f, text.c_str()).x;
  list_->AddText(ImGui::GetFont(), static_cast<float>(size), at, Col(color), text.c_str());
}

}  // namespace gdch::render

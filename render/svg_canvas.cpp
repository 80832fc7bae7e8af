#include "render/svg_canvas.h"

#include <cstdio>

namespace gdch::render {
namespace {

std::string Rgb(Color c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "rgb(%d,%d,%d)", c.r, c.g, c.b);
  return buf;
}

std::string Opacity(Color c, const char* what) {
  if (c.a == 255) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, " %s-opacity=\"%.3f\"", what, c.a / 255.0);
  return buf;
}

std::string Points(const std::vector<Vec2>& px) {
  std::string s;
  char buf[48];
  for (const Vec2& p : px) {
    std::snprintf(buf, sizeof buf, "%s%.2f,%.2f", s.empty() ? "" : " ", p.x(), p.y());
    s += buf;
  }
  return s;
}

std::string Escape(const std::string& t) {
  std::string s;
  for (char c : t) {
    if (c == '<') s += "&lt;";
    else if (c == '>') s += "&gt;";
    else if (c == '&') s += "&amp;";
    else if (c == '"') s += "&quot;";
    else s += c;
  }
  return s;
}

}  // namespace

SvgCanvas::SvgCanvas(int w, int h, Color background) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "viewBox=\"0 0 %d %d\">\n<rect class=\"background\" width=\"%d\" height=\"%d\" fill=\"%s\"/>\n",
                w, h, w, h, w, h, Rgb(background).c_str());
  out_ = buf;
}

std::string SvgCanvas::Attributes() const {
  if (tag_.empty()) return "";
  const std::string kind = tag_.substr(0, tag_.find(':'));
  return " class=\"" + Escape(kind) + "\" data-tag=\"" + Escape(tag_) + "\"";
}

void SvgCanvas::Polyline(const std::vector<Vec2>& px, Color c, double width, bool closed) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", width);
  out_ += std::string(closed ? "<polygon" : "<polyline") + Attributes() + " points=\"" + Points(px) + "\" fill=\"none\" stroke=\"" +
          Rgb(c) + "\"" + Opacity(c, "stroke") + " stroke-width=\"" + buf + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void SvgCanvas::Polygon(const std::vector<Vec2>& px, Color c) {
  out_ += "<polygon" + Attributes() + " points=\"" + Points(px) + "\" fill=\"" + Rgb(c) + "\"" + Opacity(c, "fill") + "/>\n";
}

void SvgCanvas::Disc(const Vec2& p, double r, Color c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", p.x(), p.y(), r);
  out_ += "<circle" + Attributes() + buf + " fill=\"" + Rgb(c) + "\"" + Opacity(c, "fill") + "/>\n";
}

void SvgCanvas::Text(const Vec2& p, const std::string& text, Color c, double size, bool align_right) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " x=\"%.2f\" y=\"%.2f\" font-size=\"%.1f\" font-family=\"DejaVu Sans, Verdana, sans-serif\"%s",
                p.x(), p.y() + size * 0.8, size, align_right ? " text-anchor=\"end\"" : "");
  out_ += "<text" + Attributes() + buf + " fill=\"" + Rgb(c) + "\">" + Escape(text) + "</text>\n";
}

std::string SvgCanvas::Finish() { return out_ + "</svg>\n"; }

}  // namespace gdch::render

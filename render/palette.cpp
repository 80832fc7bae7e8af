#include "render/palette.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "render/assets.h"

namespace gdch::render {

namespace {

// the named colours, in the order PaletteText writes them
struct NamedColor {
  const char* name;
  Color Palette::*field;
};
constexpr NamedColor kNamed[] = {
    {"background", &Palette::background}, {"lane_surface", &Palette::lane_surface},
    {"lane_marking", &Palette::lane_marking}, {"stop_line", &Palette::stop_line},
    {"box_outline", &Palette::box_outline}, {"wait", &Palette::wait},
    {"proceed", &Palette::proceed}, {"crash", &Palette::crash}, {"text", &Palette::text},
    {"path_guide", &Palette::path_guide}, {"grid", &Palette::grid}, {"panel", &Palette::panel},
    {"panel_edge", &Palette::panel_edge}};

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// "#rrggbb" or "#rrggbbaa"
bool ParseHexColor(const std::string& v, Color* out) {
  if ((v.size() != 7 && v.size() != 9) || v[0] != '#') return false;
  uint8_t c[4] = {0, 0, 0, 255};
  for (size_t k = 0; 1 + 2 * k < v.size(); ++k) {
    const int hi = HexDigit(v[1 + 2 * k]), lo = HexDigit(v[2 + 2 * k]);
    if (hi < 0 || lo < 0) return false;
    c[k] = static_cast<uint8_t>(16 * hi + lo);
  }
  *out = {c[0], c[1], c[2], c[3]};
  return true;
}

std::string HexColor(const Color& c) {
  char buf[16];
  if (c.a == 255)
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  else
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x%02x", c.r, c.g, c.b, c.a);
  return buf;
}

std::string KnownNames() {
  std::string out;
  for (const NamedColor& n : kNamed) out += std::string(n.name) + ", ";
  return out + "faint_alpha, vehicle";
}

}  // namespace

std::vector<Color> DefaultVehicleColors() {
  return {Color{0, 158, 115, 255}, Color{204, 121, 167, 255}, Color{86, 60, 140, 255}, Color{230, 159, 0, 255},
          Color{86, 180, 233, 255}, Color{140, 86, 75, 255},  Color{120, 120, 0, 255},  Color{0, 90, 90, 255}};
}

bool Palette::operator==(const Palette& o) const {
  for (const NamedColor& n : kNamed)
    if (this->*n.field != o.*n.field) return false;
  return faint_alpha == o.faint_alpha && vehicles == o.vehicles;
}

bool ParsePalette(const std::string& text, Palette* out, std::string* error) {
  Palette p;
  std::vector<Color> vehicles;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fail = [&](const std::string& what) {
      *error = "line " + std::to_string(number) + ": " + what;
      return false;
    };
    const size_t eq = t.find('=');
    if (eq == std::string::npos) return fail("expected `name = #rrggbb`, found \"" + t + "\"");
    const std::string name = Trim(t.substr(0, eq)), value = Trim(t.substr(eq + 1));
    if (name == "faint_alpha") {
      char* end = nullptr;
      const long a = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end || a < 0 || a > 255)
        return fail("faint_alpha must be an integer from 0 to 255, found \"" + value + "\"");
      p.faint_alpha = static_cast<uint8_t>(a);
      continue;
    }
    Color c;
    if (!ParseHexColor(value, &c))
      return fail(name + ": expected a colour #rrggbb or #rrggbbaa, found \"" + value + "\"");
    if (name == "vehicle") {
      vehicles.push_back(c);
      continue;
    }
    bool known = false;
    for (const NamedColor& n : kNamed)
      if (name == n.name) {
        p.*n.field = c;
        known = true;
      }
    if (!known) return fail("unknown name \"" + name + "\" (known: " + KnownNames() + ")");
  }
  if (!vehicles.empty()) p.vehicles = vehicles;
  *out = p;
  return true;
}

bool LoadPaletteFile(const std::string& path, Palette* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot be read";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string why;
  if (ParsePalette(text.str(), out, &why)) return true;
  // "line N: ..." -> "PATH:N: ..."
  *error = path + ":" + (why.rfind("line ", 0) == 0 ? why.substr(5) : why);
  return false;
}

Palette AssetPalette(std::string* warning) {
  warning->clear();
  const std::string path = AssetPalettePath();
  Palette p;
  if (!FileReadable(path)) return p;
  std::string error;
  if (LoadPaletteFile(path, &p, &error)) return p;
  *warning = error + "; using the built-in colours";
  return Palette();
}

std::string PaletteText(const Palette& p) {
  std::string out;
  for (const NamedColor& n : kNamed) out += std::string(n.name) + " = " + HexColor(p.*n.field) + "\n";
  out += "faint_alpha = " + std::to_string(p.faint_alpha) + "\n";
  for (const Color& c : p.vehicles) out += "vehicle = " + HexColor(c) + "\n";
  return out;
}

}  // namespace gdch::render

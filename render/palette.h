// The colours every view uses, in one place so that the studio and exports agree. The
// defaults below are also shipped as assets/palette.txt, which the studio and `gdch render`
// read, so that a figure's colours can be changed without rebuilding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/scene.h"

namespace gdch::render {

/// The built-in vehicle fills: a colour-blind-safe set of eight.
std::vector<Color> DefaultVehicleColors();

struct Palette {
  Color background{250, 250, 247, 255};
  Color lane_surface{205, 205, 200, 255};
  Color lane_marking{255, 255, 255, 255};
  Color stop_line{60, 60, 60, 255};
  Color box_outline{120, 120, 170, 255};
  /// Wait and proceed trajectories (and the legend's swatches for them).
  Color wait{214, 96, 0, 255};
  Color proceed{0, 114, 178, 255};
  Color crash{200, 0, 0, 255};
  Color text{30, 30, 30, 255};
  /// Paths drawn without lanes (thin guides) and the optional metric grid.
  Color path_guide{150, 150, 150, 255};
  Color grid{150, 150, 150, 70};
  /// The legend's, scale bar's and time's boxes, and their edges.
  Color panel{255, 255, 255, 225};
  Color panel_edge{170, 170, 170, 255};
  /// The alpha of candidate trajectories drawn beside chosen ones (0-255).
  uint8_t faint_alpha = 90;
  /// Vehicle fills in vehicle order, cycled (a colour-blind-safe set); never empty.
  std::vector<Color> vehicles = DefaultVehicleColors();

  /// The fill colour of vehicle `index` (>= 0; the list cycled).
  Color Vehicle(int index) const { return vehicles[static_cast<size_t>(index) % vehicles.size()]; }
  bool operator==(const Palette& o) const;
};

/// Reads a palette text: one `name = value` per line, where value is `#rrggbb` or
/// `#rrggbbaa` (hexadecimal) and faint_alpha an integer 0-255; `vehicle = #...` lines, in
/// order, replace the vehicle list; blank lines and lines starting with `#` are comments.
/// Names not given keep their defaults. False with `error` "line N: ..." on a line that is
/// not so.
bool ParsePalette(const std::string& text, Palette* out, std::string* error);
/// ParsePalette on a file; `error` starts with the file's path ("PATH:N: ...").
bool LoadPaletteFile(const std::string& path, Palette* out, std::string* error);
/// The palette as text ParsePalette reads back equal.
std::string PaletteText(const Palette& palette);
/// The assets' palette (AssetPalettePath) when it can be read; else the built-in one, with a
/// warning in `warning` when the file exists but is broken ("" otherwise).
Palette AssetPalette(std::string* warning);

}  // namespace gdch::render

// Where gdch's run-time files are: the assets folder and its fonts.
#pragma once

#include <string>

namespace gdch::render {

/// The folder of gdch's assets: $GDCH_ASSETS_DIR when set; else the share/gdch/assets of the
/// prefix an installed binary is in (a program's ../share/gdch/assets beside its bin/, the
/// Python module's four folders up from lib/python3/dist-packages/gdch/), so that a moved
/// prefix still finds them; else the source tree's assets/ the build was configured from;
/// else the configured install path.
std::string AssetsDir();
/// The interface font there (DejaVu Sans, fonts/DejaVuSans.ttf).
std::string AssetFontPath();
/// Its monospaced face (DejaVu Sans Mono, fonts/DejaVuSansMono.ttf).
std::string AssetMonoFontPath();
/// The colours of scene figures (palette.txt; render/palette.h reads it).
std::string AssetPalettePath();
/// The studio's default arrangement of panels (layout-default.txt).
std::string AssetDefaultLayoutPath();
/// True when `path` can be opened for reading.
bool FileReadable(const std::string& path);

}  // namespace gdch::render

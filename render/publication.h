// Figures sized for print: a width in centimetres at 300 dpi, white, laid out on a canvas the
// size of a small screen figure and drawn magnified, so that text and lines keep their
// proportions to the figure and print at readable sizes.
#pragma once

#include "render/scene.h"

namespace gdch::render {

/// The layout canvas a publication figure is drawn from [px]: its text (13 to 16 px) prints
/// at 6.5 to 8 pt on an 8.5 cm column.
inline constexpr int kPublicationLayoutWidth_px = 480;
inline constexpr Color kPublicationBackground{255, 255, 255, 255};

struct PrintSize {
  int image_width_px = 0, image_height_px = 0;    // the image written
  int layout_width_px = 0, layout_height_px = 0;  // what the figure is laid out on
  double magnification = 1.0;                     // image / layout
};

/// A figure `width_cm` wide, `aspect` (height / width) high, at `dpi`: 8.5 cm at 300 dpi is
/// 1004 x 753 px, laid out on 480 x 360 and drawn 2.09 times denser. Throws
/// std::invalid_argument unless 1 <= width_cm <= 50, 0.1 <= aspect <= 10, 72 <= dpi <= 1200.
PrintSize PublicationSize(double width_cm, double aspect = 0.75, double dpi = 300.0);

}  // namespace gdch::render

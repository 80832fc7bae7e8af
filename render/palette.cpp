#include "render/palette.h"

namespace gdch::render {

Color VehicleColor(int index) {
  static const Color colors[] = {{0, 158, 115, 255}, {204, 121, 167, 255}, {86, 60, 140, 255}, {230, 159, 0, 255},
                                 {86, 180, 233, 255}, {140, 86, 75, 255}, {120, 120, 0, 255}, {0, 90, 90, 255}};
  return colors[index % 8];
}

}  // namespace gdch::render

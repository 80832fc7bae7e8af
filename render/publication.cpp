#include "render/publication.h"

#include <cmath>
#include <stdexcept>

namespace gdch::render {

PrintSize PublicationSize(double width_cm, double aspect, double dpi) {
  if (!(width_cm >= 1.0 && width_cm <= 50.0)) throw std::invalid_argument("the width must be 1 to 50 cm");
  if (!(aspect >= 0.1 && aspect <= 10.0)) throw std::invalid_argument("the aspect (height / width) must be 0.1 to 10");
  if (!(dpi >= 72.0 && dpi <= 1200.0)) throw std::invalid_argument("the resolution must be 72 to 1200 dpi");
  PrintSize p;
  p.image_width_px = static_cast<int>(std::lround(width_cm / 2.54 * dpi));
  p.image_height_px = static_cast<int>(std::lround(p.image_width_px * aspect));
  p.magnification = static_cast<double>(p.image_width_px) / kPublicationLayoutWidth_px;
  p.layout_width_px = kPublicationLayoutWidth_px;
  p.layout_height_px = static_cast<int>(std::lround(p.image_height_px / p.magnification));
  return p;
}

}  // namespace gdch::render

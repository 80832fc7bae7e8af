#include "render/view_transform.h"

#include <algorithm>
#include <cmath>

namespace gdch::render {

ViewTransform ViewTransform::Fit(const Vec2& min, const Vec2& max, int width_px, int height_px, double margin_px) {
  ViewTransform v;
  v.width_px = width_px;
  v.height_px = height_px;
  const Vec2 size = (max - min).cwiseMax(Vec2(1.0, 1.0));
  v.scale_px_per_m = std::min((width_px - 2 * margin_px) / size.x(), (height_px - 2 * margin_px) / size.y());
  v.scale_px_per_m = std::max(v.scale_px_per_m, 1e-6);
  const Vec2 centre = 0.5 * (min + max);
  v.offset_px = Vec2(0.5 * width_px, 0.5 * height_px) - v.scale_px_per_m * centre;
  return v;
}

ViewTransform ViewTransform::FitRightOf(const Vec2& min, const Vec2& max, int width_px, int height_px, double left_px,
                                       double margin_px) {
  const int inner = std::max(1, width_px - static_cast<int>(std::lround(left_px)));
  ViewTransform v = Fit(min, max, inner, height_px, margin_px);
  v.width_px = width_px;
  v.offset_px.x() += width_px - inner;
  return v;
}

}  // namespace gdch::render

#include "render/scene.h"

namespace gdch::render {

void Scene::Include(const Vec2& p) {
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Scene::Add(Primitive p) {
  if (p.kind != PrimitiveKind::kText)
    for (const Vec2& q : p.points) Include(q);
  items.push_back(std::move(p));
}

void Scene::IncludeFocus(const Vec2& p) {
  focus_min = focus_min.cwiseMin(p);
  focus_max = focus_max.cwiseMax(p);
  Include(p);
}

void Scene::AddFocus(Primitive p) {
  if (p.kind != PrimitiveKind::kText)
    for (const Vec2& q : p.points) IncludeFocus(q);
  Add(std::move(p));
}

void Scene::Append(const Scene& other) {
  items.insert(items.end(), other.items.begin(), other.items.end());
}

int Scene::Count(const std::string& prefix) const {
  int n = 0;
  for (const Primitive& p : items) n += p.tag.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

}  // namespace gdch::render

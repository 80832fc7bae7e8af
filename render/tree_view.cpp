#include "render/tree_view.h"

#include <algorithm>
#include <map>

#include "core/model/node_view.h"
#include "render/primitives.h"

namespace gdch::render {

Scene BuildTreeView(const TreeViewOptions& o, int width, int height) {
  Scene scene;
  scene.Include(Vec2(0, 0));
  scene.Include(Vec2(width, height));
  const GameTree& tree = *o.tree;
  const int levels = tree.levels();
  // nodes by level in breadth-first order, which keeps siblings together
  std::vector<std::vector<int64_t>> by_level(levels);
  for (const auto& [level, node] : o.nodes) by_level[level].push_back(node);
  const double left = 60, right = 40, bottom = 40, top = 50;
  const double column = levels > 1 ? (width - left - right) / (levels - 1) : 0.0;
  std::map<std::pair<int, int64_t>, Vec2> at;
  for (int k = 0; k < levels; ++k) {
    const size_t n = by_level[k].size();
    for (size_t j = 0; j < n; ++j)
      at[{k, by_level[k][j]}] = Vec2(left + k * column, bottom + (height - top - bottom) * (n == 1 ? 0.5 : 1.0 - static_cast<double>(j) / (n - 1)));
    scene.Add(MakeText(Vec2(left + k * column - 20, height - 20), "t=" + std::to_string(static_cast<int>(k * tree.scenario().game.dt_p_s)) + "s (" +
                                                                     std::to_string(n) + ")", 12, "levellabel"));
  }
  auto highlighted = [&](int level, int64_t node) {
    return level < static_cast<int>(o.highlight.size()) && o.highlight[level] == node;
  };
  // edges first, nodes on top
  for (const auto& [key, pos] : at) {
    const auto [level, node] = key;
    if (level == 0) continue;
    int64_t parent = 0, action = 0;
    ParentOf(tree, level, node, &parent, &action);
    auto up = at.find({level - 1, parent});
    if (up == at.end()) continue;
    const bool on_path = highlighted(level, node) && highlighted(level - 1, parent);
    scene.Add(MakeLine({up->second, pos}, on_path ? Palette().wait : Color{170, 170, 170, 255}, on_path ? 3.0 : 1.0,
                       "edge:" + std::to_string(level - 1) + ":" + std::to_string(parent) + ":" + std::to_string(node)));
  }
  for (const auto& [key, pos] : at) {
    const auto [level, node] = key;
    const bool on_path = highlighted(level, node);
    scene.Add(MakeDisc(pos, on_path ? 6.0 : 4.0, on_path ? Palette().wait : Palette().proceed, "node:" + std::to_string(level) + ":" + std::to_string(node)));
  }
  return scene;
}

}  // namespace gdch::render

// The belief tracker filled level by level against its node-by-node search.
#include "core/model/consistent_cells.h"

#include <doctest/doctest.h>

#include <cstdint>

#include "core/tree/game_tree.h"
#include "tests/core/test_util.h"

namespace gdch {
namespace {

// a deterministic test that keeps about `keep` in 16 cells, varying with every argument, so
// beliefs shrink, differ between siblings and sometimes reset
CellTest HashedTest(uint64_t seed, uint64_t keep) {
  return [seed, keep](int level, int64_t node, int vehicle, int model, int type, int observed) {
    uint64_t h = seed;
    for (uint64_t x : {uint64_t(level), uint64_t(node), uint64_t(vehicle), uint64_t(model),
                       uint64_t(type), uint64_t(observed)}) {
      h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdULL;
    }
    return (h >> 60) < keep;
  };
}

TEST_CASE("beliefs filled level by level equal the node-by-node search, resets included") {
  for (const char* name : {"lt", "ic", "pp"}) {
    CAPTURE(name);
    const GameTree tree(test::Shipped(name));
    const int models = 5;
    for (const uint64_t keep : {uint64_t{3}, uint64_t{12}}) {
      CAPTURE(keep);
      const CellTest test = HashedTest(keep * 7919 + 1, keep);
      ConsistentCellTracker by_level(tree), by_node(tree);
      int64_t resets = 0, differ = 0, nodes = 0;
      for (int vehicle = 0; vehicle < tree.vehicle_count(); ++vehicle)
        for (int level = 0; level < tree.levels(); ++level) {
          by_level.FillLevel(level, vehicle, models, test);
          for (int64_t node = 0; node < tree.node_count(level); ++node) {
            const CellMasks& a = by_level.Computed(level, node, vehicle);
            const CellMasks& b = by_node.At(level, node, vehicle, models, test);
            differ += a.masks != b.masks || a.reset != b.reset;
            resets += b.reset;
            ++nodes;
          }
        }
      CHECK(differ == 0);
      CHECK(nodes > 1000);
      // a test keeping few cells resets often; one keeping most, rarely but not never on IC
      if (keep == 3) CHECK(resets > nodes / 10);
    }
  }
}

}  // namespace
}  // namespace gdch

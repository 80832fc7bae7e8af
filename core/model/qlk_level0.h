// Internal to the qlk model (qlk_*.cpp): the level-0 agents of QLk, quantal maxmax over their
// best-case combined step utility, and the per-node storage of a vehicle's numbers over its
// own trajectories that the level-0 and level-1 distributions use.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "core/model/node_view.h"
#include "core/model/solve_session.h"

namespace gdch::qlk {

// softmax with precision lambda, shifted by the maximum for numerical safety; writes u.size()
// probabilities to p
inline void Softmax(const std::vector<double>& u, double lambda, double* p) {
  if (u.empty()) return;
  double top = u[0];
  for (double x : u) top = std::max(top, x);
  double sum = 0.0;
  for (size_t k = 0; k < u.size(); ++k) sum += p[k] = std::exp(lambda * (u[k] - top));
  for (size_t k = 0; k < u.size(); ++k) p[k] /= sum;
}

// Where each joint node's slice of one vehicle's numbers over its own trajectories begins,
// per level: the same for every profile, so computed once per vehicle and shared. At the last
// level, nodes like each other (GameTree::LikeNode) share their kind's slice: what is stored
// there (the level-0 distributions) follows from the node's numbers alone, and a deep tree has
// several times fewer kinds than nodes.
struct SliceOffsets {
  std::vector<std::vector<uint32_t>> begin;  // [level][node]; back(): the level's pool size
  SliceOffsets(const GameTree& tree, int vehicle) {
    const int last = tree.levels() - 1;
    for (int level = 0; level < tree.levels(); ++level) {
      std::vector<uint32_t> b(size_t(tree.node_count(level)) + 1, 0);
      uint32_t next = 0;
      for (int64_t node = 0; node < tree.node_count(level); ++node) {
        const int64_t kind = level == last ? tree.LikeNode(level, node) : node;
        if (kind != node) {
          b[size_t(node)] = b[size_t(kind)];
          continue;
        }
        b[size_t(node)] = next;
        next += static_cast<uint32_t>(MakeNodeView(tree, level, node).count[vehicle]);
      }
      b.back() = next;
      begin.push_back(std::move(b));
    }
  }
};

struct SliceOffsetCache {
  explicit SliceOffsetCache(const GameTree&) {}
  std::map<int, std::shared_ptr<const SliceOffsets>> by_vehicle;
};

/// The session's SliceOffsets of `vehicle` (computed once).
std::shared_ptr<const SliceOffsets> SliceOffsetsFor(SolveSession& session, int vehicle);

// Per-joint-node storage of one vehicle's numbers over its own trajectories (local indices):
// a flat pool per level with each node's slice (at the last level, a kind's slice is its like
// nodes' too: written at the kind's first node only).
struct NodeSlices {
  std::shared_ptr<const SliceOffsets> offsets;
  std::vector<std::vector<double>> pool;  // [level]
  /// `skip_last_level`: no storage for the last level (its slices must not be used).
  explicit NodeSlices(std::shared_ptr<const SliceOffsets> o, bool skip_last_level = false)
      : offsets(std::move(o)) {
    for (size_t level = 0; level < offsets->begin.size(); ++level)
      pool.emplace_back(
          skip_last_level && level + 1 == offsets->begin.size() ? 0 : offsets->begin[level].back(),
          0.0);
  }
  double* at(int level, int64_t node) { return &pool[level][offsets->begin[level][size_t(node)]]; }
  const double* at(int level, int64_t node) const {
    return &pool[level][offsets->begin[level][size_t(node)]];
  }
};

// whether a level-0 agent's best case is the combination of its best-case step safety: the
// lexicographic combination is non-decreasing in the safety, so the best combined utility
// over the others' joint actions combines the best safety over them, which is the session's
// best-case step safety (SolveSession::StepSafety; the maximum over the others' joint
// actions of the least pair safety is the least over the others of each one's best, since
// they choose independently), the same for every type
bool BestSafetyDecides(const GameTree& tree);

// The level-0 agent's distribution for vehicle j of type gamma at every node: quantal maxmax
// over its best-case combined step utility. It depends on (j, gamma, lambda) alone, so every
// level-1 solver of the session shares it. With the lexicographic combination the best case
// combines the best-case step safety (BestSafetyDecides), read from `best_case`'s filled rows;
// the threshold combination is not monotone, so there every joint action is combined
// (`best_case` null).
struct QuantalMaxmax {
  NodeSlices p;
  QuantalMaxmax(const GameTree& tree, std::shared_ptr<const SliceOffsets> offsets, int j,
                double gamma, double lambda, const SolveSession* best_case);
};

struct QuantalMaxmaxCache {
  explicit QuantalMaxmaxCache(const GameTree&) {}
  std::map<std::tuple<int, double, double>, std::unique_ptr<QuantalMaxmax>> by_key;
};

/// The session's level-0 agent of vehicle j for (gamma, lambda), built on first use.
const QuantalMaxmax& QuantalMaxmaxFor(SolveSession& session, int j, double gamma, double lambda);

}  // namespace gdch::qlk

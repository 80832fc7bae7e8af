#include "core/model/satisficing.h"

#include <algorithm>
#include <limits>

#include "core/model/subgame_perfect.h"

namespace gdch {
namespace {
constexpr double kTie = 1e-9;
}

std::vector<int> SafetySatisfied(SolveSession& session, const std::vector<double>& types, int i,
                                 int level, int64_t node) {
  return SafetySatisfied(SpneFor(session, types), MakeNodeView(session.tree(), level, node), i);
}

std::vector<int> ManeuverSatisfied(SolveSession& session, const std::vector<double>& types, int i,
                                   int level, int64_t node) {
  return ManeuverSatisfied(SpneFor(session, types), MakeNodeView(session.tree(), level, node), i);
}

std::vector<int> SafetySatisfied(const SubgamePerfect& spne, const NodeView& view, int i) {
  std::vector<int> out;
  SafetySatisfiedInto(spne, view, i, &out);
  return out;
}

std::vector<int> ManeuverSatisfied(const SubgamePerfect& spne, const NodeView& view, int i) {
  std::vector<int> out;
  ManeuverSatisfiedInto(spne, view, i, &out);
  return out;
}

void SafetySatisfiedInto(const SubgamePerfect& spne, const NodeView& view, int i,
                         std::vector<int>* out) {
  out->clear();
  const int64_t selected = spne.Selected(view.level, view.node);
  if (selected < 0) return;
  // (the selected action's safety is its value's, bit for bit, without the rest of it)
  const double threshold = std::min(spne.ActionSafety(view, selected, i), spne.types()[i]);
  const int64_t others = view.OthersPart(selected, i);
  for (int a = 0; a < view.count[i]; ++a) {
    const int64_t e = others + int64_t(a) * view.stride[i];
    if (spne.ActionSafety(view, e, i) >= threshold - kTie) out->push_back(a);
  }
}

void ManeuverSatisfiedInto(const SubgamePerfect& spne, const NodeView& view, int i,
                           std::vector<int>* out) {
  out->clear();
  const int64_t selected = spne.Selected(view.level, view.node);
  if (selected < 0) return;
  const auto& trajectories = spne.tree().lattice(i).trajectories();
  const int star = view.Local(i, selected);
  const Maneuver m_star = trajectories[view.first[i] + star].maneuver;
  // the best value the other maneuver offers against the others' equilibrium actions
  double other_best = -std::numeric_limits<double>::infinity();
  thread_local std::vector<double> score;
  score.resize(view.count[i]);
  const int64_t others = view.OthersPart(selected, i);
  for (int a = 0; a < view.count[i]; ++a) {
    score[a] = spne.ActionValue(view, others + int64_t(a) * view.stride[i], i).score;
    if (trajectories[view.first[i] + a].maneuver != m_star)
      other_best = std::max(other_best, score[a]);
  }
  for (int a = 0; a < view.count[i]; ++a) {
    if (trajectories[view.first[i] + a].maneuver != m_star) continue;
    if (a == star || score[a] > other_best + kTie) out->push_back(a);
  }
}

}  // namespace gdch

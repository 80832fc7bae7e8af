// The satisficing equilibria SSPE and MSPE around the selected subgame-perfect equilibrium.
#pragma once

#include <vector>

#include "core/model/solve_session.h"
#include "core/model/subgame_perfect.h"

namespace gdch {

/// SSPE (Definition 2): own actions a with u_s(a, a*_-i) >= min(u_s*, gamma_i), safety taken
/// over the horizon with the selected equilibrium continuing below. Local indices.
std::vector<int> SafetySatisfied(SolveSession& session, const std::vector<double>& types,
                                 int vehicle, int level, int64_t node);

/// MSPE (Definition 3, combined utility on both sides): own actions of the equilibrium
/// action's maneuver whose value beats every trajectory of the other maneuver, plus the
/// equilibrium action itself. Local indices.
std::vector<int> ManeuverSatisfied(SolveSession& session, const std::vector<double>& types,
                                   int vehicle, int level, int64_t node);

/// SafetySatisfied and ManeuverSatisfied for a solved profile at the node of `view` (for
/// callers that ask many nodes of the same profiles).
std::vector<int> SafetySatisfied(const SubgamePerfect& spne, const NodeView& view, int vehicle);
std::vector<int> ManeuverSatisfied(const SubgamePerfect& spne, const NodeView& view, int vehicle);
/// The two above written into `out` (cleared first), which keeps its capacity.
void SafetySatisfiedInto(const SubgamePerfect& spne, const NodeView& view, int vehicle,
                         std::vector<int>* out);
void ManeuverSatisfiedInto(const SubgamePerfect& spne, const NodeView& view, int vehicle,
                           std::vector<int>* out);

}  // namespace gdch

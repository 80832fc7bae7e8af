// The satisficing equilibria SSPE and MSPE around the selected subgame-perfect equilibrium.
#pragma once

#include <vector>

#include "core/model/solve_session.h"

namespace gdch {

/// SSPE (Definition 2): own actions a with u_s(a, a*_-i) >= min(u_s*, gamma_i), safety taken
/// over the horizon with the selected equilibrium continuing below. Local indices.
std::vector<int> SafetySatisfied(SolveSession& session, const std::vector<double>& types, int vehicle, int level, int64_t node);

/// MSPE (Definition 3, combined utility on both sides): own actions of the equilibrium
/// action's maneuver whose value beats every trajectory of the other maneuver, plus the
/// equilibrium action itself. Local indices.
std::vector<int> ManeuverSatisfied(SolveSession& session, const std::vector<double>& types, int vehicle, int level,
                                   int64_t node);

}  // namespace gdch

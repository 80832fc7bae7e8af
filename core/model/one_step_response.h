// Shared by the non-strategic models: one-step evaluations of a vehicle's own trajectories.
#pragma once

#include "core/base/index_arena.h"
#include "core/model/automaton.h"
#include "core/model/solve_session.h"

namespace gdch {

/// The maneuver of each of a vehicle's trajectories at a node, by local index (kept by the
/// vehicle's lattice).
const std::vector<Maneuver>& NodeManeuvers(const GameTree& tree, const NodeView& view, int vehicle);

/// Local indices -> a uniform Solution over lattice-wide trajectories.
Solution LocalSolution(const NodeView& view, int vehicle, const std::vector<int>& locals);
/// LocalSolution of a solver's kept solution.
Solution LocalSolution(const NodeView& view, int vehicle, const IndexSpan& locals);

/// maxmax (best_case) or maxmin: the own trajectories whose best (worst) combined step
/// utility over the others' joint actions at the node is largest. Ties within 1e-9 all count.
Solution ExtremalResponse(SolveSession& session, const ModelQuery& query, int level, int64_t node, bool best_case);

/// The automaton's actions at a node for the query's vehicle and own type.
Solution AutomatonSolution(SolveSession& session, Automaton automaton, const ModelQuery& query, int level, int64_t node);

}  // namespace gdch

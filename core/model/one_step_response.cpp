#include "core/model/one_step_response.h"

#include <algorithm>
#include <limits>

#include "core/utility/combined_utility.h"

namespace gdch {

const std::vector<Maneuver>& NodeManeuvers(const GameTree& tree, const NodeView& view, int vehicle) {
  return tree.lattice(vehicle).node_maneuvers(view.member[vehicle]);
}

namespace {

template <typename Locals>
Solution LocalSolutionOf(const NodeView& view, int vehicle, const Locals& locals) {
  std::vector<int> t;
  t.reserve(locals.size());
  for (int a : locals) t.push_back(view.first[vehicle] + a);
  return Solution::Uniform(std::move(t));
}

}  // namespace

Solution LocalSolution(const NodeView& view, int vehicle, const std::vector<int>& locals) {
  return LocalSolutionOf(view, vehicle, locals);
}

Solution LocalSolution(const NodeView& view, int vehicle, const IndexSpan& locals) {
  return LocalSolutionOf(view, vehicle, locals);
}

Solution ExtremalResponse(SolveSession& session, const ModelQuery& q, int level, int64_t node, bool best_case) {
  const GameTree& tree = session.tree();
  const NodeView view = MakeNodeView(tree, level, node);
  const int i = q.vehicle;
  const Aggregation agg = tree.scenario().game.aggregation;
  // (the buffers of the thread, kept from call to call: a play asks at every node it reaches)
  thread_local std::vector<double> value;
  thread_local std::vector<int> locals;
  value.assign(view.count[i], best_case ? -std::numeric_limits<double>::infinity()
                                        : std::numeric_limits<double>::infinity());
  // the others' joint actions are the node's joint actions with the own local index fixed
  thread_local LocalIndexTable table;
  table.Fit(view);
  for (int64_t e = 0; e < view.actions; ++e) {
    const int a = table.Local(e, i);
    const double u = CombinedUtility(tree.row_safety(level, view.utility_row + e, i), tree.progress(i, view.first[i] + a),
                                     q.own_type(), agg);
    value[a] = best_case ? std::max(value[a], u) : std::min(value[a], u);
  }
  const double top = value.empty() ? 0.0 : *std::max_element(value.begin(), value.end());
  locals.clear();
  for (int a = 0; a < view.count[i]; ++a)
    if (value[a] >= top - 1e-9) locals.push_back(a);
  return LocalSolution(view, i, locals);
}

Solution AutomatonSolution(SolveSession& session, Automaton automaton, const ModelQuery& q, int level, int64_t node) {
  const NodeView view = MakeNodeView(session.tree(), level, node);
  const FloatSpan s = session.StepSafety(q.options.As<AutomatonOptions>().step_safety, level, node, q.vehicle);
  return LocalSolution(view, q.vehicle, AutomatonActions(automaton, s, NodeManeuvers(session.tree(), view, q.vehicle), q.own_type()));
}

}  // namespace gdch

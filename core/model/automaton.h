// The accommodating (AC) and non-accommodating (NAC) automata of the non-strategic layer.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "core/base/const_span.h"
#include "core/model/model_options.h"
#include "core/scenario/scenario.h"

namespace gdch {

enum class Automaton { kAccommodating, kNonAccommodating };

/// The options of ac and nac; the field is the option of the same name (docs/models.md).
struct AutomatonOptions {
  StepSafetyReference step_safety = StepSafetyReference::kBestCase;

  /// The fields as a comparable value (cache keys).
  auto Tuple() const { return std::make_tuple(static_cast<int>(step_safety)); }
};

/// ac's or nac's options from a vehicle's "options" object (`model` names it in messages).
AutomatonOptions ParseAutomatonOptions(const std::string& model,
                                       const std::map<std::string, OptionValue>& options,
                                       const std::string& pointer);

/// The best step safety among a node's wait and proceed trajectories (m_W, m_P); -infinity
/// for a maneuver with no trajectory.
struct ManeuverSafety {
  double best_wait = -std::numeric_limits<double>::infinity();
  double best_proceed = -std::numeric_limits<double>::infinity();
  bool has_wait = false;
  bool has_proceed = false;
};

ManeuverSafety BestStepSafety(FloatSpan step_safety,
                              const std::vector<Maneuver>& maneuvers);

/// The automaton's actions (local indices) at a node for type gamma.
/// AC: when some wait trajectory has step safety >= gamma (state W_AC) the wait trajectories
/// with step safety >= gamma, else (P_AC) every proceed trajectory. NAC mirrors it: the
/// proceed trajectories with step safety >= gamma when there is one, else every wait. When the
/// state's maneuver has no trajectory at the node, the automaton plays the other maneuver.
std::vector<int> AutomatonActions(Automaton automaton, FloatSpan step_safety,
                                  const std::vector<Maneuver>& maneuvers, double gamma);
/// AutomatonActions written into `out` (cleared first), which keeps its capacity.
void AutomatonActionsInto(Automaton automaton, FloatSpan step_safety,
                          const std::vector<Maneuver>& maneuvers, double gamma,
                          std::vector<int>* out);

/// True when playing `observed` (a local index) at this node is consistent with the automaton
/// of type gamma: the observed trajectory is one the automaton may play (trajectory rule,
/// Definition 1's trace), or its maneuver is the automaton's (maneuver rule, Theorem 1).
bool AutomatonConsistent(Automaton automaton, FloatSpan step_safety,
                         const std::vector<Maneuver>& maneuvers, double gamma, int observed,
                         BeliefRule rule);

/// Types g with lower < g <= upper.
struct TypeInterval {
  double lower_exclusive = -std::numeric_limits<double>::infinity();
  double upper_inclusive = std::numeric_limits<double>::infinity();
  bool Contains(double g) const { return g > lower_exclusive && g <= upper_inclusive; }
};

/// One observed node of a history: the node's maneuver safeties and the observed maneuver.
struct ManeuverObservation {
  ManeuverSafety safety;
  Maneuver observed = Maneuver::kWait;
};

/// The closed form of the types consistent with a history at maneuver level (docs/paper-notes.md, "Automata",
/// the paper's Theorem 1 with its AC sign error fixed):
///   AC:  max over h[P] of m_W  <  g  <=  min over h[W] of m_W
///   NAC: max over h[W] of m_P  <  g  <=  min over h[P] of m_P
/// A side with no observed node is open. Nodes where the observed maneuver was forced (the
/// other maneuver had no trajectory) bound nothing.
TypeInterval ConsistentTypeInterval(Automaton automaton,
                                    const std::vector<ManeuverObservation>& history);

}  // namespace gdch

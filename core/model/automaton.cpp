#include "core/model/automaton.h"

#include <algorithm>

namespace gdch {

AutomatonOptions ParseAutomatonOptions(const std::string& model,
                                       const std::map<std::string, OptionValue>& options,
                                       const std::string& pointer) {
  AutomatonOptions o;
  for (const auto& [key, value] : options) {
    RequireKnownOption(model, key, pointer, {"step_safety"});
    o.step_safety = ParseStepSafety(value, pointer + "/" + key);
  }
  return o;
}

ManeuverSafety BestStepSafety(FloatSpan s, const std::vector<Maneuver>& m) {
  ManeuverSafety out;
  for (size_t a = 0; a < s.size(); ++a) {
    if (m[a] == Maneuver::kWait) {
      out.has_wait = true;
      out.best_wait = std::max(out.best_wait, static_cast<double>(s[a]));
    } else {
      out.has_proceed = true;
      out.best_proceed = std::max(out.best_proceed, static_cast<double>(s[a]));
    }
  }
  return out;
}

namespace {

// AutomatonActions' case analysis at a node: the state's set is the preferred maneuver's
// trajectories with step safety >= gamma when there is one, else the other maneuver's, else
// (the other maneuver is empty) every preferred one
struct AutomatonCase {
  Maneuver preferred;
  bool satisfied = false;  // some preferred trajectory has step safety >= gamma
  bool other = false;      // the other maneuver has a trajectory
  /// The set's trajectories all share one maneuver: the preferred one unless it falls back.
  bool plays_preferred() const { return satisfied || !other; }
  /// True when trajectory a is in the set.
  bool Plays(FloatSpan s, const std::vector<Maneuver>& m, double gamma,
             size_t a) const {
    if (satisfied) return m[a] == preferred && s[a] >= gamma;
    return (m[a] == preferred) == plays_preferred();
  }
};

AutomatonCase CaseAt(Automaton automaton, FloatSpan s,
                     const std::vector<Maneuver>& m, double gamma) {
  // the preferred maneuver is W for AC and P for NAC
  AutomatonCase c{automaton == Automaton::kAccommodating ? Maneuver::kWait : Maneuver::kProceed};
  for (size_t a = 0; a < s.size(); ++a) {
    if (m[a] == c.preferred)
      c.satisfied |= s[a] >= gamma;
    else
      c.other = true;
  }
  return c;
}

}  // namespace

void AutomatonActionsInto(Automaton automaton, FloatSpan s,
                          const std::vector<Maneuver>& m, double gamma, std::vector<int>* out) {
  const AutomatonCase c = CaseAt(automaton, s, m, gamma);
  out->clear();
  for (size_t a = 0; a < s.size(); ++a)
    if (c.Plays(s, m, gamma, a)) out->push_back(static_cast<int>(a));
}

std::vector<int> AutomatonActions(Automaton automaton, FloatSpan s,
                                  const std::vector<Maneuver>& m, double gamma) {
  std::vector<int> out;
  AutomatonActionsInto(automaton, s, m, gamma, &out);
  return out;
}

bool AutomatonConsistent(Automaton automaton, FloatSpan s,
                         const std::vector<Maneuver>& m, double gamma, int observed,
                         BeliefRule rule) {
  // the set's case decides without building the set
  const AutomatonCase c = CaseAt(automaton, s, m, gamma);
  if (rule == BeliefRule::kManeuver) return (m[observed] == c.preferred) == c.plays_preferred();
  return c.Plays(s, m, gamma, size_t(observed));
}

TypeInterval ConsistentTypeInterval(Automaton automaton,
                                    const std::vector<ManeuverObservation>& history) {
  TypeInterval t;
  const bool ac = automaton == Automaton::kAccommodating;
  for (const ManeuverObservation& o : history) {
    // the best safety of the preferred maneuver decides the automaton's state
    const double m_pref = ac ? o.safety.best_wait : o.safety.best_proceed;
    const bool has_other = ac ? o.safety.has_proceed : o.safety.has_wait;
    const Maneuver preferred = ac ? Maneuver::kWait : Maneuver::kProceed;
    if (o.observed == preferred) {
      // playing the preferred maneuver needs m_pref >= g, unless it was forced
      if (has_other) t.upper_inclusive = std::min(t.upper_inclusive, m_pref);
    } else {
      // playing the other maneuver needs m_pref < g
      t.lower_exclusive = std::max(t.lower_exclusive, m_pref);
    }
  }
  return t;
}

}  // namespace gdch

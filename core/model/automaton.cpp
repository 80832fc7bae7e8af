#include "core/model/automaton.h"

#include <algorithm>

namespace gdch {

ManeuverSafety BestStepSafety(const std::vector<float>& s, const std::vector<Maneuver>& m) {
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

void AutomatonActionsInto(Automaton automaton, const std::vector<float>& s,
                          const std::vector<Maneuver>& m, double gamma, std::vector<int>* out) {
  // the preferred maneuver is W for AC and P for NAC
  const Maneuver preferred =
      automaton == Automaton::kAccommodating ? Maneuver::kWait : Maneuver::kProceed;
  // which set applies: the satisfied preferred trajectories, else the other maneuver, else
  // (the other maneuver is empty) every preferred one
  bool satisfied = false, other = false;
  for (size_t a = 0; a < s.size(); ++a) {
    if (m[a] == preferred)
      satisfied |= s[a] >= gamma;
    else
      other = true;
  }
  out->clear();
  for (size_t a = 0; a < s.size(); ++a) {
    const bool keep = satisfied ? m[a] == preferred && s[a] >= gamma
                                : (other ? m[a] != preferred : m[a] == preferred);
    if (keep) out->push_back(static_cast<int>(a));
  }
}

std::vector<int> AutomatonActions(Automaton automaton, const std::vector<float>& s,
                                  const std::vector<Maneuver>& m, double gamma) {
  std::vector<int> out;
  AutomatonActionsInto(automaton, s, m, gamma, &out);
  return out;
}

bool AutomatonConsistent(Automaton automaton, const std::vector<float>& s,
                         const std::vector<Maneuver>& m, double gamma, int observed,
                         BeliefRule rule) {
  // AutomatonActions' case analysis without building the set: which set applies, then
  // whether the observation is in it (or shares the maneuver of one of its members; every
  // member of a set has the same maneuver)
  const Maneuver preferred =
      automaton == Automaton::kAccommodating ? Maneuver::kWait : Maneuver::kProceed;
  bool satisfied = false, other = false;
  for (size_t a = 0; a < s.size(); ++a) {
    if (m[a] == preferred)
      satisfied |= s[a] >= gamma;
    else
      other = true;
  }
  const bool plays_preferred = satisfied || !other;
  if (rule == BeliefRule::kManeuver) return (m[observed] == preferred) == plays_preferred;
  if (satisfied) return m[observed] == preferred && s[observed] >= gamma;
  return (m[observed] == preferred) == plays_preferred;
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

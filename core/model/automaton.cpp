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

std::vector<int> AutomatonActions(Automaton automaton, const std::vector<float>& s, const std::vector<Maneuver>& m,
                                  double gamma) {
  // the preferred maneuver is W for AC and P for NAC
  const Maneuver preferred = automaton == Automaton::kAccommodating ? Maneuver::kWait : Maneuver::kProceed;
  const Maneuver other = preferred == Maneuver::kWait ? Maneuver::kProceed : Maneuver::kWait;
  std::vector<int> satisfied, fallback, preferred_all;
  for (size_t a = 0; a < s.size(); ++a) {
    if (m[a] == preferred) {
      preferred_all.push_back(static_cast<int>(a));
      if (s[a] >= gamma) satisfied.push_back(static_cast<int>(a));
    } else if (m[a] == other) {
      fallback.push_back(static_cast<int>(a));
    }
  }
  if (!satisfied.empty()) return satisfied;
  if (!fallback.empty()) return fallback;
  return preferred_all;  // the other maneuver is empty: keep to the preferred one
}

bool AutomatonConsistent(Automaton automaton, const std::vector<float>& s, const std::vector<Maneuver>& m, double gamma,
                         int observed, BeliefRule rule) {
  const std::vector<int> actions = AutomatonActions(automaton, s, m, gamma);
  if (rule == BeliefRule::kTrajectory) return std::find(actions.begin(), actions.end(), observed) != actions.end();
  for (int a : actions)
    if (m[a] == m[observed]) return true;
  return false;
}

TypeInterval ConsistentTypeInterval(Automaton automaton, const std::vector<ManeuverObservation>& history) {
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

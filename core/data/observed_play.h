// Observed behaviour mapped onto the game: at each decision level the generated trajectory
// nearest to what the vehicle did (docs/paper-notes.md, "Evaluation": the authors' nearest-by-length rule).
#pragma once

#include <vector>

#include "core/scenario/scenario.h"
#include "core/tree/game_tree.h"

namespace gdch {

/// One vehicle's observed play: at level k its lattice trajectory (lattice-wide index) and
/// that trajectory's maneuver. Shorter than the game's levels when the track ends early or a
/// node has no trajectory.
struct ObservedPlay {
  std::vector<int> trajectories;
  std::vector<Maneuver> maneuvers;
  /// Per level, every trajectory within the tie tolerance of the nearest (the nearest
  /// included): motions the observation cannot tell apart.
  std::vector<std::vector<int>> candidates;
  /// Per level, true when the candidates hold both maneuvers (a slow vehicle's gentle stop
  /// and its slow proceed can be the same motion over a step).
  std::vector<bool> ambiguous;
};

/// Trajectories whose distance (by the rule) is within this of the nearest's are
/// indistinguishable from it [m].
inline constexpr double kObservedTieTolerance_m = 0.05;

/// Which generated trajectory is "nearest" to an observed step (docs/data.md).
enum class NearestRule {
  /// Smallest root-mean-square difference of arc position over the step's samples (gdch's
  /// default: it separates a slow proceed from a long, gentle stop of the same length).
  kPositionRms,
  /// Smallest difference of the step's length (the authors' rule).
  kStepLength,
};
const char* NearestRuleName(NearestRule rule);
bool ParseNearestRule(const std::string& name, NearestRule* rule);

/// Maps a track (times relative to the game start) onto a lattice: at level k the vehicle
/// sits at the node reached by the trajectories chosen before, and the chosen trajectory
/// is the nearest (by `rule`) to what the track does along the path from k dt_p to
/// (k + 1) dt_p, positions measured from the track's own position at k dt_p. Trajectories
/// within kObservedTieTolerance_m of the nearest count as equally near; among them the one
/// whose continuation fits the later levels best is taken (then the lower index). At the
/// last level the continuation is the trajectory's own (its profile for dt_h after the step,
/// VehicleLattice::continuation), compared with what the track does after the step as far as
/// the track and the path reach.
ObservedPlay ObservedLatticePath(const World& world, const VehicleLattice& lattice,
                                 const ObservedTrack& track, double dt_p_s,
                                 NearestRule rule = NearestRule::kPositionRms);

/// The observed play of every vehicle and the joint nodes it passes, as far as every vehicle
/// was observed: nodes[k] is the joint node of level k (levels = nodes.size()).
struct ObservedJointPlay {
  std::vector<ObservedPlay> plays;  // by vehicle index
  std::vector<int64_t> nodes;
  int levels() const { return static_cast<int>(nodes.size()); }
};
/// Throws InputError at /observed when a vehicle has no observed track.
ObservedJointPlay ObserveInTree(const GameTree& tree, const Observed& observed,
                                NearestRule rule = NearestRule::kPositionRms);

/// "W"/"P" letters of a maneuver sequence.
std::string ManeuverLetters(const std::vector<Maneuver>& maneuvers);
/// The same, lower case at ambiguous levels ("WpP").
std::string ManeuverLetters(const ObservedPlay& play);

}  // namespace gdch

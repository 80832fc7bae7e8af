// Whether a step of the game tree crashes: two footprints within the crash gap at a sample.
#pragma once

#include "core/tree/game_tree.h"

namespace gdch {

/// The crash of one step, if any: the first pair (i < j, in order) whose footprints come
/// within game.crash_gap_m at a sample of the step, and that sample's time.
struct StepCrash {
  bool crash = false;
  /// Time of the crash since the step's start [s].
  double time_in_step_s = 0.0;
  /// The two vehicles (indices).
  int a = -1, b = -1;
};

/// The crash of the step at `level` where vehicle i plays trajectories[i]. Pairs whose
/// step gap (GameTree::PairGap) is above the crash gap are not sampled.
StepCrash FirstCrashInStep(const GameTree& tree, int level, const int* trajectories);

}  // namespace gdch

// Values over the horizon, shared by every model that looks ahead.
#pragma once

#include "core/scenario/scenario.h"

namespace gdch {

/// The value of playing on from a node: horizon means of safety and progress along the
/// path, and the score the models compare (docs/models.md, "Values over the horizon").
struct PathValue {
  double safety = -1.0;
  double progress = 0.0;
  double score = -1.0;
};

/// How step utilities and a child's value combine into a node's value, for one vehicle with
/// type gamma. `combine_steps` (default): the score is the discounted mean of the combined
/// step utilities (the authors' reading); `combine_means`: the score combines the discounted
/// means of safety and progress once. Safety and progress are tracked either way.
class ValueRule {
 public:
  ValueRule(const GameSettings& game, double gamma);

  /// Value of a last-level edge: its step followed by the continuation.
  PathValue Leaf(double step_safety, double step_progress, double cont_safety, double cont_progress) const;
  /// Value of an edge at `level` whose child node has value `child`.
  PathValue Step(double step_safety, double step_progress, const PathValue& child, int level) const;
  /// Value of a joint node without joint actions (a vehicle has no feasible trajectory).
  PathValue DeadEnd() const;
  double gamma() const { return gamma_; }

 private:
  double Combine(double safety, double progress) const;
  GameSettings::ValueMode mode_;
  Aggregation aggregation_;
  double gamma_;
  double discount_;
  int levels_;
};

}  // namespace gdch

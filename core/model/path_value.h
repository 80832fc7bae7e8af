// Values over the horizon, shared by every model that looks ahead.
#pragma once

#include <vector>

#include "core/base/same_bits.h"
#include "core/scenario/scenario.h"
#include "core/utility/combined_utility.h"

namespace gdch {

/// The value of playing on from a node: horizon means of safety and progress along the
/// path, and the score the models compare (docs/models.md, "Values over the horizon").
struct PathValue {
  double safety = -1.0;
  double progress = 0.0;
  double score = -1.0;
};

/// The score of a PathValue (SameScores' default).
struct ScoreOfValue {
  double operator()(const PathValue& v) const { return v.score; }
};

/// Whether two lists of one node's edges, written by one loop for two types, have the same
/// scores bit for bit (`score_of` reads an element's); their safety and progress do not depend
/// on the type, so equal scores mean equal values, and what is computed from them may be
/// copied from one type to the other.
template <typename List, typename ScoreOf = ScoreOfValue>
bool SameScores(const List& a, const List& b, ScoreOf score_of = {}) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (!SameBits(score_of(a[k]), score_of(b[k]))) return false;
  return true;
}

/// How step utilities and a child's value combine into a node's value, for one vehicle with
/// type gamma. `combine_steps` (default): the score is the discounted mean of the combined
/// step utilities; `combine_means`: the score combines the discounted means of safety and
/// progress once; `authors_recursive`: combined per step, each step averaged with its
/// child's value (the authors' code). Safety and progress are tracked either way.
///
/// The backup weights are computed once per rule, so the inline paths below cost a few
/// multiplications; they give exactly BackupValue's results (the same operations in the same
/// order), which the equilibrium code relies on to stay bit-identical across its fast paths.
class ValueRule {
 public:
  ValueRule(const GameSettings& game, double gamma);

  /// Value of a last-level edge: its step followed by the continuation.
  PathValue Leaf(double step_safety, double step_progress, double cont_safety,
                 double cont_progress) const {
    PathValue v;
    v.safety = Backup(step_safety, cont_safety, 1);
    v.progress = Backup(step_progress, cont_progress, 1);
    v.score = combine_steps_ ? Backup(Combine(step_safety, step_progress),
                                      Combine(cont_safety, cont_progress), 1)
                             : Combine(v.safety, v.progress);
    return v;
  }
  /// Leaf(...).safety alone (the same for every type).
  double LeafSafety(double step_safety, double cont_safety) const {
    return Backup(step_safety, cont_safety, 1);
  }
  /// Leaf(...).progress alone (the same for every type).
  double LeafProgress(double step_progress, double cont_progress) const {
    return Backup(step_progress, cont_progress, 1);
  }
  /// Leaf(...).score alone.
  double LeafScore(double step_safety, double step_progress, double cont_safety,
                   double cont_progress) const {
    if (combine_steps_)
      return Backup(Combine(step_safety, step_progress), Combine(cont_safety, cont_progress), 1);
    return Combine(Backup(step_safety, cont_safety, 1), Backup(step_progress, cont_progress, 1));
  }
  /// Which of LeafScore's expressions this type takes for an edge, an index in [0, 4): the
  /// type enters the score only through which of safety and progress each Combine returns.
  /// Types of one game with the same case get the same LeafScore, bit for bit (LeafScoreOfCase).
  int LeafScoreCase(double step_safety, double cont_safety) const {
    if (combine_steps_) return (Progresses(step_safety) ? 1 : 0) | (Progresses(cont_safety) ? 2 : 0);
    return Progresses(Backup(step_safety, cont_safety, 1)) ? 1 : 0;
  }
  /// LeafScore(...) for an edge whose LeafScoreCase is `c`: the same operations on the same
  /// numbers, so the same bits.
  double LeafScoreOfCase(int c, double step_safety, double step_progress, double cont_safety,
                         double cont_progress) const {
    if (combine_steps_)
      return Backup(c & 1 ? ProgressTerm(step_progress) : step_safety,
                    c & 2 ? ProgressTerm(cont_progress) : cont_safety, 1);
    return c & 1 ? ProgressTerm(Backup(step_progress, cont_progress, 1))
                 : Backup(step_safety, cont_safety, 1);
  }
  /// Value of an edge at `level` whose child node has value `child`.
  PathValue Step(double step_safety, double step_progress, const PathValue& child,
                 int level) const {
    // the child's value averages the steps after this one and the continuation
    const int terms = levels_ - level;
    PathValue v;
    v.safety = Backup(step_safety, child.safety, terms);
    v.progress = Backup(step_progress, child.progress, terms);
    v.score = combine_steps_ ? Backup(Combine(step_safety, step_progress), child.score, terms)
                             : Combine(v.safety, v.progress);
    return v;
  }
  /// Step(...).safety alone (the same for every type).
  double StepSafety(double step_safety, double child_safety, int level) const {
    return Backup(step_safety, child_safety, levels_ - level);
  }
  /// Step(...).score alone.
  double StepScore(double step_safety, double step_progress, const PathValue& child,
                   int level) const {
    const int terms = levels_ - level;
    if (combine_steps_) return Backup(Combine(step_safety, step_progress), child.score, terms);
    return Combine(Backup(step_safety, child.safety, terms),
                   Backup(step_progress, child.progress, terms));
  }
  /// Value of a joint node without joint actions (a vehicle has no feasible trajectory).
  PathValue DeadEnd() const;
  double gamma() const { return gamma_; }
  /// Whether the score is the mean of the combined step utilities (`combine_steps`), where
  /// LeafScore has four cases (LeafScoreCase), each one division; else it combines the means.
  bool combines_steps() const { return combine_steps_; }

 private:
  double Combine(double safety, double progress) const {
    if (lexicographic_) return safety > gamma_ ? 1.0 + progress : safety;
    return safety <= gamma_ ? safety : progress;
  }
  // whether Combine(safety, .) returns its progress term, and that term
  bool Progresses(double safety) const {
    return lexicographic_ ? safety > gamma_ : !(safety <= gamma_);
  }
  double ProgressTerm(double progress) const { return lexicographic_ ? 1.0 + progress : progress; }
  // BackupValue(step, child, terms, discount) with its weight looked up
  double Backup(double step, double child, int terms) const {
    return (step + weight_[terms] * child) / (1.0 + weight_[terms]);
  }
  bool combine_steps_;
  bool lexicographic_;
  double gamma_;
  int levels_;
  std::vector<double> weight_;  // [child terms] discount * TailWeight(terms, discount)
};

}  // namespace gdch

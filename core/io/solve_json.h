// JSON output of `gdch solve` (docs/tree-format.md, "solve").
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/model/solve_play.h"

namespace gdch {

/// One solved combination: the model assignment and types, and what was reached.
struct SolveRun {
  std::string label;  // "scenario" for the file's own assignment, else the model name
  std::vector<VehicleModel> assignment;
  std::vector<double> types;
  PlayResult play;
};

/// Streams a solve report: the header, then one run at a time (`WriteRun`), then `Finish`.
class SolveJsonWriter {
 public:
  SolveJsonWriter(std::ostream& out, const GameTree& tree);
  void WriteRun(const SolveRun& run);
  void Finish();

 private:
  std::ostream& out_;
  const GameTree& tree_;
  bool first_ = true;
};

/// The types of a belief mask as grid values, increasing.
std::vector<double> MaskTypes(uint64_t mask, const std::vector<double>& grid);

}  // namespace gdch

// Command-line options shared by the data verbs (extract, match, synth).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"

namespace gdch::cli {

/// --format ind|interaction|ngsim|commonroad (required); UsageError otherwise.
DatasetFormat FormatFromArgs(const Arguments& args);
/// --approach, --dt-p, --dt-h, --wait, --proceed over the extraction defaults.
ExtractionOptions ExtractionFromArgs(const Arguments& args);
/// The option specs of ExtractionFromArgs, for a verb's VerbSpec.
std::vector<OptionSpec> ExtractionOptionSpecs();

/// The games a data verb reads (match, estimate): POSITIONAL is a folder of game scenarios
/// (what gdch extract wrote) or one such file, or with --format a recording whose games are
/// extracted now; --one-game-per-vehicle keeps each turner's first game. InputError when
/// there is none.
std::vector<Scenario> GamesFromArgs(const Arguments& args, int threads);
/// The option specs GamesFromArgs reads (--format, --one-game-per-vehicle and extraction's).
std::vector<OptionSpec> GameInputOptionSpecs();

/// What the readers skipped and found odd over the recordings a verb read, for its summary.
struct ReadingTally {
  std::map<std::string, int64_t> skipped_rows_by_class, warnings;
  void Add(const Recording& recording);
  /// "skipped 1,204 rows of agent_type 'pedestrian/bicycle' (known: ...)" per class and
  /// "warning: 3 rows with speed above 40 m/s" per kind, on stderr.
  void Print(DatasetFormat format) const;
};

}  // namespace gdch::cli

// Command-line options shared by the data verbs (extract, match, synth).
#pragma once

#include "app/cli/arguments.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"

namespace gdch::cli {

/// --format ind|interaction|ngsim (required); UsageError otherwise.
DatasetFormat FormatFromArgs(const Arguments& args);
/// --approach, --dt-p, --dt-h, --wait, --proceed over the extraction defaults.
ExtractionOptions ExtractionFromArgs(const Arguments& args);
/// The option specs of ExtractionFromArgs, for a verb's VerbSpec.
std::vector<OptionSpec> ExtractionOptionSpecs();

}  // namespace gdch::cli

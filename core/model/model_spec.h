// A model named with options on a command line: "qlk:lambda=0.5", "l1:response=expected".
#pragma once

#include <map>
#include <string>

#include "core/model/behaviour_model.h"

namespace gdch {

/// A registered model with its options, and the text that named it (the label of its
/// rows in tables, so that "qlk" and "qlk:lambda=0.5" stay apart).
struct ModelSpec {
  std::string label;
  std::string model;
  ModelOptions options;  // empty when the text names none
  /// The options as a vehicle's "options" object would hold them.
  std::map<std::string, OptionValue> option_values;
};

/// Parses "NAME" or "NAME:OPTION=VALUE[:OPTION=VALUE...]". A value is a number when it
/// reads as one, true or false, else text; the model checks its options as it checks a
/// vehicle's "options" object. Throws InputError at `where` for an unknown model, an option
/// without "=", or an option the model rejects.
ModelSpec ParseModelSpec(const std::string& text, const ModelRegistry& registry, const std::string& where);

}  // namespace gdch

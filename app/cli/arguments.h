// Command-line argument parsing for the gdch verbs.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gdch::cli {

/// Process exit codes of every verb.
enum ExitCode { kExitOk = 0, kExitRuntime = 1, kExitBadInput = 2 };

/// A usage error: bad flags or arguments. Printed with the verb's usage line; exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One option a verb accepts.
struct OptionSpec {
  std::string name;   // without the leading "--"
  bool takes_value = false;
  std::string value_name;
  std::string help;
};

/// What a verb accepts, for parsing and for --help.
struct VerbSpec {
  std::string name;
  std::string usage;    // "gdch tree FILE [--json]"
  std::string summary;  // one line
  std::vector<OptionSpec> options;
  int min_positional = 0;
  int max_positional = 0;  // -1: unbounded
  /// Accept "--NAME VALUE" pairs not in `options` (collected in Arguments::extra).
  bool allow_extra_options = false;
  std::string details;  // printed after the options by --help
};

/// Parsed arguments.
struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // options with a value
  std::map<std::string, bool> flags;          // options without a value
  std::vector<std::pair<std::string, std::string>> extra;
  bool help = false;

  bool Has(const std::string& name) const { return values.count(name) || flags.count(name); }
  std::string Value(const std::string& name, const std::string& fallback = "") const;
  /// The option's value as a number; UsageError if it is not one.
  double Number(const std::string& name, double fallback) const;
  /// --threads N: a whole number >= 1, or 0 (one per core) when absent; UsageError otherwise.
  int Threads() const;
};

/// Parses argv of a verb (after the verb name). Throws UsageError.
Arguments Parse(const VerbSpec& spec, const std::vector<std::string>& args);

/// Text of `gdch VERB --help`.
std::string HelpText(const VerbSpec& spec);

/// Parses a whole decimal number; false when `text` is not one.
bool ParseNumber(const std::string& text, double* value);

}  // namespace gdch::cli

#include "app/cli/arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace gdch::cli {

bool ParseNumber(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

std::string Arguments::Value(const std::string& name, const std::string& fallback) const {
  auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

int Arguments::Threads() const {
  if (!Has("threads")) return 0;
  const double v = Number("threads", 0);
  if (!(v >= 1 && v <= 1024) || v != static_cast<int>(v))
    throw UsageError("--threads: expected a whole number in [1, 1024], got \"" + Value("threads") +
                     "\"");
  return static_cast<int>(v);
}

double Arguments::Number(const std::string& name, double fallback) const {
  auto it = values.find(name);
  if (it == values.end()) return fallback;
  double v = 0.0;
  if (!ParseNumber(it->second, &v)) throw UsageError("--" + name + ": expected a number, got \"" + it->second + "\"");
  return v;
}

Arguments Parse(const VerbSpec& spec, const std::vector<std::string>& args) {
  Arguments out;
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--help" || a == "-h") {
      out.help = true;
      continue;
    }
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      std::string name = a.substr(2), value;
      bool has_inline = false;
      const size_t eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_inline = true;
      }
      const OptionSpec* opt = nullptr;
      for (const OptionSpec& o : spec.options)
        if (o.name == name) opt = &o;
      if (!opt && !spec.allow_extra_options) throw UsageError("unknown option --" + name);
      const bool takes_value = opt ? opt->takes_value : true;
      if (takes_value) {
        if (!has_inline) {
          if (k + 1 >= args.size()) throw UsageError("--" + name + " needs a value");
          value = args[++k];
        }
        if (opt)
          out.values[name] = value;
        else
          out.extra.emplace_back(name, value);
      } else {
        if (has_inline) throw UsageError("--" + name + " takes no value");
        out.flags[name] = true;
      }
      continue;
    }
    out.positional.push_back(a);
  }
  if (out.help) return out;
  const int n = static_cast<int>(out.positional.size());
  if (n < spec.min_positional) throw UsageError("missing argument; usage: " + spec.usage);
  if (spec.max_positional >= 0 && n > spec.max_positional)
    throw UsageError("unexpected argument \"" + out.positional[spec.max_positional] + "\"; usage: " + spec.usage);
  return out;
}

std::string HelpText(const VerbSpec& spec) {
  std::string out = "usage: " + spec.usage + "\n\n" + spec.summary + "\n";
  if (!spec.options.empty()) {
    out += "\noptions:\n";
    for (const OptionSpec& o : spec.options) {
      std::string left = "  --" + o.name + (o.takes_value ? " " + o.value_name : "");
      if (left.size() < 28) left.resize(28, ' ');
      out += left + " " + o.help + "\n";
    }
    out += "  --help                     this text\n";
  }
  if (!spec.details.empty()) out += "\n" + spec.details;
  if (out.back() != '\n') out += "\n";
  return out;
}

}  // namespace gdch::cli

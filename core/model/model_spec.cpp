#include "core/model/model_spec.h"

#include <cerrno>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/base/input_error.h"

namespace gdch {
namespace {

OptionValue ReadValue(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (!text.empty() && end == text.c_str() + text.size() && errno == 0) return v;
  return text;
}

}  // namespace

ModelSpec ParseModelSpec(const std::string& text, const ModelRegistry& registry, const std::string& where) {
  ModelSpec spec;
  spec.label = text;
  std::stringstream parts(text);
  std::getline(parts, spec.model, ':');
  const BehaviourModel* model = registry.Find(spec.model);
  if (!model)
    throw InputError(where, "unknown model \"" + spec.model + "\" (models: " + registry.NameList() + ")");
  std::map<std::string, OptionValue>& options = spec.option_values;
  std::string option;
  while (std::getline(parts, option, ':')) {
    const size_t eq = option.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(where, "\"" + option + "\" in \"" + text + "\": expected OPTION=VALUE");
    options[option.substr(0, eq)] = ReadValue(option.substr(eq + 1));
  }
  if (options.empty()) return spec;
  try {
    spec.options = model->ParseOptions(options, spec.model);
  } catch (const InputError& e) {
    throw InputError(where, e.what());  // "qlk/lambda: ..." after the option's name
  }
  return spec;
}

}  // namespace gdch

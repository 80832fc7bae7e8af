// libFuzzer target: an estimate.json (what gdch render --view population and the studio's
// Population panel read) must be read or rejected with InputError; what is read must write
// back to the same tables and read again to the same estimate.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/input_error.h"
#include "core/io/estimate_files.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const gdch::PopulationEstimate e = gdch::ParseEstimateJson(text, "fuzz.json");
    gdch::EstimateOptions options;
    const gdch::PopulationEstimate back = gdch::ParseEstimateJson(gdch::EstimateJson(e, options), "back.json");
    if (gdch::EstimateWeightsCsv(back) != gdch::EstimateWeightsCsv(e) ||
        gdch::EstimateCellsCsv(back) != gdch::EstimateCellsCsv(e) ||
        gdch::EstimateModelWeightsCsv(back) != gdch::EstimateModelWeightsCsv(e) ||
        gdch::EstimateFitsCsv(back) != gdch::EstimateFitsCsv(e))
      __builtin_trap();
  } catch (const gdch::InputError&) {
  }
  return 0;
}

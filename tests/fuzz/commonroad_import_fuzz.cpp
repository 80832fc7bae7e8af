// libFuzzer target for the CommonRoad import: any text must import as a scenario (which the
// import checks) or be refused with InputError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. Each input is imported with every option set of
// CommonRoadImportRuns.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/input_error.h"
#include "core/data/commonroad_import.h"
#include "tests/fuzz/commonroad_import_runs.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const gdch::CommonRoadImportOptions& options : gdch::fuzz::CommonRoadImportRuns()) {
    try {
      gdch::ImportCommonRoad(text, "commonroad.xml", options);  // (it checks what it builds)
    } catch (const gdch::InputError&) {
    }
  }
  return 0;
}

// libFuzzer target for the CommonRoad import: any text must import as a scenario (which the
// import checks) or be refused with InputError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. Each input is imported twice: every vehicle at step 0, and those
// within 30 m of the origin at 0.1 s.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/base/input_error.h"
#include "core/data/commonroad_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gdch::CommonRoadImportOptions near;
  near.time_s = 0.1;
  near.near = gdch::Vec2(0, 0);
  near.radius_m = 30.0;
  for (const gdch::CommonRoadImportOptions& options : {gdch::CommonRoadImportOptions{}, near}) {
    try {
      gdch::ImportCommonRoad(text, "commonroad.xml", options);  // (it checks what it builds)
    } catch (const gdch::InputError&) {
    }
  }
  return 0;
}

// libFuzzer targets for the dataset readers: a track file must read or be rejected with
// InputError; anything else (another exception, a crash, a sanitizer report, a hang) is a
// bug. One source, four targets, chosen by GDCH_FUZZ_FORMAT at compile time; the inD
// target fuzzes the tracks file beside fixed meta files, the CommonRoad target the XML.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/base/input_error.h"
#include "core/data/commonroad_format.h"
#include "core/data/game_extraction.h"
#include "core/data/ind_format.h"
#include "core/data/interaction_format.h"
#include "core/data/ngsim_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
#if GDCH_FUZZ_FORMAT == 0
    std::istringstream meta("recordingId,frameRate\n1,25\n");
    std::istringstream tracks_meta(
        "recordingId,trackId,width,length,class\n1,0,1.8,4.5,car\n1,1,1.9,4.6,car\n1,2,0,0,"
        "pedestrian\n");
    const gdch::Recording rec = gdch::ReadIndRecording(meta, "m", tracks_meta, "tm", in, "t");
#elif GDCH_FUZZ_FORMAT == 1
    const gdch::Recording rec = gdch::ReadInteractionRecording(in, "vehicle_tracks_000.csv");
#elif GDCH_FUZZ_FORMAT == 2
    const gdch::Recording rec = gdch::ReadNgsimRecording(in, "ngsim.csv");
#else
    const gdch::Recording rec = gdch::ReadCommonRoadRecording(in.str(), "commonroad.xml");
#endif
    // whatever was read, extraction must handle it
    gdch::ExtractGames(rec, gdch::ExtractionOptions{});
  } catch (const gdch::InputError&) {
  }
  return 0;
}

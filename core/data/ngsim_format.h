// NGSIM arterial trajectory data (Lankershim Boulevard, Peachtree Street): Vehicle_ID,
// Frame_ID, Total_Frames, Global_Time, Local_X, Local_Y, ..., v_Length, v_Width, v_Class,
// v_Vel, v_Acc, Lane_ID, ..., Int_ID, Section_ID, Direction, Movement, ... Published in
// feet, feet per second (squared) and milliseconds at 10 Hz; gdch converts to SI.
#pragma once

#include <istream>
#include <string>

#include "core/data/recording.h"

namespace gdch {

/// Feet to metres (exact, international foot).
inline constexpr double kMetresPerFoot = 0.3048;

/// Reads one NGSIM file (comma-separated, or the original whitespace-separated text); `name`
/// is used in messages and its stem as the recording id. Time is Global_Time [ms] from the
/// file's earliest row; positions are (Local_X, Local_Y) in metres, a right-handed frame
/// (x across, y along the corridor); heading is derived from the motion, as the data holds
/// none. Every v_Class (motorcycle, auto, truck) is a vehicle.
Recording ReadNgsimRecording(std::istream& in, const std::string& name);
Recording ReadNgsimRecording(const std::string& path);

/// A file in NGSIM's comma-separated layout for a recording (samples on a 10 Hz grid).
/// Direction (1 east, 2 north, 3 west, 4 south) is written from the initial heading and
/// Movement (1 through, 2 left, 3 right) from the heading change; columns gdch does not
/// model (zones, lanes, headways) are 0.
std::string NgsimFile(const Recording& recording);

}  // namespace gdch

// The per-row checks of the dataset readers: bounds, warnings, classes, frame grids, and
// what the readers report of the rows they skip.
#include <doctest/doctest.h>

#include <sstream>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/ind_format.h"
#include "core/data/interaction_format.h"
#include "core/data/ngsim_format.h"
#include "core/data/row_checks.h"
#include "core/data/text_table.h"
#include "tests/core/test_util.h"

namespace gdch {
namespace {

using test::ErrorOf;

const char* kHead = "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n";

Recording Interaction(const std::string& rows) {
  std::istringstream in(std::string(kHead) + rows);
  return ReadInteractionRecording(in, "v.csv");
}

TEST_CASE("row checks: the bounds of each quantity, at their edges") {
  // a row exactly at every upper bound is accepted: speed 70 m/s, length 30 m, width 5 m
  CHECK(Interaction("1,1,100,car,1000000,-1000000,70,0,6.283185307179586,30,5\n").tracks.size() ==
        1);
  // and at the lower ones: length 0.5 m, width 0.3 m
  CHECK(Interaction("1,1,100,car,0,0,0,0,-3.14,0.5,0.3\n").tracks.size() == 1);
  CHECK(ErrorOf([] { Interaction("1,1,100,car,0,0,0,0,0,0.49,1.8\n"); }) ==
        "v.csv: line 2, column 10 (length): expected a vehicle length in [0.5, 30] m, found 0.49");
  CHECK(ErrorOf([] { Interaction("1,1,100,car,0,0,0,0,0,4.5,5.01\n"); }) ==
        "v.csv: line 2, column 11 (width): expected a vehicle width in [0.3, 5] m, found 5.01");
  CHECK(ErrorOf([] { Interaction("1,1,100,car,0,1000000.5,0,0,0,4.5,1.8\n"); })
            .find("column 6 (y): expected a position within 1000 km") != std::string::npos);
}

TEST_CASE("row checks: implausible values are counted warnings, not errors") {
  const Recording rec = Interaction(
      "1,1,100,car,0,0,45,0,0,4.5,1.8\n"
      "1,2,200,car,4.5,0,45,0,0,4.5,1.8\n"
      "1,3,300,car,9,0,30,0,0,4.6,1.8\n"
      "2,1,100,truck,50,0,5,0,0,22,2.5\n");
  REQUIRE(rec.tracks.size() == 2);
  CHECK(rec.warnings.at("speed above 40 m/s") == 2);
  CHECK(rec.warnings.at("vehicle length above 20 m") == 1);
  // the first row's footprint is kept; a later different one is a warning
  CHECK(rec.warnings.at("footprint changes within a track") == 1);
  CHECK(rec.tracks[0].length_m == 4.5);
  CHECK(rec.warnings.size() == 3);
  // NGSIM's acceleration beyond 10 m/s^2 (40 ft/s^2 = 12.2 m/s^2)
  std::istringstream n(
      "Vehicle_ID,Frame_ID,Global_Time,Local_X,Local_Y,v_Length,v_Width,v_Class,v_Vel,v_Acc\n"
      "1,1,100,0,0,15,6,2,30,40\n1,2,200,0,3,15,6,2,30,-5\n");
  const Recording ngsim = ReadNgsimRecording(n, "n.csv");
  CHECK(ngsim.warnings.at("acceleration beyond 10 m/s^2") == 1);
}

TEST_CASE("row checks: classes without case, skipped rows counted by class as written") {
  const Recording rec = Interaction(
      "1,1,100,Car,0,0,5,0,0,4.5,1.8\n"
      "1,2,200,CAR,0.5,0,5,0,0,4.5,1.8\n"
      "2,1,100,pedestrian/bicycle,9,9,1,0,0,1,1\n"
      "2,2,200,pedestrian/bicycle,9,9.1,1,0,0,1,1\n"
      "3,1,100,Bicycle,20,9,1,0,0,1,1\n");
  REQUIRE(rec.tracks.size() == 1);
  CHECK(rec.tracks[0].agent_class == "Car");
  CHECK(rec.tracks[0].samples.size() == 2);
  CHECK(rec.skipped_tracks == 2);
  CHECK(rec.skipped_rows_by_class.at("pedestrian/bicycle") == 2);
  CHECK(rec.skipped_rows_by_class.at("Bicycle") == 1);
  // inD classes too
  std::istringstream rm("recordingId,locationId,frameRate\n3,4,25\n");
  std::istringstream tm("recordingId,trackId,width,length,class\n3,1,1.8,4.5,Truck_Bus\n"
                        "3,2,0,0,pedestrian\n");
  std::istringstream t(
      "recordingId,trackId,frame,xCenter,yCenter,heading,xVelocity,yVelocity\n"
      "3,1,0,1,2,0,1,0\n3,2,0,5,5,0,1,0\n3,2,1,5,5.1,0,1,0\n");
  const Recording ind = ReadIndRecording(rm, "rm.csv", tm, "tm.csv", t, "t.csv");
  CHECK(ind.tracks.size() == 1);
  CHECK(ind.location == "4");
  CHECK(ind.skipped_rows_by_class.at("pedestrian") == 2);
  CHECK(IsKnownClass("MotorCycle", InteractionVehicleTypes()));
  CHECK_FALSE(IsKnownClass("cars", InteractionVehicleTypes()));
  CHECK(ClassList(InteractionVehicleTypes()) == "car, truck, bus, motorcycle");
}

TEST_CASE("row checks: frame numbers on the timestamps' grid") {
  // the dataset's own convention (frame k at k * 100 ms) and a shifted one both hold a grid
  CHECK(Interaction("1,1,100,car,0,0,5,0,0,4.5,1.8\n1,2,200,car,0.5,0,5,0,0,4.5,1.8\n")
            .tracks[0]
            .samples.size() == 2);
  CHECK(Interaction("1,1,0,car,0,0,5,0,0,4.5,1.8\n1,3,200,car,1,0,5,0,0,4.5,1.8\n")
            .tracks[0]
            .samples.size() == 2);
  // a frame that skips ahead of its timestamp, on any track
  CHECK(ErrorOf([] {
          Interaction("1,1,100,car,0,0,5,0,0,4.5,1.8\n2,3,200,car,9,0,5,0,0,4.5,1.8\n");
        }) == "v.csv: line 3, column 2 (frame_id): frame 3 at 200 ms is off the file's grid of one "
              "frame per 100 ms (its first row puts frame 0 at 0 ms)");
}

TEST_CASE("CsvStream counts its data rows, TextTable quotes free text as RFC 4180 asks") {
  std::istringstream in("a,b\n1,2\n\n3,4\n");
  CsvStream csv(in, "c.csv");
  CHECK(csv.rows() == 0);
  while (csv.Next()) {
  }
  CHECK(csv.rows() == 2);
  CHECK(TextTable::Quoted("plain") == "plain");
  CHECK(TextTable::Quoted("a, b") == "\"a, b\"");
  CHECK(TextTable::Quoted("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(TextTable::Quoted("two\nlines") == "\"two\nlines\"");
}

}  // namespace
}  // namespace gdch

// The dataset readers on hand-written fixtures with the datasets' published headers and
// units (tests/data/datasets), on malformed inputs, and on what the writers wrote.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/base/input_error.h"
#include "core/data/csv_stream.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"
#include "core/data/ind_format.h"
#include "core/data/interaction_format.h"
#include "core/data/ngsim_format.h"
#include "core/base/atomic_file.h"
#include "tests/core/test_util.h"

namespace gdch {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Fixture(const std::string& name) {
  return test::SourcePath("tests/data/datasets/" + name);
}

using test::ErrorOf;

Recording ReadIndText(const std::string& rec_meta, const std::string& tracks_meta,
                      const std::string& tracks) {
  std::istringstream a(rec_meta), b(tracks_meta), c(tracks);
  return ReadIndRecording(a, "rm.csv", b, "tm.csv", c, "t.csv");
}

const char* kIndRecMeta = "recordingId,frameRate\n3,25\n";
const char* kIndTracksMeta = "recordingId,trackId,width,length,class\n3,1,1.8,4.5,car\n";
const char* kIndHeader = "recordingId,trackId,frame,xCenter,yCenter,heading,xVelocity,yVelocity\n";

TEST_CASE("inD reader: units, classes, frame order and the meta join") {
  const Recording rec = ReadIndRecording(Fixture("ind/07_tracks.csv"));
  CHECK(rec.dataset == "ind");
  CHECK(rec.id == "7");
  CHECK(rec.frame_rate_hz == 25.0);
  // the pedestrian is skipped, car and truck_bus kept
  REQUIRE(rec.tracks.size() == 2);
  CHECK(rec.skipped_tracks == 1);
  const RecordedTrack& car = rec.tracks[0];
  CHECK(car.id == 0);
  CHECK(car.agent_class == "car");
  CHECK(car.length_m == 4.6);
  CHECK(car.width_m == 1.9);
  REQUIRE(car.samples.size() == 3);
  // frames 0, 1, 2 at 25 Hz, rows were out of order
  CHECK(car.samples[1].t_s == doctest::Approx(0.04));
  CHECK(car.samples[1].y_m == doctest::Approx(-19.8));
  CHECK(car.samples[2].y_m == doctest::Approx(-19.6));
  // heading 90 degrees is pi/2; speed from the velocity components; lonAcceleration kept
  CHECK(car.samples[0].heading_rad == doctest::Approx(kPi / 2));
  CHECK(car.samples[2].speed_mps == doctest::Approx(5.08));
  CHECK(car.samples[0].accel_mps2 == doctest::Approx(1.0));
  const RecordedTrack& truck = rec.tracks[1];
  CHECK(truck.agent_class == "truck_bus");
  CHECK(truck.samples[0].t_s == doctest::Approx(0.04));
  CHECK(truck.samples[0].heading_rad == doctest::Approx(kPi));
  CHECK(truck.samples[0].speed_mps == doctest::Approx(5.0));  // hypot(-3, -4)
}

TEST_CASE("inD reader: malformed files name file, line, column and what was expected") {
  CHECK(ErrorOf([] { ReadIndText("recordingId\n3\n", kIndTracksMeta, kIndHeader); }) ==
        "rm.csv: line 1: missing column 'frameRate' (the header has: recordingId)");
  CHECK(ErrorOf([] { ReadIndText("recordingId,frameRate\n3,0\n", kIndTracksMeta, kIndHeader); }) ==
        "rm.csv: line 2, column 2 (frameRate): expected a frame rate in (0, 1000] Hz, found 0");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, kIndTracksMeta,
                      std::string(kIndHeader) + "3,1,0,1.0,2.0,abc,1,0\n");
        }) == "t.csv: line 2, column 6 (heading): expected a number, found 'abc'");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, kIndTracksMeta, std::string(kIndHeader) + "3,1,0,1.0,2.0\n");
        }) == "t.csv: line 2: expected 8 fields as in the header, found 5");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, kIndTracksMeta, std::string(kIndHeader) + "3,9,0,1,2,0,1,0\n");
        }) == "t.csv: line 2, column 2 (trackId): track 9 is not in tm.csv");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, kIndTracksMeta,
                      std::string(kIndHeader) + "3,1,4,1,2,0,1,0\n3,1,4,1,2,0,1,0\n");
        }) == "t.csv: track 1: two samples at the same time 0.160000 s");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, "recordingId,trackId,width,length,class\n3,1,-1.8,4.5,car\n",
                      kIndHeader);
        }) == "tm.csv: line 2, column 3 (width): expected a vehicle width in [0.3, 5] m, found -1.8");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, kIndTracksMeta, std::string(kIndHeader) + "3,1,0,1,nan,0,1,0\n");
        }) == "t.csv: line 2, column 5 (yCenter): expected a finite number, found 'nan'");
  CHECK(ErrorOf([] {
          ReadIndText(kIndRecMeta, kIndTracksMeta, std::string(kIndHeader) + "3,1,0.5,1,2,0,1,0\n");
        }) == "t.csv: line 2, column 3 (frame): expected an integer, found '0.5'");
  CHECK(ErrorOf([] { ReadIndText(kIndRecMeta, kIndTracksMeta, ""); }) ==
        "t.csv: empty file, expected a header line");
  CHECK(ErrorOf([] { ReadIndRecording("/nonexistent/01_tracks.csv"); }).find("cannot open file") !=
        std::string::npos);
}

TEST_CASE("INTERACTION reader: milliseconds, radians, agent types") {
  const Recording rec = ReadInteractionRecording(Fixture("interaction/vehicle_tracks_003.csv"));
  CHECK(rec.id == "vehicle_tracks_003");
  CHECK_FALSE(rec.records_accel);
  REQUIRE(rec.tracks.size() == 2);  // the pedestrian/bicycle is skipped
  CHECK(rec.skipped_tracks == 1);
  const RecordedTrack& car = rec.tracks[0];
  REQUIRE(car.samples.size() == 3);
  CHECK(car.samples[0].t_s == doctest::Approx(0.1));
  CHECK(car.samples[0].speed_mps == doctest::Approx(5.0));
  CHECK(car.samples[0].heading_rad == doctest::Approx(0.9273));
  CHECK(car.length_m == 4.8);
  // acceleration from the speeds: (5.5 - 5.0) / 0.1 at the first sample, central after
  CHECK(car.samples[0].accel_mps2 == doctest::Approx(5.0));
  CHECK(car.samples[1].accel_mps2 == doctest::Approx(5.0));
  CHECK(rec.tracks[1].agent_class == "truck");
  std::istringstream bad("track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length\n");
  CHECK(ErrorOf([&] { ReadInteractionRecording(bad, "v.csv"); }).find("missing column 'width'") !=
        std::string::npos);
  std::istringstream zero(
      "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n1,1,100,car,0,0,0,"
      "0,0,0,1.8\n");
  CHECK(ErrorOf([&] { ReadInteractionRecording(zero, "v.csv"); }) ==
        "v.csv: line 2, column 10 (length): expected a vehicle length in [0.5, 30] m, found 0");
}

TEST_CASE("NGSIM reader: feet, feet per second and milliseconds to SI, heading from motion") {
  const Recording rec = ReadNgsimRecording(Fixture("ngsim/lankershim-sample.csv"));
  REQUIRE(rec.tracks.size() == 2);
  const RecordedTrack& car = rec.tracks[0];
  CHECK(car.id == 12);
  CHECK(car.agent_class == "auto");
  CHECK(car.length_m == doctest::Approx(15.0 * 0.3048));
  CHECK(car.width_m == doctest::Approx(6.0 * 0.3048));
  REQUIRE(car.samples.size() == 3);
  // Global_Time from the file's earliest row, in seconds
  CHECK(car.samples[0].t_s == doctest::Approx(0.0));
  CHECK(car.samples[2].t_s == doctest::Approx(0.2));
  CHECK(car.samples[0].x_m == doctest::Approx(3.048));
  CHECK(car.samples[2].y_m == doctest::Approx(110.03 * 0.3048));
  CHECK(car.samples[1].speed_mps == doctest::Approx(50.3 * 0.3048));
  CHECK(car.samples[0].accel_mps2 == doctest::Approx(3.0 * 0.3048));
  // it moves along +y (Local_Y): heading pi/2
  CHECK(car.samples[1].heading_rad == doctest::Approx(kPi / 2));
  const RecordedTrack& truck = rec.tracks[1];
  CHECK(truck.agent_class == "truck");
  CHECK(truck.length_m == doctest::Approx(40.0 * 0.3048));
  std::istringstream bad_class(
      "Vehicle_ID,Frame_ID,Global_Time,Local_X,Local_Y,v_Length,v_Width,v_Class,v_Vel,v_Acc\n1,1,"
      "100,0,0,15,6,7,0,0\n");
  CHECK(ErrorOf([&] { ReadNgsimRecording(bad_class, "n.csv"); }) ==
        "n.csv: line 2, column 8 (v_Class): expected v_Class 1 (motorcycle), 2 (auto) or 3 "
        "(truck), found 7");
  // the original whitespace-separated release reads the same
  std::istringstream spaced(
      "Vehicle_ID Frame_ID Global_Time Local_X Local_Y v_Length v_Width v_Class v_Vel v_Acc\n"
      "1 0   0  10.0 20.0 15 6 2 10 0\n1 1 100 10.0 21.0 15 6 2 10 0\n");
  const Recording r2 = ReadNgsimRecording(spaced, "s.txt");
  REQUIRE(r2.tracks.size() == 1);
  CHECK(r2.tracks[0].samples[1].y_m == doctest::Approx(21.0 * 0.3048));
}

TEST_CASE("CsvStream: a long line without newline is refused, not held") {
  std::string text = "a,b\n" + std::string(2 << 20, 'x');
  std::istringstream in(text);
  CsvStream csv(in, "big.csv");
  CHECK(ErrorOf([&] { csv.Next(); }).find("line longer than") != std::string::npos);
  std::istringstream dup("a,a\n");
  CHECK(ErrorOf([&] { CsvStream c(dup, "d.csv"); }) ==
        "d.csv: line 1, column 2: column 'a' appears twice in the header");
  std::istringstream quoted("a,b\n\"1\",2\n");
  CsvStream q(quoted, "q.csv");
  CHECK(ErrorOf([&] { q.Next(); }) ==
        "q.csv: line 2, column 1 (a): quoted fields are not supported, found '\"1\"'");
}

// a recording with awkward values, on each format's frame grid
Recording SampleRecording(double rate) {
  Recording rec;
  rec.id = "05";
  rec.frame_rate_hz = rate;
  for (int id = 1; id <= 3; ++id) {
    RecordedTrack t;
    t.id = id;
    t.agent_class = "car";
    t.length_m = 4.0 + 0.1 * id;
    t.width_m = 1.7 + 0.01 * id;
    for (int f = 10 * id; f < 10 * id + 30; ++f) {
      const double u = f / rate;
      const double heading = 0.3 * id + 0.05 * u;
      t.samples.push_back(
          {u, 100.0 * id + 7.1 * u, -50.0 + 3.3 * u * u, heading, 7.1 + 0.2 * u, 0.2});
    }
    rec.tracks.push_back(t);
  }
  return rec;
}

TEST_CASE("writers and readers agree: reading back a written recording gives the same tracks") {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "gdch_readers_roundtrip").string();
  std::filesystem::remove_all(dir);
  for (DatasetFormat format :
       {DatasetFormat::kInd, DatasetFormat::kInteraction, DatasetFormat::kNgsim}) {
    CAPTURE(DatasetFormatName(format));
    const double rate = format == DatasetFormat::kInd ? 25.0 : 10.0;
    const Recording rec = SampleRecording(rate);
    const std::string sub = dir + "/" + DatasetFormatName(format);
    WriteRecording(rec, format, sub);
    const std::vector<RecordingSource> found = FindRecordings(sub, format);
    REQUIRE(found.size() == 1);
    const Recording back = ReadRecording(found[0]);
    REQUIRE(back.tracks.size() == rec.tracks.size());
    // NGSIM's clock starts at the earliest row
    const double shift = format == DatasetFormat::kNgsim ? rec.tracks[0].samples[0].t_s : 0.0;
    for (size_t k = 0; k < rec.tracks.size(); ++k) {
      const RecordedTrack& a = rec.tracks[k];
      const RecordedTrack& b = back.tracks[k];
      CHECK(b.id == a.id);
      CHECK(b.length_m == doctest::Approx(a.length_m).epsilon(1e-12));
      CHECK(b.width_m == doctest::Approx(a.width_m).epsilon(1e-12));
      REQUIRE(b.samples.size() == a.samples.size());
      for (size_t i = 0; i < a.samples.size(); ++i) {
        CHECK(b.samples[i].t_s == doctest::Approx(a.samples[i].t_s - shift).epsilon(1e-9));
        CHECK(b.samples[i].x_m == doctest::Approx(a.samples[i].x_m).epsilon(1e-12));
        CHECK(b.samples[i].y_m == doctest::Approx(a.samples[i].y_m).epsilon(1e-12));
        CHECK(b.samples[i].speed_mps == doctest::Approx(a.samples[i].speed_mps).epsilon(1e-12));
        // NGSIM has no heading column: derived from the motion, whose direction is
        // atan2(dy/du, dx/du) = atan2(6.6 u, 7.1) (inner samples: central differences)
        const double u = a.samples[i].t_s;
        const bool inner = i > 0 && i + 1 < a.samples.size();
        if (format != DatasetFormat::kNgsim)
          CHECK(std::fabs(std::remainder(b.samples[i].heading_rad - a.samples[i].heading_rad,
                                         2 * kPi)) < 1e-9);
        else if (inner)
          CHECK(b.samples[i].heading_rad ==
                doctest::Approx(std::atan2(6.6 * u, 7.1)).epsilon(0.01));
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("FindRecordings: files by format, and clear errors") {
  CHECK(FindRecordings(Fixture("ind"), DatasetFormat::kInd).size() == 1);
  CHECK(FindRecordings(Fixture("interaction"), DatasetFormat::kInteraction).size() == 1);
  CHECK(FindRecordings(Fixture("ngsim"), DatasetFormat::kNgsim).size() == 1);
  CHECK(ErrorOf([] {
          FindRecordings(Fixture("ind"), DatasetFormat::kInteraction);
        }).find("no interaction recording here") != std::string::npos);
  CHECK(ErrorOf([] { FindRecordings("/nonexistent-gdch", DatasetFormat::kInd); }) ==
        "/nonexistent-gdch: no such file or folder");
}

TEST_CASE("dataset fuzz regressions read and extract, or fail with an InputError") {
  int replayed = 0;
  for (const char* format : {"ind", "interaction", "ngsim"}) {
    const std::filesystem::path dir =
        test::SourcePath(std::string("tests/data/fuzz-regressions/") + format);
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      CAPTURE(e.path().string());
      std::istringstream in(ReadFile(e.path().string()));
      try {
        Recording rec;
        if (std::string(format) == "ind") {
          std::istringstream meta("recordingId,frameRate\n1,25\n");
          std::istringstream tracks_meta(
              "recordingId,trackId,width,length,class\n1,0,1.8,4.5,car\n1,1,1.9,4.6,car\n");
          rec = ReadIndRecording(meta, "m", tracks_meta, "tm", in, "t");
        } else if (std::string(format) == "interaction") {
          rec = ReadInteractionRecording(in, "v.csv");
        } else {
          rec = ReadNgsimRecording(in, "n.csv");
        }
        ExtractGames(rec, ExtractionOptions{});
      } catch (const InputError& e) {
        CHECK_FALSE(e.message().empty());
      }
      ++replayed;
    }
  }
  CHECK(replayed >= 1);
}

}  // namespace
}  // namespace gdch

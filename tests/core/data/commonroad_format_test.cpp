// CommonRoad scenarios read as recordings: the shipped files' tracks against the numbers in
// them (counted by an independent reading), their extraction's reasons, and every kind of
// broken file refused with its line and element.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/base/input_error.h"
#include "core/data/commonroad_format.h"
#include "core/data/dataset_format.h"
#include "core/data/game_extraction.h"

using namespace gdch;

namespace {

std::string Data(const std::string& name) { return std::string(GDCH_SOURCE_DIR) + "/tests/data/commonroad/" + name; }

const RecordedTrack* Track(const Recording& r, int64_t id) {
  for (const RecordedTrack& t : r.tracks)
    if (t.id == id) return &t;
  return nullptr;
}

// a minimal 2020a file with one vehicle whose initial state is `state`
std::string OneVehicle(const std::string& shape, const std::string& state, const std::string& type = "car") {
  return "<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"2020a\" benchmarkID=\"T-1\" timeStepSize=\"0.1\">\n"
         "  <dynamicObstacle id=\"7\">\n    <type>" + type + "</type>\n    <shape>" + shape + "</shape>\n"
         "    <initialState>" + state + "</initialState>\n  </dynamicObstacle>\n</commonRoad>\n";
}
const std::string kRect = "<rectangle><length>4.5</length><width>1.8</width></rectangle>";
const std::string kState =
    "<position><point><x>1</x><y>2</y></point></position><orientation><exact>0.5</exact></orientation>"
    "<time><exact>0</exact></time><velocity><exact>3</exact></velocity>";

std::string Refusal(const std::string& text) {
  try {
    ReadCommonRoadRecording(text, "t.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("CommonRoad 2020a: every dynamic obstacle a track, as the file holds it") {
  const Recording r = ReadCommonRoadRecordingFile(Data("USA_Peach-4_8_T-1.xml"));
  CHECK(r.dataset == "commonroad");
  CHECK(r.id == "USA_Peach-4_8_T-1");
  CHECK(r.frame_rate_hz == doctest::Approx(10.0));
  CHECK(r.records_accel);
  REQUIRE(r.tracks.size() == 9);
  CHECK(r.skipped_tracks == 0);
  // obstacle 507: a 4.572 x 2.0422 m car, its initial state and two trajectory states
  const RecordedTrack* t = Track(r, 507);
  REQUIRE(t);
  CHECK(t->agent_class == "car");
  CHECK(t->length_m == 4.572);
  CHECK(t->width_m == 2.0422);
  REQUIRE(t->samples.size() == 3);
  CHECK(t->samples[0].x_m == -8.1864);
  CHECK(t->samples[0].y_m == 14.4662);
  CHECK(t->samples[0].heading_rad == -2.7699);
  CHECK(t->samples[0].speed_mps == 6.9799);
  CHECK(t->samples[2].t_s == doctest::Approx(0.2));
  CHECK(t->samples[2].x_m == -9.1267);
  // the tracks' lengths, sorted: 3, 10, 21, 29 and five of 61 states (6 s)
  std::multiset<size_t> lengths;
  double last = 0;
  for (const RecordedTrack& k : r.tracks) {
    lengths.insert(k.samples.size());
    last = std::max(last, k.samples.back().t_s);
  }
  CHECK(lengths == std::multiset<size_t>{3, 10, 21, 29, 61, 61, 61, 61, 61});
  CHECK(last == doctest::Approx(6.0));
}

TEST_CASE("CommonRoad 2018b: obstacles whose role is dynamic") {
  const Recording r = ReadCommonRoadRecordingFile(Data("USA_Lanker-1_1_T-1.xml"));
  CHECK(r.id == "USA_Lanker-1_1_T-1");
  REQUIRE(r.tracks.size() == 24);
  const RecordedTrack* t = Track(r, 1213);
  REQUIRE(t);
  CHECK(t->length_m == 3.1699);
  CHECK(t->width_m == 2.0726);
  REQUIRE(t->samples.size() == 41);
  CHECK(t->samples[0].speed_mps == 9.6378);
  CHECK(t->samples[0].accel_mps2 == 0.31699);
  CHECK(t->samples[40].t_s == doctest::Approx(4.0));
  size_t short_tracks = 0;
  for (const RecordedTrack& k : r.tracks) short_tracks += k.samples.size() < 41;
  CHECK(short_tracks == 2);  // 9 and 27 states; every other track 41
}

TEST_CASE("CommonRoad recordings found in a folder and extracted, every skipped pair with its reason") {
  const std::vector<RecordingSource> found = FindRecordings(Data(""), DatasetFormat::kCommonRoad);
  REQUIRE(found.size() == 2);  // the two .xml files, not README.md nor LICENSE.txt
  // 4 and 6 s of traffic: no games (a game needs both vehicles near the conflict for a
  // decision period); what is not a game is reported, one reason per candidate pair
  std::map<std::string, int64_t> reasons;
  int64_t pairs = 0, games = 0;
  for (const RecordingSource& s : found) {
    const ExtractionReport report = ExtractGames(ReadRecording(s), ExtractionOptions{}, 1);
    for (const SkippedPair& p : report.skipped) ++reasons[SkipReasonName(p.reason)];
    pairs += report.candidate_pairs;
    games += static_cast<int64_t>(report.games.size());
  }
  int64_t skipped = 0;
  for (const auto& [reason, n] : reasons) skipped += n;
  CHECK(games + skipped == pairs);
  // Lankershim's right-turner and its 14 straight tracks, none the traffic it merges into
  CHECK(pairs == 14);
  CHECK(reasons == std::map<std::string, int64_t>{{"not_merged_into", 14}});
}

TEST_CASE("CommonRoad: a broken file is refused with its line and the element's path") {
  CHECK(Refusal("<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">\n<dynamicObstacle id=\"1\">\n</commonRoad>")
            .rfind("t.xml: line 3: malformed XML", 0) == 0);
  CHECK(Refusal("<?xml version=\"1.0\"?>\n<OpenSCENARIO/>\n").rfind("t.xml: line 1: not a CommonRoad file", 0) == 0);
  CHECK(Refusal("<commonRoad commonRoadVersion=\"2017a\" timeStepSize=\"0.1\"/>").find("commonRoadVersion \"2017a\"") !=
        std::string::npos);
  CHECK(Refusal("<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"-1\"/>").find("positive timeStepSize") !=
        std::string::npos);
  CHECK(Refusal(OneVehicle(kRect, kState)) == "");  // the minimal file itself is fine
  const std::string no_velocity =
      "<position><point><x>1</x><y>2</y></point></position><orientation><exact>0.5</exact></orientation>"
      "<time><exact>0</exact></time>";
  CHECK(Refusal(OneVehicle(kRect, no_velocity)) ==
        "t.xml: line 6: /commonRoad/dynamicObstacle[@id='7']/initialState: missing <velocity>");
  std::string nan_x = kState;
  nan_x.replace(nan_x.find("<x>1</x>"), 8, "<x>nan</x>");
  CHECK(Refusal(OneVehicle(kRect, nan_x)).find("/initialState/position/point/x: expected a finite number, found \"nan\"") !=
        std::string::npos);
  CHECK(Refusal(OneVehicle("<rectangle><length>0</length><width>1.8</width></rectangle>", kState))
            .find("/shape/rectangle: expected a positive length and width") != std::string::npos);
  CHECK(Refusal(OneVehicle("<circle><radius>1</radius></circle>", kState))
            .find("/shape: expected one <rectangle>") != std::string::npos);
  std::string interval = kState;
  interval.replace(interval.find("<exact>3</exact>"), 16, "<intervalStart>2</intervalStart><intervalEnd>4</intervalEnd>");
  CHECK(Refusal(OneVehicle(kRect, interval)).find("/initialState/velocity: an interval") != std::string::npos);
  std::string fraction = kState;
  fraction.replace(fraction.find("<time><exact>0</exact>"), 22, "<time><exact>0.5</exact>");
  CHECK(Refusal(OneVehicle(kRect, fraction)).find("expected a whole time step") != std::string::npos);
  // a pedestrian is skipped and counted, not refused
  const Recording walker = ReadCommonRoadRecording(OneVehicle(kRect, kState, "pedestrian"), "t.xml");
  CHECK(walker.tracks.empty());
  CHECK(walker.skipped_tracks == 1);
  CHECK(walker.skipped_rows_by_class.at("pedestrian") == 1);
}

// Refusals in the user's terms: field labels with their range, vehicles by id and name, and
// where a vehicle about to be deleted is still named.
#include <doctest/doctest.h>

#include "app/studio/app_state.h"
#include "app/studio/user_messages.h"
#include "tests/core/test_util.h"

namespace gdch::studio {

TEST_CASE("a number outside a field's range is refused with the label, the range and the value") {
  CHECK(NumberFieldRefusal("speed [m/s]", 30.0, 0.0, 60.0).empty());
  CHECK(NumberFieldRefusal("speed [m/s]", 0.0, 0.0, 60.0).empty());  // the ends are allowed
  CHECK(NumberFieldRefusal("speed [m/s]", 75.0, 0.0, 60.0) ==
        "speed [m/s] must be from 0 to 60, and 75 is above it: type a value in that range");
  CHECK(NumberFieldRefusal("width [m]", 0.2, 0.5, 4.0) ==
        "width [m] must be from 0.5 to 4, and 0.2 is below it: type a value in that range");
}

TEST_CASE("checker messages name vehicles, fields and sections instead of JSON pointers") {
  const Scenario s = test::Shipped("lt");  // V1 left-turner, V2 oncoming
  CHECK(InUserTerms(s, "/vehicles/1/speed_mps: 99 is out of range for /vehicles/1/speed_mps: expected [0, 60]") ==
        "V2 (oncoming), speed [m/s]: 99 is out of range for /vehicles/1/speed_mps: expected [0, 60]");
  CHECK(InUserTerms(s, "/vehicles/0: footprints overlap") == "V1 (left-turner): footprints overlap");
  CHECK(InUserTerms(s, "/success/turning_vehicle: no vehicle with id 1") ==
        "the success condition (turning_vehicle): no vehicle with id 1");
  CHECK(InUserTerms(s, "/sweep/2/range: expected 3 numbers") == "sweep axis 3: expected 3 numbers");
  CHECK(InUserTerms(s, "/game/dt_p_s: must divide dt_h_s") == "the game settings (dt_p_s): must divide dt_h_s");
  CHECK(InUserTerms(s, "a plain message") == "a plain message");
  // through AppState: an edit the checker refuses comes back in these words
  AppState state(test::Shipped("lt"));
  const std::string e = state.SetNumber("/vehicles/1/speed_mps", 99.0);
  CHECK(e.rfind("V2 (oncoming), speed [m/s]: ", 0) == 0);
  CHECK(e.find("expected [0, 60]") != std::string::npos);
}

TEST_CASE("deleting a vehicle still named by the success condition or a sweep axis says where") {
  // IC: the left-turner (id 1) is the success condition's turning vehicle
  AppState ic(test::Shipped("ic"));
  const Scenario before = ic.scenario();
  REQUIRE(ic.scenario().success.turning_vehicle == ic.scenario().vehicles[0].id);
  const std::vector<std::string> refs = VehicleReferences(ic.scenario(), 0);
  REQUIRE_FALSE(refs.empty());
  CHECK(refs[0] == "the success condition (turning vehicle)");
  const std::string e = ic.DeleteVehicle(0);
  CHECK(e.rfind("V1 (left-turner): cannot be deleted while the success condition (turning vehicle)", 0) == 0);
  CHECK(ic.scenario().vehicles.size() == before.vehicles.size());
  CHECK_FALSE(ic.history().CanUndo());
}

TEST_CASE("deleting a vehicle keeps every other vehicle's sweep axes on that vehicle") {
  // three vehicles on two crossing roads, an axis on the third; delete the second
  Scenario s = test::Crossing(2, 2);
  VehicleDef third = s.vehicles[1];
  third.id = 3;
  third.s0_m = 5;
  s.vehicles.push_back(third);
  s.sweep.push_back({"/vehicles/2/speed_mps", {8.0, 10.0}});
  AppState state(s);
  CHECK(VehicleReferences(state.scenario(), 1).empty());
  REQUIRE(state.DeleteVehicle(1).empty());
  REQUIRE(state.scenario().vehicles.size() == 2);
  CHECK(state.scenario().sweep[0].field == "/vehicles/1/speed_mps");  // still vehicle id 3
  CHECK(state.scenario().vehicles[1].id == 3);
}

}  // namespace gdch::studio

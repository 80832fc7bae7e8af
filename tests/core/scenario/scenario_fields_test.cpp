#include <doctest/doctest.h>

#include "core/scenario/scenario_fields.h"
#include "tests/core/test_util.h"

using namespace gdch;

TEST_CASE("numeric fields by JSON pointer") {
  Scenario s = test::Shipped("lt");
  std::string error;
  CHECK(SetNumericField(s, "/vehicles/1/speed_mps", 12.5, &error));
  CHECK(s.vehicles[1].speed_mps == 12.5);
  double v = 0;
  CHECK(GetNumericField(s, "/vehicles/1/speed_mps", &v, &error));
  CHECK(v == 12.5);
  CHECK(SetNumericField(s, "/game/discount", 0.9, &error));
  CHECK(s.game.discount == 0.9);
  CHECK_FALSE(SetNumericField(s, "/vehicles/0/gamma", 1.5, &error));
  CHECK(error == "1.5 is out of range for /vehicles/0/gamma: expected [-1, 1]");
  CHECK_FALSE(SetNumericField(s, "/vehicles/9/gamma", 0.5, &error));
  CHECK(error == "no vehicle at index 9 (the scenario has 2)");
  CHECK_FALSE(SetNumericField(s, "/vehicles/x/gamma", 0.5, &error));
  CHECK_FALSE(SetNumericField(s, "/game/dt_p_s", 1.0, &error));
  CHECK_FALSE(SetNumericField(s, "/game/discount", 0.0, &error));
}

#include <doctest/doctest.h>

#include <cmath>

#include "core/utility/safety_curve.h"

using namespace gdch;

TEST_CASE("logistic safety on the footprint gap at known points") {
  const SafetyCurve u(SafetyCurveConfig{}, 0.1);  // midpoint 1 m, steepness 3 /m
  CHECK(u.distance_kind() == SafetyDistance::kFootprintGap);
  CHECK(u(0.0) == -1.0);
  CHECK(u(0.1) == -1.0);
  CHECK(u(-2.0) == -1.0);
  // f(d) = 1 / (1 + exp(-3 (d - 1))); u = -1 + 2 (f(d) - f(0.1)) / (1 - f(0.1))
  const double f_crash = 1.0 / (1.0 + std::exp(3.0 * 0.9));
  CHECK(u(1.0) == doctest::Approx(-1.0 + 2.0 * (0.5 - f_crash) / (1.0 - f_crash)));
  CHECK(u(1.0) == doctest::Approx(-0.067).epsilon(1e-2));
  // passing a parked car (1.2 m) is fair, adjacent 3.5 m lanes (1.7 m) safe, half a metre not
  CHECK(u(1.2) == doctest::Approx(0.244).epsilon(1e-2));
  CHECK(u(1.7) == doctest::Approx(0.767).epsilon(1e-2));
  CHECK(u(0.5) == doctest::Approx(-0.745).epsilon(1e-2));
  CHECK(u(3.0) == doctest::Approx(0.995).epsilon(1e-2));
  CHECK(u(1000.0) == doctest::Approx(1.0));
  double previous = -1.0;
  for (double d = 0.1; d < 40.0; d += 0.05) {
    CHECK(u(d) >= previous);
    CHECK(u(d) <= 1.0);
    previous = u(d);
  }
}

TEST_CASE("the authors' erf safety on the centre distance") {
  SafetyCurveConfig c;
  c.preset = SafetyPreset::kAuthorsErf;
  const SafetyCurve u(c, 0.1);
  CHECK(u.distance_kind() == SafetyDistance::kCentreDistance);
  CHECK(u(0.0) == doctest::Approx(-1.0));       // (c + 2)^0 - 2
  CHECK(u(10.5) == 0.0);                        // erf(0)
  CHECK(u(16.5) == doctest::Approx(std::erf(1.0)));
  // continuous at the knee (7 m): both branches give erf(-3.5 / 6)
  CHECK(u(7.0) == doctest::Approx(std::erf(-3.5 / 6.0)));
  CHECK(u(7.0 - 1e-9) == doctest::Approx(std::erf(-3.5 / 6.0)).epsilon(1e-6));
  // below the knee: (erf((d - 10.5) / 6) + 2)^(d / 7) - 2
  CHECK(u(3.5) == doctest::Approx(std::pow(std::erf(-7.0 / 6.0) + 2.0, 0.5) - 2.0));
  // exactly 1 in double precision far away, so gamma = 1 is attainable
  CHECK(u(50.0) == 1.0);
  double previous = -1.0;
  for (double d = 0.0; d < 60.0; d += 0.05) {
    CHECK(u(d) >= previous - 1e-15);
    previous = u(d);
  }
}

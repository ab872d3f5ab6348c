// The README's host snippet ("A host steps the flight itself with
// f111::Flight"), compiled from README.md as written (tests/sim/tests.cmake
// extracts it): with the default FlightOptions the pull-up commanded out of
// the 3 g turn rolls the wings level and climbs, and nothing meets the
// ground; with the report's held controls the same code spirals into the
// ground, as the README says (issue 28).

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "f111/common/units.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "f111/trim/trim.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

std::shared_ptr<const AircraftModel> appendix_e_model() {
  AircraftConfig config;
  config.sweep_deg = 26.0;
  return std::make_shared<const AircraftModel>(test::shipped_database("windtunnel"), config);
}

TrimCondition appendix_e_condition() {
  TrimCondition condition;  // 30 000 kg, 400 ft
  condition.mach = 0.7;
  return condition;
}

TEST_CASE("the README's abort into a pull-up rolls out of the turn and climbs") {
  const auto model = appendix_e_model();
  const TrimCondition condition = appendix_e_condition();
  const FlightOptions options;  // the defaults a host gets
  const double start_altitude_m = trim(*model, condition).state.airframe.altitude_m;
#include "readme_host_snippet.inc"
  // A failure latches: flying means the ground was never met.
  REQUIRE(flight.status() == FlightStatus::kFlying);
  REQUIRE(flight.manoeuvres().size() == 2);
  CHECK(flight.manoeuvres()[0].type == "level_turn");
  CHECK(flight.manoeuvres()[1].type == "pullup");
  CHECK(flight.manoeuvres()[1].ended);
  const double bank_at_switch_deg =
      std::abs(rad_to_deg(flight.manoeuvres()[0].end.state.airframe.phi_rad));
  const AirframeState& end = flight.state().airframe;
  INFO("the turn left " << bank_at_switch_deg << " deg of bank; after the pull-up (t = "
                        << flight.time_s() << " s) bank " << rad_to_deg(end.phi_rad)
                        << " deg, altitude " << m_to_ft(end.altitude_m) << " ft");
  CHECK(bank_at_switch_deg > 60.0);  // the switch came in a steep bank
  CHECK(std::abs(rad_to_deg(end.phi_rad)) < 2.0);
  CHECK(end.altitude_m > start_altitude_m + ft_to_m(1000.0));
}

TEST_CASE("the README's snippet with the report's held controls spirals into the ground") {
  const auto model = appendix_e_model();
  const TrimCondition condition = appendix_e_condition();
  const FlightOptions options = report_flight_options();
#include "readme_host_snippet.inc"
  REQUIRE(flight.failure().has_value());
  INFO(flight.failure()->reason);
  CHECK(flight.status() == FlightStatus::kGroundContact);
  REQUIRE(flight.manoeuvres().size() == 2);
  CHECK_FALSE(flight.manoeuvres()[1].ended);  // before the pull-up's 20 s were up
}

}  // namespace
}  // namespace f111

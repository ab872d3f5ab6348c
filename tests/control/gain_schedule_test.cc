// Gain schedules as data (issue 26): the report form is Table 6 bit for
// bit, a grid form interpolates each gain's table and clamps at its edges,
// and invalid schedules are refused with the reason.

#include "f111/control/gain_schedule.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>

#include "f111/common/error.h"

namespace f111 {

namespace {

Table constant_gain(std::size_t index, double value) {
  return Table(std::string(scheduled_gain_names()[index]), "", {}, {value});
}

// Every gain a constant equal to its index + 1, except those replaced.
GainSchedule constant_grid() {
  GainSchedule s;
  s.identity.name = "test";
  s.form = GainScheduleForm::kGrid;
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    s.gains.push_back(constant_gain(i, static_cast<double>(i + 1)));
  }
  return s;
}

bool same_gains(const ControllerGains& a, const ControllerGains& b) {
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    if (scheduled_gain(a, i) != scheduled_gain(b, i)) return false;
  }
  return a.altitude.turn_stick_feedforward == b.altitude.turn_stick_feedforward &&
         a.bank.integrate_near_reference_only == b.bank.integrate_near_reference_only;
}

}  // namespace

TEST_CASE("the gain names index fifteen distinct members", "[control][gain_schedule]") {
  std::set<std::string> names;
  ControllerGains g;
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    const std::string name(scheduled_gain_names()[i]);
    names.insert(name);
    REQUIRE(scheduled_gain_index(name) == i);
    scheduled_gain(g, i) = 100.0 + static_cast<double>(i);
  }
  CHECK(names.size() == kScheduledGainCount);
  CHECK(!scheduled_gain_index("bank_proportional"));
  // Each name reaches its own member: the struct's fields read back as set.
  CHECK(g.alpha.proportional_per_deg == 100.0);
  CHECK(g.altitude.climb_angle_per_deg == 105.0);
  CHECK(g.climb_angle.climb_rate_per_degps == 108.0);
  CHECK(g.bank.proportional_per_deg == 109.0);
  CHECK(g.bank.derivative_per_degps == 111.0);
  CHECK(g.velocity.derivative_per_mps2 == 114.0);
  CHECK(scheduled_gain_names()[12] == "velocity_proportional_per_mps");
}

TEST_CASE("the report schedule is Table 6 bit for bit", "[control][gain_schedule]") {
  const GainSchedule report = report_gain_schedule();
  REQUIRE(report.IsValid(nullptr));
  CHECK(report.identity.name == "report");
  for (const GainScheduleCondition c : {GainScheduleCondition{26.0, 0.7, 400.0, 34225.8},
                                        GainScheduleCondition{16.0, 0.9, 0.0, 5e4},
                                        GainScheduleCondition{72.5, 0.95, 30000.0, 1.3e4},
                                        GainScheduleCondition{45.0, 0.4, 20000.0, 5000.0}}) {
    const ControllerGains table6 = schedule_controller_gains(c);
    const ControllerGains scheduled = evaluate_gain_schedule(report, {c, 31000.0});
    CHECK(same_gains(table6, scheduled));
  }
  // Table 6's own checks still apply through the schedule.
  CHECK_THROWS_AS(evaluate_gain_schedule(report, {{10.0, 0.7, 400.0, 3e4}, 30000.0}), InputError);
}

TEST_CASE("a grid schedule interpolates each gain and clamps at the grid's edges",
          "[control][gain_schedule]") {
  GainSchedule s = constant_grid();
  const std::size_t kp = *scheduled_gain_index("bank_proportional_per_deg");
  const std::size_t vd = *scheduled_gain_index("velocity_derivative_per_mps2");
  s.gains[kp] = Table("bank_proportional_per_deg", "",
                      {{AxisKind::kMach, {0.4, 0.8}}, {AxisKind::kAltitudeFt, {0.0, 20000.0}}},
                      {-0.02, -0.04, -0.06, -0.08});
  s.gains[vd] = Table("velocity_derivative_per_mps2", "", {{AxisKind::kMassKg, {25000.0, 35000.0}}},
                      {2.0, 4.0});
  REQUIRE(s.IsValid(nullptr));
  const auto at = [&](double mach, double altitude_ft, double mass_kg) {
    return evaluate_gain_schedule(s, {{26.0, mach, altitude_ft, 3e4}, mass_kg});
  };
  // Bilinear in (M, h): the centre is the mean of the corners.
  CHECK(at(0.6, 10000.0, 30000.0).bank.proportional_per_deg == Approx(-0.05));
  CHECK(at(0.5, 0.0, 30000.0).bank.proportional_per_deg == Approx(-0.03));
  // Clamped outside, never extrapolated.
  CHECK(at(0.2, -500.0, 30000.0).bank.proportional_per_deg == -0.02);
  CHECK(at(0.95, 40000.0, 30000.0).bank.proportional_per_deg == -0.08);
  CHECK(at(0.6, 0.0, 27500.0).velocity.derivative_per_mps2 == Approx(2.5));
  CHECK(at(0.6, 0.0, 50000.0).velocity.derivative_per_mps2 == 4.0);
  // The constants, each its own value.
  const ControllerGains g = at(0.6, 0.0, 30000.0);
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    if (i != kp && i != vd) CHECK(scheduled_gain(g, i) == static_cast<double>(i + 1));
  }
}

TEST_CASE("a schedule's structural options reach the gains", "[control][gain_schedule]") {
  GainSchedule s = constant_grid();
  const GainScheduleInputs here{{26.0, 0.7, 400.0, 3e4}, 30000.0};
  CHECK_FALSE(evaluate_gain_schedule(s, here).altitude.turn_stick_feedforward);
  CHECK_FALSE(evaluate_gain_schedule(s, here).altitude.climb_angle_reference);
  CHECK_FALSE(evaluate_gain_schedule(s, here).velocity.climb_thrust_feedforward);
  CHECK_FALSE(evaluate_gain_schedule(s, here).velocity.speed_change_thrust_feedforward);
  CHECK_FALSE(evaluate_gain_schedule(s, here).velocity.turn_thrust_feedforward);
  CHECK(evaluate_gain_schedule(s, here).altitude.normal_accel_limit_feedback == 0.0);
  s.structure.turn_stick_feedforward = true;
  s.structure.bank_integrate_near_reference_only = true;
  s.structure.climb_angle_reference = true;
  s.structure.climb_thrust_feedforward = true;
  s.structure.speed_change_thrust_feedforward = true;
  s.structure.turn_thrust_feedforward = true;
  s.structure.normal_accel_limit_feedback = 1.25;
  const ControllerGains g = evaluate_gain_schedule(s, here);
  CHECK(g.velocity.speed_change_thrust_feedforward);
  CHECK(g.velocity.turn_thrust_feedforward);
  CHECK(g.altitude.turn_stick_feedforward);
  CHECK(g.bank.integrate_near_reference_only);
  CHECK(g.altitude.climb_angle_reference);
  CHECK(g.velocity.climb_thrust_feedforward);
  CHECK(g.altitude.normal_accel_limit_feedback == 1.25);
  GainSchedule report = report_gain_schedule();
  report.structure.bank_integrate_near_reference_only = true;
  CHECK(evaluate_gain_schedule(report, here).bank.integrate_near_reference_only);
  CHECK_FALSE(evaluate_gain_schedule(report, here).altitude.turn_stick_feedforward);
}

TEST_CASE("invalid schedules are refused with the reason", "[control][gain_schedule]") {
  std::string why;
  GainSchedule s = constant_grid();
  s.gains.pop_back();
  CHECK_FALSE(s.IsValid(&why));
  CHECK(why.find("15 gain tables, has 14") != std::string::npos);

  s = constant_grid();
  std::swap(s.gains[0], s.gains[1]);
  CHECK_FALSE(s.IsValid(&why));
  CHECK(why.find("alpha_integral_per_deg_s") != std::string::npos);

  s = constant_grid();
  s.gains[3] =
      Table("altitude_proportional_per_m", "", {{AxisKind::kAlphaDeg, {0.0, 10.0}}}, {1.0, 2.0});
  CHECK_FALSE(s.IsValid(&why));
  CHECK(why.find("alpha_deg") != std::string::npos);
  CHECK_THROWS_AS(evaluate_gain_schedule(s, {{26.0, 0.7, 400.0, 3e4}, 30000.0}), InputError);

  GainSchedule report = report_gain_schedule();
  report.gains.push_back(constant_gain(0, 1.0));
  CHECK_FALSE(report.IsValid(&why));

  for (const double feedback : {-0.1, 5.5, std::nan("")}) {
    s = constant_grid();
    s.structure.normal_accel_limit_feedback = feedback;
    CHECK_FALSE(s.IsValid(&why));
    CHECK(why.find("normal_accel_limit_feedback") != std::string::npos);
  }
}

TEST_CASE("FNV-1a 64 matches its published test vectors", "[control][gain_schedule]") {
  // The algorithm's reference values (offset basis for the empty string).
  CHECK(fnv1a64_hash("") == "fnv1a64:cbf29ce484222325");
  CHECK(fnv1a64_hash("a") == "fnv1a64:af63dc4c8601ec8c");
  CHECK(fnv1a64_hash("foobar") == "fnv1a64:85944171f73967e8");
}

}  // namespace f111

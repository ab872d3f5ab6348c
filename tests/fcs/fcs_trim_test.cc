// The FCS equilibrium of the trim (§2.4, stage two) and the surface outputs.

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "f111/fcs/gain_schedule.h"
#include "f111/fcs/gearing.h"
#include "fcs/fcs_test_support.h"

namespace f111 {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Steady level flight: alpha = theta, no rates or accelerations.
FcsSensors level_flight(double tas_mps, double alpha_rad) {
  FcsSensors s;
  s.tas_mps = tas_mps;
  s.alpha_rad = alpha_rad;
  s.theta_rad = alpha_rad;
  return s;
}

// Sensors with every channel non-zero.
FcsSensors busy_sensors() {
  FcsSensors s;
  s.tas_mps = 210.0;
  s.alpha_rad = 0.06;
  s.alpha_dot_radps = 0.01;
  s.beta_dot_radps = -0.02;
  s.p_radps = 0.3;
  s.q_radps = 0.05;
  s.r_radps = -0.04;
  s.p_dot_radps2 = 0.5;
  s.q_dot_radps2 = -0.2;
  s.r_dot_radps2 = 0.1;
  s.phi_rad = 0.4;
  s.theta_rad = 0.1;
  return s;
}

}  // namespace

TEST_CASE("fcs_trim_state places the elevator on the series trim", "[fcs][trim]") {
  const double elevator_rad = -3.0 * kPi / 180.0;
  const FcsState x = fcs_trim_state(elevator_rad, 4.3);
  CHECK(x.x24 == Approx(-3.0 / 20.0));  // delta_e = 20 x24 deg (D1)
  CHECK(x.x23 == Approx(-3.0 / 64.8));  // series trim output 64.8 x23 deg (C19)
  CHECK(x.x51 == 4.3);
  CHECK(surfaces(x).elevator_rad == Approx(elevator_rad));
  const Eigen::VectorXd v = test::to_vector(x);
  int nonzero = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    nonzero += v(i) != 0.0 ? 1 : 0;
  }
  CHECK(nonzero == 3);
}

TEST_CASE("the trim state is an equilibrium of the FCS at 1 g", "[fcs][trim]") {
  for (const double elevator_deg : {-6.0, -1.5, 0.0, 2.5}) {
    for (const double sweep_deg : {16.0, 72.5}) {
      FcsConfig config = schedule_gains(FcsConfig{}, 0.6, 3000.0);
      config.sweep_deg = sweep_deg;
      const double throttle = 3.7;
      const FcsState x = fcs_trim_state(elevator_deg * kPi / 180.0, throttle);
      const PilotInputs neutral{throttle, 0.0, 0.0, 0.0};
      const FcsState rate = fcs_derivatives(x, neutral, level_flight(200.0, 0.07), config);
      INFO("elevator " << elevator_deg << " deg, sweep " << sweep_deg << " deg");
      CHECK(test::to_vector(rate).cwiseAbs().maxCoeff() == Approx(0.0).margin(1e-12));
    }
  }
}

TEST_CASE("off the trim conditions the FCS moves", "[fcs][trim]") {
  const FcsState x = fcs_trim_state(-0.05, 3.0);
  const FcsConfig config;
  // Stick off neutral: the stick lag and the direct elevator link respond.
  const FcsState stick =
      fcs_derivatives(x, {3.0, -0.1, 0.0, 0.0}, level_flight(200.0, 0.05), config);
  CHECK(stick.x15 == Approx(-7.5));
  CHECK(stick.x24 == Approx(-2.2));
  // Throttle lever away from the lagged throttle: C46.
  const FcsState lever =
      fcs_derivatives(x, {5.0, 0.0, 0.0, 0.0}, level_flight(200.0, 0.05), config);
  CHECK(lever.x51 == Approx((5.0 - 3.0) / 2.0));
  // A bank angle without turning: the lateral accelerometer senses -sin(phi).
  FcsSensors banked = level_flight(200.0, 0.05);
  banked.phi_rad = 0.5;
  const FcsState bank = fcs_derivatives(x, {3.0, 0.0, 0.0, 0.0}, banked, config);
  CHECK(bank.x43 == Approx(-std::cos(0.05) * std::sin(0.5)));
  CHECK(bank.x45 == Approx(-std::cos(0.05) * std::sin(0.5)));
}

TEST_CASE("surfaces converts the actuator states (D1-D4) to radians", "[fcs]") {
  FcsState x;
  x.x24 = 0.5;   // 10 deg
  x.x36 = -0.2;  // -4 deg
  x.x49 = 1.0;   // 20 deg
  x.x50 = 2.25;  // 45 deg
  const SurfaceDeflections d = surfaces(x);
  CHECK(d.elevator_rad == Approx(10.0 * kPi / 180.0));
  CHECK(d.aileron_rad == Approx(-4.0 * kPi / 180.0));
  CHECK(d.rudder_rad == Approx(20.0 * kPi / 180.0));
  CHECK(d.spoiler_rad == Approx(45.0 * kPi / 180.0));
}

}  // namespace f111

namespace f111 {

TEST_CASE("derivatives from precomputed signals equal fcs_derivatives", "[fcs]") {
  FcsState x;
  for (std::size_t i = 0; i < kFcsStateCount; ++i) {
    x.*kFcsStateFields[i].member = 0.01 * static_cast<double>(i + 1);  // every state non-zero
  }
  const PilotInputs u{6.5, -0.3, 0.7, -0.2};
  FcsSensors s = busy_sensors();
  const FcsConfig config = schedule_gains(FcsConfig{}, 0.65, 1500.0);
  const FcsState direct = fcs_derivatives(x, u, s, config);
  const FcsState split = fcs_derivatives_from_signals(x, fcs_signals(x, u, s, config), s, config);
  CHECK(test::to_vector(direct) == test::to_vector(split));
  CHECK(test::to_vector(direct).cwiseAbs().minCoeff() > 0.0);
}

TEST_CASE("fcs_steady_state rests the lateral and yaw channels in a steady rolling turn",
          "[fcs][trim]") {
  // A steady motion with every lateral input and rate non-zero (a turn's p
  // and r, a bank, lateral stick inside the detent and pedal): the roll and
  // yaw filters and actuators must be at rest. The pitch loop rests only
  // when the trim has zeroed pitch_error_degps, so it is left out.
  FcsSensors s = busy_sensors();
  s.alpha_dot_radps = s.beta_dot_radps = 0.0;
  s.p_dot_radps2 = s.q_dot_radps2 = s.r_dot_radps2 = 0.0;
  const FcsConfig config = schedule_gains(FcsConfig{}, 0.65, 1500.0);
  const PilotInputs u{4.0, -0.05, 0.2, 0.15};
  const FcsSteadyState steady = fcs_steady_state(gearing(u, config), s, config, -0.03, 4.0);
  const FcsState rate = fcs_derivatives(steady.state, u, s, config);
  const FcsState& x = steady.state;
  // Not a trivial rest: the roll damper and both lateral actuators hold
  // something.
  CHECK(std::abs(x.x35) > 1e-6);
  CHECK(std::abs(x.x36) > 1e-6);
  CHECK(std::abs(x.x49) > 1e-6);
  for (std::size_t i = 0; i < kFcsStateCount; ++i) {
    const std::string_view name = kFcsStateFields[i].name;
    const int number = std::stoi(std::string(name.substr(1)));
    if (number < 25 || number > 51) {
      continue;  // the pitch channel, x15-x24
    }
    INFO(name);
    CHECK(rate.*kFcsStateFields[i].member == Approx(0.0).margin(1e-9));
  }
}

}  // namespace f111

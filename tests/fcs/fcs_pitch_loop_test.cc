// The composite pitch-rate feedback (C20), the lateral acceleration
// feedback (C39) and the steady state of the pitch loop (report eq. 20).

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/units.h"
#include "fcs/fcs_test_support.h"

namespace f111 {
namespace {

constexpr double kG = 9.807;
constexpr double kRd = 57.29577951308232;

// The pitch rate that makes qfb = target in a steady pull-up (alpha_dot =
// q_dot = 0): qfb = q (4 V/g + rd).
double steady_pitch_rate_for(double qfb_degps, double tas_mps) {
  return qfb_degps / (4.0 * tas_mps / kG + kRd);
}

// A generic short-period airframe (not F-111 data; signs as the report's:
// positive elevator is trailing edge down, nose down): states alpha, q (rad,
// rad/s), driven by the elevator of the FCS state x24.
struct ShortPeriod {
  double z_alpha_per_s = -1.6;
  double m_alpha_per_s2 = -12.0;
  double m_q_per_s = -1.8;
  double m_elevator_per_s2 = -20.0;  // per rad of elevator
  double tas_mps = 237.74;
};

// The coupled FCS + short-period system: x = [FCS states..., alpha, q].
Eigen::VectorXd closed_loop_rate(const Eigen::VectorXd& x, const ShortPeriod& plane,
                                 const PilotInputs& inputs, const FcsConfig& config) {
  const auto n = static_cast<Eigen::Index>(kFcsStateCount);
  const FcsState fcs = test::to_state(x.head(n));
  const double alpha = x(n);
  const double q = x(n + 1);
  const double elevator_rad = surfaces(fcs).elevator_rad;
  const double alpha_dot = q + plane.z_alpha_per_s * alpha;
  const double q_dot =
      plane.m_alpha_per_s2 * alpha + plane.m_q_per_s * q + plane.m_elevator_per_s2 * elevator_rad;
  FcsSensors sensors;
  sensors.tas_mps = plane.tas_mps;
  sensors.alpha_rad = alpha;
  sensors.alpha_dot_radps = alpha_dot;
  sensors.q_radps = q;
  sensors.q_dot_radps2 = q_dot;
  Eigen::VectorXd rate(n + 2);
  rate.head(n) = test::to_vector(fcs_derivatives(fcs, inputs, sensors, config));
  rate(n) = alpha_dot;
  rate(n + 1) = q_dot;
  return rate;
}

double max_real_closed_loop_pole(const ShortPeriod& plane, const PilotInputs& inputs,
                                 const FcsConfig& config) {
  const auto n = static_cast<Eigen::Index>(kFcsStateCount) + 2;
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  x0(static_cast<Eigen::Index>(kFcsStateCount) - 1) = inputs.throttle_lever;  // x51
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd up = x0;
    Eigen::VectorXd down = x0;
    up(j) += 1e-4;
    down(j) -= 1e-4;
    a.col(j) = (closed_loop_rate(up, plane, inputs, config) -
                closed_loop_rate(down, plane, inputs, config)) /
               2e-4;
  }
  return a.eigenvalues().real().maxCoeff();
}

}  // namespace

TEST_CASE("C20 composite pitch-rate feedback, by hand", "[fcs][pitch]") {
  FcsSensors s;
  s.tas_mps = 200.0;
  s.q_radps = 0.1;
  s.alpha_dot_radps = 0.02;
  s.q_dot_radps2 = 0.5;
  const FcsSignals sig = fcs_signals(FcsState{}, PilotInputs{}, s, FcsConfig{});
  // 4 (200/9.807)(0.1 - 0.02)     = 6.52595085 (load factor, weight 4 per g)
  // 4 (0.5/9.807) 4.56            = 0.92994800 (pitch acceleration at Xacc)
  // (180/pi) 0.1                  = 5.72957795 (pitch rate in deg/s)
  CHECK(sig.qfb_degps == Approx(6.52595085 + 0.92994800 + 5.72957795).epsilon(1e-8));

  FcsConfig aft_accelerometer;
  aft_accelerometer.accelerometer_x_m = -4.56;
  const FcsSignals aft = fcs_signals(FcsState{}, PilotInputs{}, s, aft_accelerometer);
  CHECK(aft.qfb_degps == Approx(6.52595085 - 0.92994800 + 5.72957795).epsilon(1e-8));
}

TEST_CASE("C39 lateral acceleration at the accelerometer, by hand", "[fcs][yaw]") {
  FcsSensors s;
  s.tas_mps = 200.0;
  s.beta_dot_radps = 0.01;
  s.p_radps = 0.2;
  s.r_radps = 0.05;
  s.alpha_rad = 0.1;
  s.r_dot_radps2 = 0.3;
  s.p_dot_radps2 = 0.4;
  s.theta_rad = 0.2;
  s.phi_rad = 0.3;
  // 200 (0.01 - 0.2 sin 0.1 + 0.05 cos 0.1)/9.807 = 0.81132915
  // 4.56 * 0.3 / 9.807                           = 0.13949220
  // cos 0.2 sin 0.3                              = 0.28962948
  FcsConfig config;
  const FcsSignals sig = fcs_signals(FcsState{}, PilotInputs{}, s, config);
  CHECK(sig.lateral_acceleration_g == Approx(0.81132915 + 0.13949220 - 0.28962948).epsilon(1e-7));

  // Zacc (down) of 1 m: the roll acceleration term -Zacc p_dot / g = -0.04078719.
  config.accelerometer_z_m = 1.0;
  const FcsSignals low = fcs_signals(FcsState{}, PilotInputs{}, s, config);
  CHECK(low.lateral_acceleration_g ==
        Approx(0.81132915 + 0.13949220 - 0.28962948 - 0.04078719).epsilon(1e-7));

  // A steady, coordinated wings-level state senses nothing.
  FcsSensors level;
  level.tas_mps = 200.0;
  level.alpha_rad = 0.08;
  level.theta_rad = 0.08;
  CHECK(fcs_signals(FcsState{}, PilotInputs{}, level, FcsConfig{}).lateral_acceleration_g == 0.0);
}

TEST_CASE("DC analysis (eq. 20): the series trim stops only when 2 x15 + 4500 x28 = 0",
          "[fcs][pitch][dc]") {
  test::FcsOperatingPoint op;
  op.config.pitch_gain = -0.588;
  op.inputs.stick_lon = -0.2;  // demand 75 u2 = -15 deg/s
  op.sensors.tas_mps = 237.74;

  SECTION("feedback equal to -75 u2: every state settles, delta_lon = -qfb/75") {
    op.sensors.q_radps = steady_pitch_rate_for(15.0, op.sensors.tas_mps);
    const FcsState x = test::simulate_fcs(op, 30.0, 1e-3);
    const FcsSignals sig = fcs_signals(x, op.inputs, op.sensors, op.config);
    CHECK(sig.qfb_degps == Approx(15.0).epsilon(1e-12));
    CHECK(2.0 * x.x15 + 4500.0 * x.x28 == Approx(0.0).margin(1e-9));
    const Eigen::VectorXd rate =
        test::to_vector(fcs_derivatives(x, op.inputs, op.sensors, op.config));
    CHECK(rate.cwiseAbs().maxCoeff() == Approx(0.0).margin(1e-9));
  }
  SECTION("feedback short of the demand: the series trim ramps at 3.6 Gp e deg/s") {
    op.sensors.q_radps = steady_pitch_rate_for(10.0, op.sensors.tas_mps);
    const FcsState x = test::simulate_fcs(op, 30.0, 1e-3);
    const FcsSignals sig = fcs_signals(x, op.inputs, op.sensors, op.config);
    const double e = -(-15.0 + 10.0);  // e = -(d + f) at DC (G1, G2 have DC gain 1)
    CHECK(sig.pitch_error_degps == Approx(e).epsilon(1e-9));
    // G3, G4 have DC gain 1, G5 -> 3.6/s: the trim output rate is 3.6 Gp e.
    const FcsState rate = fcs_derivatives(x, op.inputs, op.sensors, op.config);
    CHECK(kSeriesTrimOutputScale_deg * rate.x23 == Approx(3.6 * -0.588 * e).epsilon(1e-9));
  }
}

TEST_CASE("closed around a short-period airframe the loop reaches eq. 20", "[fcs][pitch][dc]") {
  const ShortPeriod plane;
  FcsConfig config;
  config.pitch_gain = -0.588;
  PilotInputs inputs;
  inputs.stick_lon = -0.1;

  const auto n = static_cast<Eigen::Index>(kFcsStateCount);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n + 2);
  x(n - 1) = inputs.throttle_lever;
  const auto f = [&](const Eigen::VectorXd& xi) {
    return closed_loop_rate(xi, plane, inputs, config);
  };
  for (int i = 0; i < 60000; ++i) {  // 60 s at 1 ms
    x = test::rk4_step(f, x, 1e-3);
  }
  const Eigen::VectorXd rate = f(x);
  CHECK(rate.cwiseAbs().maxCoeff() == Approx(0.0).margin(1e-8));
  // Steady pull-up: incremental load factor (V/g)(q - alpha_dot), alpha_dot = 0.
  const double load_factor_increment_g = plane.tas_mps / kG * x(n + 1);
  // eq. 20: delta_lon = -(dn/75)(4 + g rd / V)  =>  dn = -75 delta_lon / (4 + g rd / V).
  const double eq20 = -75.0 * inputs.stick_lon / (4.0 + kG * kRd / plane.tas_mps);
  CHECK(load_factor_increment_g == Approx(eq20).epsilon(1e-6));
  CHECK(load_factor_increment_g > 0.0);  // aft stick pulls positive g
}

TEST_CASE("the pitch loop is stable only with the negative gain of Table 3", "[fcs][pitch]") {
  const ShortPeriod plane;
  PilotInputs inputs;
  FcsConfig config;
  config.pitch_gain = -0.588;
  CHECK(max_real_closed_loop_pole(plane, inputs, config) < 0.0);
  config.pitch_gain = +0.588;
  CHECK(max_real_closed_loop_pole(plane, inputs, config) > 0.0);
}

}  // namespace f111

// Each element of the three control loops, driven through the state-space
// implementation (fcs_derivatives linearised numerically) and compared with
// its transfer function as stated in report §2.2.2-2.2.5 (eqs 1-16), written
// here in the report's factored form.

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "f111/common/units.h"
#include "fcs/fcs_test_support.h"

namespace f111 {
namespace {

using Complex = std::complex<double>;
using test::FcsOperatingPoint;
using test::InputPerturbation;
using test::OutputReading;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRd = 180.0 / kPi;  // the report's rd, written out independently

const std::array<double, 12> kFrequencies_radps = {0.05, 0.3,  1.0,  2.0,  5.5,   18.0,
                                                   45.0, 52.0, 60.0, 85.0, 130.0, 400.0};

Complex first_order(Complex s, double corner) { return s / corner + 1.0; }
Complex quadratic(Complex s, double omega, double zeta) {
  const Complex z = s / omega;
  return z * z + 2.0 * zeta * z + 1.0;
}
// Notch with critically damped poles and zeros of damping 0.05 at omega.
Complex notch(Complex s, double omega) {
  return quadratic(s, omega, 0.05) / (first_order(s, omega) * first_order(s, omega));
}

Complex g1_pitch_inverse_model(Complex s) {  // eq. 1
  return quadratic(s, 4.0, 0.8) /
         (first_order(s, 2.0) * first_order(s, 30.0) * first_order(s, 60.0) * first_order(s, 75.0));
}
Complex g2_stick_lag_per_unit_stick(Complex s) {  // eq. 2 with C1: 75 deg/s per unit stick
  return 75.0 / first_order(s, 2.0);
}
Complex g3_pitch_notch(Complex s) { return notch(s, 50.0) * notch(s, 85.0); }   // eq. 3
Complex g4_damper(Complex s) { return 1.0 / quadratic(s, 52.0, 0.7); }          // eqs 4, 10, 15
Complex g5_series_trim(Complex s) { return 3.6 / (s * first_order(s, 18.0)); }  // eq. 5
Complex g6_actuator(Complex s) { return 1.0 / first_order(s, 20.0); }           // eq. 6
// eq. 7, times the DC gain the printed output scale gives: 386.8 * 5.5^2 / (2 * 45 * 130).
Complex g7_roll_inverse_model(Complex s) {
  const double dc_gain = 386.8 * 5.5 * 5.5 / (2.0 * 45.0 * 130.0);
  return dc_gain * first_order(s, 5.5) * first_order(s, 5.5) /
         (first_order(s, 2.0) * first_order(s, 45.0) * first_order(s, 130.0));
}
Complex g8_roll_lag(Complex s) { return 1.0 / first_order(s, 2.0); }          // eq. 8
Complex g9_roll_notch(Complex s) { return notch(s, 45.0) * notch(s, 78.0); }  // eq. 9
Complex g11_yaw_washout(Complex s) { return 1.59 * s / (s + 1.0); }           // eq. 12
Complex g12_lateral_accel(Complex s) {                                        // eq. 14
  return notch(s, 60.0) / first_order(s, 20.0);
}
Complex eq16_engine_lag(Complex s) { return 1.0 / (2.0 * s + 1.0); }

// A representative operating point: gains of Table 3/4 at sea level, M 0.7;
// stick inside the lateral detent so that every gearing slope is non-zero.
FcsOperatingPoint operating_point() {
  FcsOperatingPoint op;
  op.config.pitch_gain = -0.588;
  op.config.roll_gain = -0.386;
  op.config.sweep_deg = 26.0;
  op.inputs = {3.0, -0.2, 0.2, 0.1};
  op.sensors.tas_mps = 237.74;
  op.sensors.alpha_rad = 0.05;
  op.sensors.theta_rad = 0.05;
  op.state.x51 = 3.0;
  return op;
}

InputPerturbation stick_lon() {
  return [](PilotInputs& u, FcsSensors&, double d) { u.stick_lon += d; };
}
InputPerturbation stick_lat() {
  return [](PilotInputs& u, FcsSensors&, double d) { u.stick_lat += d; };
}
InputPerturbation pedal() {
  return [](PilotInputs& u, FcsSensors&, double d) { u.pedal += d; };
}
InputPerturbation throttle() {
  return [](PilotInputs& u, FcsSensors&, double d) { u.throttle_lever += d; };
}
InputPerturbation pitch_rate() {
  return [](PilotInputs&, FcsSensors& s, double d) { s.q_radps += d; };
}
InputPerturbation roll_rate() {
  return [](PilotInputs&, FcsSensors& s, double d) { s.p_radps += d; };
}
InputPerturbation yaw_rate() {
  return [](PilotInputs&, FcsSensors& s, double d) { s.r_radps += d; };
}
InputPerturbation sideslip_rate() {
  return [](PilotInputs&, FcsSensors& s, double d) { s.beta_dot_radps += d; };
}

template <typename Member>
OutputReading signal(Member member) {
  return [member](const FcsSignals& sig, const FcsState&) { return sig.*member; };
}

// Response of `output` over that of `reference`, both driven by `input`:
// the transfer function of the element between the two signals.
Complex element_response(const InputPerturbation& input, const OutputReading& output,
                         const OutputReading& reference, double omega) {
  const FcsOperatingPoint op = operating_point();
  const Complex num = test::frequency_response(test::linearise(op, input, output), omega);
  if (!reference) {
    return num;
  }
  return num / test::frequency_response(test::linearise(op, input, reference), omega);
}

template <typename Expected>
void check_element(const char* name, const InputPerturbation& input, const OutputReading& output,
                   const OutputReading& reference, Expected expected) {
  for (const double omega : kFrequencies_radps) {
    const Complex got = element_response(input, output, reference, omega);
    const Complex want = expected(Complex(0.0, omega));
    INFO(name << " at " << omega << " rad/s: got " << got << ", want " << want);
    CHECK(std::abs(got - want) <= 1e-8 * std::max(std::abs(want), 1e-3));
  }
}

OutputReading elevator_deg() {
  return [](const FcsSignals&, const FcsState& x) { return rad_to_deg(surfaces(x).elevator_rad); };
}
OutputReading aileron_deg() {
  return [](const FcsSignals&, const FcsState& x) { return rad_to_deg(surfaces(x).aileron_rad); };
}
OutputReading spoiler_deg() {
  return [](const FcsSignals&, const FcsState& x) { return rad_to_deg(surfaces(x).spoiler_rad); };
}
OutputReading rudder_deg() {
  return [](const FcsSignals&, const FcsState& x) { return rad_to_deg(surfaces(x).rudder_rad); };
}

}  // namespace

TEST_CASE("pitch elements match eqs 1-6", "[fcs][pitch]") {
  const double gp = operating_point().config.pitch_gain;
  check_element("G2 stick lag (C1, C10)", stick_lon(),
                signal(&FcsSignals::pitch_demand_lagged_degps), {}, g2_stick_lag_per_unit_stick);
  check_element("G1 inverse model (C21-C24)", pitch_rate(),
                signal(&FcsSignals::pitch_model_output_degps), signal(&FcsSignals::qfb_degps),
                g1_pitch_inverse_model);
  check_element("G3 structural notch (C11-C14)", stick_lon(),
                signal(&FcsSignals::pitch_notch_output_degps),
                signal(&FcsSignals::pitch_error_degps), g3_pitch_notch);
  const OutputReading gained_notch = [gp](const FcsSignals& sig, const FcsState&) {
    return gp * sig.pitch_notch_output_degps;
  };
  check_element("G4 pitch damper (C15-C16)", stick_lon(),
                signal(&FcsSignals::pitch_damper_output_deg), gained_notch, g4_damper);
  check_element("G5 series trim (C17-C18)", stick_lon(),
                signal(&FcsSignals::series_trim_output_deg),
                signal(&FcsSignals::pitch_damper_output_deg), g5_series_trim);
  check_element("G6 elevator actuator (C19, D1)", stick_lon(), elevator_deg(),
                signal(&FcsSignals::elevator_demand_deg), g6_actuator);
}

TEST_CASE("the pitch forward path composes as in Figure 3", "[fcs][pitch]") {
  // delta_e_dem = 22 u2 + (1 + G5) G4 Gp G3 e, with e = -75 u2 G2 when the
  // sensors are held (the feedback path is open in the FCS alone).
  const double gp = operating_point().config.pitch_gain;
  check_element("elevator demand per unit stick", stick_lon(),
                signal(&FcsSignals::elevator_demand_deg), {}, [gp](Complex s) {
                  return 22.0 + (1.0 + g5_series_trim(s)) * g4_damper(s) * gp * g3_pitch_notch(s) *
                                    -g2_stick_lag_per_unit_stick(s);
                });
}

TEST_CASE("roll elements match eqs 6-10", "[fcs][roll]") {
  const double gr = operating_point().config.roll_gain;
  check_element(
      "G8 lateral stick lag (C25)", stick_lat(), signal(&FcsSignals::roll_demand_lagged_degps),
      [](const FcsSignals& sig, const FcsState&) { return sig.demands.roll_rate_demand_degps; },
      g8_roll_lag);
  check_element("G7 inverse model (C35-C37), per rad/s of p", roll_rate(),
                signal(&FcsSignals::roll_rate_feedback_degps), {},
                [](Complex s) { return kRd * g7_roll_inverse_model(s); });
  check_element("G9 structural notch (C26-C29)", stick_lat(),
                signal(&FcsSignals::roll_notch_output_degps), signal(&FcsSignals::roll_error_degps),
                g9_roll_notch);
  const OutputReading gained_notch = [gr](const FcsSignals& sig, const FcsState&) {
    return gr * sig.roll_notch_output_degps;
  };
  check_element("G10 roll damper (C31-C32)", stick_lat(),
                signal(&FcsSignals::roll_damper_output_deg), gained_notch, g4_damper);
  check_element("aileron actuator (C33, D2)", stick_lat(), aileron_deg(),
                signal(&FcsSignals::aileron_demand_deg), g6_actuator);
  check_element("spoiler actuator (C34, D4)", stick_lat(), spoiler_deg(),
                signal(&FcsSignals::spoiler_demand_deg), g6_actuator);
}

TEST_CASE("the roll forward path composes as in Figure 4", "[fcs][roll]") {
  // At u3 = 0.2, inside the detent: du7/du3 = 2 * 640 * 0.2 = 256 deg/s,
  // du8/du3 = 4 deg.
  const double gr = operating_point().config.roll_gain;
  check_element("aileron demand per unit stick", stick_lat(),
                signal(&FcsSignals::aileron_demand_deg), {}, [gr](Complex s) {
                  return 4.0 + g4_damper(s) * gr * g9_roll_notch(s) * -256.0 * g8_roll_lag(s);
                });
}

TEST_CASE("yaw elements match eqs 12, 14, 15", "[fcs][yaw]") {
  const double v = operating_point().sensors.tas_mps;
  check_element("G11 yaw-rate washout (C38), per rad/s of r", yaw_rate(),
                signal(&FcsSignals::yaw_rate_washout_deg), {},
                [](Complex s) { return kRd * g11_yaw_washout(s); });
  check_element("C39 lateral acceleration per rad/s of beta_dot", sideslip_rate(),
                signal(&FcsSignals::lateral_acceleration_g), {},
                [v](Complex) { return Complex(v / 9.807); });
  check_element("G12 lateral acceleration network (C40-C42)", sideslip_rate(),
                signal(&FcsSignals::lateral_acceleration_filtered_g),
                signal(&FcsSignals::lateral_acceleration_g), g12_lateral_accel);
  const OutputReading damper_input = [](const FcsSignals& sig, const FcsState&) {
    return sig.yaw_rate_washout_deg + sig.lateral_acceleration_filtered_g;
  };
  check_element("G13 yaw damper (C43-C44), from r", yaw_rate(),
                signal(&FcsSignals::yaw_damper_output_deg), damper_input, g4_damper);
  check_element("G13 yaw damper (C43-C44), from beta_dot", sideslip_rate(),
                signal(&FcsSignals::yaw_damper_output_deg), damper_input, g4_damper);
  check_element("rudder actuator (C9, C45, D3) per unit pedal", pedal(), rudder_deg(), {},
                [](Complex s) { return 11.25 * g6_actuator(s); });
}

TEST_CASE("engine lag matches eq. 16", "[fcs][engine]") {
  check_element(
      "engine lag (C46)", throttle(), [](const FcsSignals&, const FcsState& x) { return x.x51; },
      {}, eq16_engine_lag);
}

TEST_CASE("elements with a finite DC gain have the stated one", "[fcs][dc]") {
  constexpr double kOmegaDc = 1e-7;
  const auto dc = [](const InputPerturbation& input, const OutputReading& output,
                     const OutputReading& reference) {
    return element_response(input, output, reference, kOmegaDc);
  };
  const double gp = operating_point().config.pitch_gain;
  const double gr = operating_point().config.roll_gain;
  const OutputReading gained_pitch_notch = [gp](const FcsSignals& sig, const FcsState&) {
    return gp * sig.pitch_notch_output_degps;
  };
  const OutputReading gained_roll_notch = [gr](const FcsSignals& sig, const FcsState&) {
    return gr * sig.roll_notch_output_degps;
  };
  // G2: K1 = 3.43 deg/s per deg times 22 deg, rounded to 75 by C1. All the
  // comparisons are relative: at omega = 1e-7 a pole at a rad/s is off by 1e-7/a.
  CHECK(std::abs(dc(stick_lon(), signal(&FcsSignals::pitch_demand_lagged_degps), {}) / 75.0 - 1.0) <
        1e-6);
  CHECK(std::abs(dc(pitch_rate(), signal(&FcsSignals::pitch_model_output_degps),
                    signal(&FcsSignals::qfb_degps)) -
                 1.0) < 1e-6);  // G1
  CHECK(std::abs(dc(stick_lon(), signal(&FcsSignals::pitch_notch_output_degps),
                    signal(&FcsSignals::pitch_error_degps)) -
                 1.0) < 1e-6);  // G3
  CHECK(std::abs(dc(stick_lon(), signal(&FcsSignals::pitch_damper_output_deg),
                    gained_pitch_notch) -
                 1.0) < 1e-6);  // G4
  CHECK(std::abs(dc(stick_lon(), elevator_deg(), signal(&FcsSignals::elevator_demand_deg)) - 1.0) <
        1e-6);  // G6
  // G7: 386.8 x39 with x39 = (rd p)(s + 5.5)^2 / ((s + 2)(s + 45)(s + 130)):
  // 386.8 * 30.25 / 11700 = 1.0000598.
  CHECK(std::abs(dc(roll_rate(), signal(&FcsSignals::roll_rate_feedback_degps), {}) / kRd -
                 1.0000598) < 1e-6);
  CHECK(std::abs(dc(stick_lat(), signal(&FcsSignals::roll_notch_output_degps),
                    signal(&FcsSignals::roll_error_degps)) -
                 1.0) < 1e-6);  // G9
  CHECK(std::abs(dc(stick_lat(), signal(&FcsSignals::roll_damper_output_deg),
                    gained_roll_notch) -
                 1.0) < 1e-6);  // G10
  CHECK(std::abs(dc(sideslip_rate(), signal(&FcsSignals::lateral_acceleration_filtered_g),
                    signal(&FcsSignals::lateral_acceleration_g)) -
                 1.0) < 1e-6);                                                            // G12
  CHECK(std::abs(dc(yaw_rate(), signal(&FcsSignals::yaw_rate_washout_deg), {})) < 1e-5);  // G11
  CHECK(std::abs(dc(throttle(), [](const FcsSignals&, const FcsState& x) { return x.x51; }, {}) -
                 1.0) < 1e-6);  // engine
}

TEST_CASE("the FCS poles are the union of the element poles", "[fcs]") {
  const FcsOperatingPoint op = operating_point();
  const test::LinearModel model = test::linearise(op, stick_lon(), signal(&FcsSignals::qfb_degps));
  const Eigen::VectorXcd computed = model.a.eigenvalues();

  const double damper_re = -0.7 * 52.0;
  const double damper_im = 52.0 * std::sqrt(1.0 - 0.7 * 0.7);
  std::vector<Complex> expected = {
      -2.0,  // G2 (x15)
      -50.0,
      -50.0,
      -85.0,
      -85.0,  // G3
      {damper_re, damper_im},
      {damper_re, -damper_im},  // G4
      0.0,
      -18.0,  // G5
      -20.0,  // G6
      -2.0,
      -30.0,
      -60.0,
      -75.0,  // G1
      -2.0,   // G8 (x29)
      -45.0,
      -45.0,
      -78.0,
      -78.0,  // G9
      {damper_re, damper_im},
      {damper_re, -damper_im},  // G10
      -20.0,
      -20.0,  // aileron and spoiler actuators
      -2.0,
      -45.0,
      -130.0,  // G7
      -1.0,    // G11
      -60.0,
      -60.0,
      -20.0,  // G12
      {damper_re, damper_im},
      {damper_re, -damper_im},  // G13
      -20.0,                    // rudder actuator
      -0.5,                     // engine, 1/tau_e
  };
  REQUIRE(expected.size() == static_cast<std::size_t>(computed.size()));
  std::vector<Complex> remaining(computed.data(), computed.data() + computed.size());
  for (const Complex& pole : expected) {
    const auto nearest = std::min_element(remaining.begin(), remaining.end(),
                                          [&pole](const Complex& a, const Complex& b) {
                                            return std::abs(a - pole) < std::abs(b - pole);
                                          });
    INFO("expected pole " << pole << ", nearest computed " << *nearest);
    // Double poles are defective (Jordan blocks): eigenvalue error ~ sqrt(eps).
    CHECK(std::abs(*nearest - pole) <= 1e-5 * std::max(1.0, std::abs(pole)));
    remaining.erase(nearest);
  }
}

TEST_CASE("step and free responses show the stated time constants and damping", "[fcs][time]") {
  constexpr double kDt = 1e-4;
  FcsOperatingPoint op;
  op.config.pitch_gain = -0.588;
  op.state.x51 = 1.0;
  op.inputs.throttle_lever = 1.0;

  SECTION("stick lag G2: 63.2 % of 75 u2 after 0.5 s") {
    op.inputs.stick_lon = -0.5;
    const FcsState x = test::simulate_fcs(op, 0.5, kDt);
    CHECK(2.0 * x.x15 == Approx(-37.5 * (1.0 - std::exp(-1.0))).epsilon(1e-9));
  }
  SECTION("elevator actuator G6: time constant 0.05 s") {
    op.state.x23 = 0.1;  // series trim holds 6.48 deg of demand; nothing moves it
    const FcsState x = test::simulate_fcs(op, 0.05, kDt);
    CHECK(rad_to_deg(surfaces(x).elevator_rad) ==
          Approx(6.48 * (1.0 - std::exp(-1.0))).epsilon(1e-9));
  }
  SECTION("damper servo G4: free response with wn = 52 rad/s, zeta = 0.7") {
    op.state.x21 = 1e-3;
    const double zeta = 0.7;
    const double wn = 52.0;
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double first_extremum_s = kPi / wd;
    // A step that lands exactly on the extremum.
    const FcsState x = test::simulate_fcs(op, first_extremum_s, first_extremum_s / 1000.0);
    // Overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = 4.6 % of the release.
    CHECK(x.x21 ==
          Approx(-1e-3 * std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta))).epsilon(1e-7));
    CHECK(x.x20 == Approx(0.0).margin(1e-9));  // an extremum: zero rate
  }
  SECTION("yaw-rate washout G11: decays with time constant 1 s") {
    op.sensors.r_radps = 0.1;
    const FcsState x = test::simulate_fcs(op, 1.0, kDt);
    const FcsSignals sig = fcs_signals(x, op.inputs, op.sensors, op.config);
    CHECK(sig.yaw_rate_washout_deg == Approx(1.59 * kRd * 0.1 * std::exp(-1.0)).epsilon(1e-9));
  }
  SECTION("engine lag: time constant 2 s") {
    op.inputs.throttle_lever = 5.0;
    const FcsState x = test::simulate_fcs(op, 2.0, 1e-3);
    CHECK(x.x51 == Approx(1.0 + 4.0 * (1.0 - std::exp(-1.0))).epsilon(1e-10));
  }
}

}  // namespace f111

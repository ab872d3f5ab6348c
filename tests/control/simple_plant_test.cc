// Each controller alone against a simple plant: a point-mass F-111 whose
// pitch and roll command augmentation are reduced to their steady-state
// gains and dominant lags. The plant is not the aircraft model; it checks
// that each loop closes with the report's gains, signs and units, settles
// without sustained oscillation, and recovers from saturation without the
// wind-up overshoot the report's limiters exist to prevent. Overshoot and
// settling times are printed.

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

#include "f111/common/units.h"
#include "f111/control/alpha_controller.h"
#include "f111/control/altitude_controller.h"
#include "f111/control/bank_controller.h"
#include "f111/control/climb_angle_controller.h"
#include "f111/control/controller_gains.h"
#include "f111/control/normal_accel_control.h"
#include "f111/control/velocity_controller.h"
#include "f111/fcs/gearing.h"

namespace f111 {

namespace {

constexpr double kDt_s = 1.0 / 60.0;

// Appendix E trim: 237.74 m/s, α 2.35325°, throttle 3.08215.
constexpr double kTrimTas_mps = 237.74;
constexpr double kTrimAlpha_deg = 2.35325;
constexpr double kTrimLever = 3.08215;
constexpr double kZeroLiftAlpha_deg = -0.6;
// Pitch: the CAS turns the stick into the incremental load factor of eq. 20
// in steady state, and α follows as a second-order response (4 rad/s,
// damping 0.7). Lift is linear in α - α_zl and in V² (eq. 21's model).
constexpr double kShortPeriod_radps = 4.0;
constexpr double kShortPeriodDamping = 0.7;
// Roll: the stick commands a roll rate of 200 °/s per unit, reached with a
// 0.3 s lag; positive stick rolls left.
constexpr double kRollRatePerStick_degps = 200.0;
constexpr double kRollLag_radps = 1.0 / 0.3;
// Speed: thrust proportional to the lagged lever (2 s, C46), drag
// balancing it at trim and growing as V².
constexpr double kEngineLag_s = 2.0;
constexpr double kTrimThrustPerMass_mps2 = 1.34;  // 40120 N / 30000 kg

enum Index { kAlpha, kAlphaRate, kGamma, kAltitude, kTas, kRollRate, kBank, kLever, kCount };
using State = std::array<double, kCount>;  // degrees, deg/s, m, m/s, lever

struct Controls {
  double stick_lon = 0.0;
  double stick_lat = 0.0;
  double lever = kTrimLever;
};

double load_factor(const State& x) {
  const double speed_ratio = x[kTas] / kTrimTas_mps;
  return (x[kAlpha] - kZeroLiftAlpha_deg) / (kTrimAlpha_deg - kZeroLiftAlpha_deg) * speed_ratio *
         speed_ratio;
}

State rates(const State& x, const Controls& u) {
  State d{};
  // The incremental load factor the stick commands (eq. 20 inverted).
  const double g_per_stick = -kPitchRateDemandPerStick_degps /
                             (kCompositeFeedbackPerG_degps + kGravity_mps2 * kDegPerRad / x[kTas]);
  const double gravity_g = std::cos(deg_to_rad(x[kGamma])) * std::cos(deg_to_rad(x[kBank]));
  const double speed_ratio = kTrimTas_mps / x[kTas];
  const double alpha_cmd = kZeroLiftAlpha_deg + (gravity_g + g_per_stick * u.stick_lon) *
                                                    speed_ratio * speed_ratio *
                                                    (kTrimAlpha_deg - kZeroLiftAlpha_deg);
  d[kAlpha] = x[kAlphaRate];
  d[kAlphaRate] = kShortPeriod_radps * kShortPeriod_radps * (alpha_cmd - x[kAlpha]) -
                  2.0 * kShortPeriodDamping * kShortPeriod_radps * x[kAlphaRate];
  const double n = load_factor(x);
  d[kGamma] = rad_to_deg(kGravity_mps2 / x[kTas] *
                         (n * std::cos(deg_to_rad(x[kBank])) - std::cos(deg_to_rad(x[kGamma]))));
  d[kAltitude] = x[kTas] * std::sin(deg_to_rad(x[kGamma]));
  const double drag_per_mass = kTrimThrustPerMass_mps2 * (1.0 / (speed_ratio * speed_ratio));
  d[kTas] = kTrimThrustPerMass_mps2 * x[kLever] / kTrimLever - drag_per_mass -
            kGravity_mps2 * std::sin(deg_to_rad(x[kGamma]));
  d[kRollRate] = kRollLag_radps * (-kRollRatePerStick_degps * u.stick_lat - x[kRollRate]);
  d[kBank] = x[kRollRate];
  d[kLever] = (u.lever - x[kLever]) / kEngineLag_s;
  return d;
}

State add(const State& x, double h, const State& d) {
  State y;
  for (std::size_t i = 0; i < kCount; ++i) {
    y[i] = x[i] + h * d[i];
  }
  return y;
}

State rk4(const State& x, const Controls& u, double dt) {
  const State k1 = rates(x, u);
  const State k2 = rates(add(x, dt / 2, k1), u);
  const State k3 = rates(add(x, dt / 2, k2), u);
  const State k4 = rates(add(x, dt, k3), u);
  State y;
  for (std::size_t i = 0; i < kCount; ++i) {
    y[i] = x[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y;
}

State trim_state() {
  State x{};
  x[kAlpha] = kTrimAlpha_deg;
  x[kTas] = kTrimTas_mps;
  x[kLever] = kTrimLever;
  return x;
}

// Overshoot (per cent of the step), 2 % settling time and the residual
// oscillation (peak to peak over the last quarter) of a step response.
struct StepMetrics {
  double overshoot_pct = 0.0;
  double settling_s = 0.0;
  double final_error = 0.0;
  double tail_peak_to_peak = 0.0;
};

StepMetrics step_metrics(const std::vector<double>& y, double initial, double target, double dt,
                         double band_fraction = 0.02) {
  const double step = target - initial;
  StepMetrics m;
  double peak = 0.0;
  std::size_t last_outside = 0;
  for (std::size_t k = 0; k < y.size(); ++k) {
    peak = std::max(peak, (y[k] - target) / step);
    if (std::abs(y[k] - target) > band_fraction * std::abs(step)) {
      last_outside = k + 1;
    }
  }
  m.overshoot_pct = 100.0 * peak;
  m.settling_s = static_cast<double>(last_outside) * dt;
  m.final_error = y.back() - target;
  const auto tail = y.begin() + static_cast<std::ptrdiff_t>(3 * y.size() / 4);
  const auto [lo, hi] = std::minmax_element(tail, y.end());
  m.tail_peak_to_peak = *hi - *lo;
  return m;
}

// Settled without sustained oscillation: within 1 % of the step at the end
// and moving less than 1 % of it over the last quarter of the run.
void check_settled(const StepMetrics& m, double step) {
  CHECK(std::abs(m.final_error) < 0.01 * std::abs(step));
  CHECK(m.tail_peak_to_peak < 0.01 * std::abs(step));
}

void print(const char* name, const StepMetrics& m) {
  std::cout << "[simple plant] " << name << ": overshoot " << m.overshoot_pct << " %, 2% settling "
            << m.settling_s << " s, final error " << m.final_error << ", tail p-p "
            << m.tail_peak_to_peak << "\n";
}

// Flies `seconds` with `controller(t, x, rates) -> Controls` in the loop at
// 60 Hz: the derivative at the current state (with the previous controls)
// supplies the rates, as the full model's evaluate() does.
template <typename Controller>
std::vector<State> fly(State x, double seconds, Controller controller) {
  std::vector<State> history;
  Controls u;
  const int steps = static_cast<int>(std::lround(seconds / kDt_s));
  for (int k = 0; k < steps; ++k) {
    const State d = rates(x, u);
    u = controller(k * kDt_s, x, d);
    history.push_back(x);
    x = rk4(x, u, kDt_s);
  }
  history.push_back(x);
  return history;
}

std::vector<double> column(const std::vector<State>& h, Index i) {
  std::vector<double> c;
  for (const State& x : h) {
    c.push_back(x[i]);
  }
  return c;
}

const ControllerGains kGains = schedule_controller_gains(26.0, 0.7, 400.0, 34225.8);

}  // namespace

TEST_CASE("simple plant: alpha step and ramp", "[control][simple_plant][alpha]") {
  AlphaController alpha(kGains.alpha);
  const double target = kTrimAlpha_deg + 2.0;
  const auto h = fly(trim_state(), 10.0, [&](double, const State& x, const State& d) {
    Controls u;
    u.stick_lon =
        alpha.step({deg_to_rad(target), deg_to_rad(x[kAlpha]), deg_to_rad(d[kAlpha])}, kDt_s);
    return u;
  });
  const StepMetrics m = step_metrics(column(h, kAlpha), kTrimAlpha_deg, target, kDt_s);
  print("alpha +2 deg step", m);
  check_settled(m, 2.0);

  // Ramp at 1 °/s for 3 s, then held: the PI loop's type 1 ramp error
  // is finite and vanishes after the ramp.
  alpha.reset();
  double max_ramp_error = 0.0;
  const auto r = fly(trim_state(), 12.0, [&](double t, const State& x, const State& d) {
    const double ref = kTrimAlpha_deg + std::clamp(t, 0.0, 3.0);
    if (t > 1.0 && t <= 3.0) {
      max_ramp_error = std::max(max_ramp_error, std::abs(ref - x[kAlpha]));
    }
    Controls u;
    u.stick_lon =
        alpha.step({deg_to_rad(ref), deg_to_rad(x[kAlpha]), deg_to_rad(d[kAlpha])}, kDt_s);
    return u;
  });
  std::cout << "[simple plant] alpha 1 deg/s ramp: max tracking error " << max_ramp_error
            << " deg, final error " << r.back()[kAlpha] - (kTrimAlpha_deg + 3.0) << " deg\n";
  CHECK(max_ramp_error < 0.5);
  CHECK(std::abs(r.back()[kAlpha] - (kTrimAlpha_deg + 3.0)) < 0.01);
}

// A PI + α̇ law like Fig. 7 but with a bare integrator, for comparison.
struct UnlimitedAlphaLaw {
  AlphaGains gains;
  double integral_deg_s = 0.0;
  double step(double error_deg, double alpha_dot_degps) {
    integral_deg_s += error_deg * kDt_s;
    return limit_stick_lon(gains.proportional_per_deg * error_deg +
                           gains.integral_per_deg_s * integral_deg_s +
                           gains.alpha_rate_per_degps * alpha_dot_degps);
  }
};

// Holds an α demand of 45° (beyond full aft stick here, which gives about
// 37°) for 5 s, then returns it to trim; the undershoot below trim as a
// percentage of the return step.
template <typename Law>
double windup_recovery_overshoot_pct(Law law) {
  const auto h = fly(trim_state(), 20.0, [&](double t, const State& x, const State& d) {
    const double ref = t < 5.0 ? 45.0 : kTrimAlpha_deg;
    Controls u;
    u.stick_lon = law(ref, x, d);
    return u;
  });
  const std::vector<State> after(h.begin() + 5 * 60, h.end());
  const StepMetrics m =
      step_metrics(column(after, kAlpha), after.front()[kAlpha], kTrimAlpha_deg, kDt_s);
  return m.overshoot_pct;
}

TEST_CASE("simple plant: alpha anti-windup", "[control][simple_plant][alpha]") {
  // The unsaturated response to a step of the same size (from 37° down):
  // the limited integrator should add nothing to it.
  AlphaController reference_loop(kGains.alpha);
  State high = trim_state();
  high[kAlpha] = 37.0;
  reference_loop.reset(kStickLonFullAft);
  const auto linear = fly(high, 15.0, [&](double, const State& x, const State& d) {
    Controls u;
    u.stick_lon = reference_loop.step(
        {deg_to_rad(kTrimAlpha_deg), deg_to_rad(x[kAlpha]), deg_to_rad(d[kAlpha])}, kDt_s);
    return u;
  });
  const double linear_pct =
      step_metrics(column(linear, kAlpha), 37.0, kTrimAlpha_deg, kDt_s).overshoot_pct;

  AlphaController alpha(kGains.alpha);
  double saturated_s = 0.0;
  double worst_integral_term = 0.0;
  const double limited_pct =
      windup_recovery_overshoot_pct([&](double ref, const State& x, const State& d) {
        const double stick =
            alpha.step({deg_to_rad(ref), deg_to_rad(x[kAlpha]), deg_to_rad(d[kAlpha])}, kDt_s);
        saturated_s += stick == kStickLonFullAft ? kDt_s : 0.0;
        const double term = kGains.alpha.integral_per_deg_s * alpha.integrator_deg_s();
        worst_integral_term = std::max(worst_integral_term, std::abs(term));
        return stick;
      });
  UnlimitedAlphaLaw bare{kGains.alpha};
  const double bare_pct =
      windup_recovery_overshoot_pct([&](double ref, const State& x, const State& d) {
        return bare.step(ref - x[kAlpha], d[kAlpha]);
      });
  std::cout << "[simple plant] alpha 45 deg demand for 5 s: stick saturated " << saturated_s
            << " s; undershoot after return " << limited_pct << " % (limited integrator), "
            << bare_pct << " % (bare integrator), " << linear_pct << " % (same step unsaturated)\n";
  CHECK(saturated_s > 4.5);
  CHECK(worst_integral_term <= 1.0 + 1e-12);  // the integral alone within the stick travel
  CHECK(limited_pct <= linear_pct + 2.0);
  CHECK(bare_pct > limited_pct + 10.0);  // the limit is what prevents the overshoot
}

TEST_CASE("simple plant: altitude step, and hold in a 60 deg turn",
          "[control][simple_plant][altitude]") {
  AltitudeController altitude(kGains.altitude);
  const double h0 = ft_to_m(400.0);
  const double target = h0 + ft_to_m(200.0);
  State x0 = trim_state();
  x0[kAltitude] = h0;
  const auto h = fly(x0, 60.0, [&](double, const State& x, const State& d) {
    Controls u;
    u.stick_lon =
        altitude.step({target, x[kAltitude], d[kAltitude], deg_to_rad(x[kGamma]), 0.0, 0.0}, kDt_s);
    return u;
  });
  const StepMetrics m = step_metrics(column(h, kAltitude), h0, target, kDt_s);
  print("altitude +200 ft step", m);
  check_settled(m, ft_to_m(200.0));

  // A 60° level turn with the bank held open loop at 60° (2 g). With no
  // integrator the 2 g stick of eq. 20 must come from an altitude error:
  // e = δlon / (2 Khp), the droop the loop settles at.
  altitude.reset();
  State turning = x0;
  turning[kBank] = 60.0;
  double worst_ft = 0.0;
  const double droop_ft = m_to_ft(steady_state_stick_lon(2.0, 0.0, deg_to_rad(60.0), kTrimTas_mps) /
                                  (2.0 * kGains.altitude.proportional_per_m));
  const auto turn = fly(turning, 60.0, [&](double, const State& x, const State& d) {
    worst_ft = std::max(worst_ft, std::abs(m_to_ft(x[kAltitude] - h0)));
    Controls u;
    u.stick_lon = altitude.step(
        {h0, x[kAltitude], d[kAltitude], deg_to_rad(x[kGamma]), deg_to_rad(60.0), 0.0}, kDt_s);
    return u;
  });
  const double final_droop_ft = m_to_ft(h0 - turn.back()[kAltitude]);
  std::cout << "[simple plant] altitude hold entering a 60 deg bank: droop " << final_droop_ft
            << " ft (PD prediction " << droop_ft << " ft), worst " << worst_ft << " ft\n";
  CHECK(final_droop_ft == Approx(droop_ft).epsilon(0.02));
  CHECK(worst_ft < 1.25 * droop_ft);
}

TEST_CASE("simple plant: climb angle step", "[control][simple_plant][climb]") {
  ClimbAngleController climb(kGains.climb_angle);
  const double target = 5.0;
  const auto h = fly(trim_state(), 30.0, [&](double, const State& x, const State& d) {
    Controls u;
    u.stick_lon =
        climb.step({deg_to_rad(target), deg_to_rad(x[kGamma]), deg_to_rad(d[kGamma])}, kDt_s);
    return u;
  });
  const StepMetrics m = step_metrics(column(h, kGamma), 0.0, target, kDt_s);
  print("climb angle +5 deg step", m);
  check_settled(m, target);
}

TEST_CASE("simple plant: bank step and anti-windup", "[control][simple_plant][bank]") {
  std::vector<double> overshoot_pct;
  for (const double target : {30.0, 60.0, 90.0}) {
    BankController bank(kGains.bank);
    const auto h = fly(trim_state(), 40.0, [&](double, const State& x, const State& d) {
      Controls u;
      u.stick_lat = bank.step(
          {deg_to_rad(target), deg_to_rad(x[kBank]), deg_to_rad(d[kBank]), std::nullopt}, kDt_s);
      return u;
    });
    const StepMetrics m = step_metrics(column(h, kBank), 0.0, target, kDt_s);
    print(target == 30.0   ? "bank 30 deg step"
          : target == 60.0 ? "bank 60 deg step"
                           : "bank 90 deg step (saturates)",
          m);
    check_settled(m, target);
    overshoot_pct.push_back(m.overshoot_pct);
  }
  // 90° saturates the stick for most of the roll; conditional integration
  // keeps the overshoot no larger than the unsaturated 30° step's.
  CHECK(overshoot_pct[2] <= overshoot_pct[0] + 2.0);
}

TEST_CASE("simple plant: bank roll-in on eq. 29's reference, integrator band",
          "[control][simple_plant][bank]") {
  // Eq. 29: φ_ref = φ_ss (1 - (1 + ωn t) e^(-ωn t)), ωn = 1.5 rad/s, to the
  // 70.53° of a 3 g turn. This plant needs no stick to hold a bank, so the
  // PD alone ends on φ_ss; the integrator can only add an overshoot by what
  // it charges on the roll-in lag.
  constexpr double kBankSs_deg = 70.5288;
  constexpr double kOmega_radps = 1.5;
  const auto reference = [](double t) {
    return kBankSs_deg * (1.0 - (1.0 + kOmega_radps * t) * std::exp(-kOmega_radps * t));
  };
  const auto reference_rate = [](double t) {
    return kBankSs_deg * kOmega_radps * kOmega_radps * t * std::exp(-kOmega_radps * t);
  };
  struct RollIn {
    double peak_deg = 0.0;
    double final_deg = 0.0;
    bool held_until_in_band = true;
  };
  const auto roll_in = [&](const BankGains& gains) {
    BankController bank(gains);
    RollIn r;
    bool entered_band = false;
    const auto h = fly(trim_state(), 20.0, [&](double t, const State& x, const State& d) {
      entered_band = entered_band || std::abs(reference(t) - x[kBank]) <= kBankIntegrationBand_deg;
      Controls u;
      u.stick_lat = bank.step({deg_to_rad(reference(t)), deg_to_rad(x[kBank]), deg_to_rad(d[kBank]),
                               deg_to_rad(reference_rate(t))},
                              kDt_s);
      if (!entered_band && bank.integrator_deg_s() != 0.0 && t > 0.0) {
        r.held_until_in_band = false;
      }
      return u;
    });
    for (const State& x : h) {
      r.peak_deg = std::max(r.peak_deg, x[kBank]);
    }
    r.final_deg = h.back()[kBank];
    return r;
  };
  BankGains banded = kGains.bank;
  banded.integrate_near_reference_only = true;
  BankGains pd_only = kGains.bank;
  pd_only.integral_per_deg_s = 0.0;
  const RollIn report_pid = roll_in(kGains.bank);
  const RollIn band = roll_in(banded);
  const RollIn pd = roll_in(pd_only);
  std::cout << "[simple plant] roll-in to 70.5 deg: peak " << report_pid.peak_deg
            << " deg (report's PID), " << band.peak_deg << " deg (band rule), " << pd.peak_deg
            << " deg (Kphi_i = 0)\n";
  CHECK(band.held_until_in_band);
  // The rule's purpose: at least three quarters of the roll-in overshoot
  // gone; what is left is the integrator's charge inside the band.
  CHECK(band.peak_deg - kBankSs_deg < 0.25 * (report_pid.peak_deg - kBankSs_deg));
  CHECK(pd.peak_deg <= band.peak_deg);
  CHECK(band.final_deg == Approx(kBankSs_deg).margin(0.01 * kBankSs_deg));
}

TEST_CASE("simple plant: airspeed step with the throttle profile",
          "[control][simple_plant][velocity]") {
  VelocityController velocity(kGains.velocity, kTrimLever);
  const double target = kTrimTas_mps + 10.0;
  const auto h = fly(trim_state(), 240.0, [&](double, const State& x, const State& d) {
    Controls u;
    u.lever = velocity.step({target, x[kTas], d[kTas], std::nullopt}, kDt_s);
    return u;
  });
  const StepMetrics m = step_metrics(column(h, kTas), kTrimTas_mps, target, kDt_s);
  print("airspeed +10 m/s step", m);
  // Table 6's PI with the engine's 2 s lag is lightly damped: a slowly
  // decaying oscillation about the reference.
  const auto window_peak_to_peak = [&h](double from_s, double to_s) {
    const auto first = h.begin() + static_cast<std::ptrdiff_t>(from_s / kDt_s);
    const auto last = h.begin() + static_cast<std::ptrdiff_t>(to_s / kDt_s);
    const auto [lo, hi] = std::minmax_element(
        first, last, [](const State& a, const State& b) { return a[kTas] < b[kTas]; });
    return (*hi)[kTas] - (*lo)[kTas];
  };
  const double early = window_peak_to_peak(40.0, 80.0);
  const double late = window_peak_to_peak(200.0, 240.0);
  std::cout << "[simple plant]   airspeed p-p 40-80 s " << early << " m/s, 200-240 s " << late
            << " m/s\n";
  CHECK(late < 0.25 * early);
  CHECK(std::abs(m.final_error) < 0.01 * 10.0);
}

}  // namespace f111

// The controllers flying the full F-111C model: trim, then 60 Hz RK4 with
// the controllers in the loop (§6.3), at several conditions across the
// subsonic envelope, with the Table 6 gains scheduled at the start of each
// manoeuvre and then held (§3.3). Step and ramp responses are printed with
// their overshoot and settling time; docs/controllers.md records them.
//
// The references are those of the report's manoeuvres where a manoeuvre is
// being imitated: the bank reference of a level turn is eq. 29's
// critically damped step (ωn = 1.5 rad/s), written here in closed form so
// that these tests do not depend on the manoeuvre generators.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/alpha_controller.h"
#include "f111/control/altitude_controller.h"
#include "f111/control/bank_controller.h"
#include "f111/control/climb_angle_controller.h"
#include "f111/control/controller_gains.h"
#include "f111/control/normal_accel_control.h"
#include "f111/control/second_order_filter.h"
#include "f111/control/velocity_controller.h"
#include "f111/database/aircraft_database.h"
#include "f111/fcs/fcs_config.h"
#include "f111/fcs/throttle_profile.h"
#include "f111/trim/trim.h"

namespace f111 {

namespace {

constexpr double kDt_s = 1.0 / 60.0;  // the report's integration step (§6.3)

std::shared_ptr<const AircraftDatabase> windtunnel_database() {
  static const auto database = std::make_shared<const AircraftDatabase>(
      AircraftDatabase::load(default_data_dir() / "database", "windtunnel"));
  return database;
}

struct TestCondition {
  const char* name;
  double sweep_deg;
  double mach;
  double altitude_ft;
  double mass_kg = 30000.0;
};

// Across the subsonic envelope: the Appendix E point; 30 000 ft, below q̂
// (altitude gains scaled by 0.76); a fast point in the climb-angle
// schedule's first branch (Λ < 35°, M > 0.49 + 0.01Λ); a mid-sweep high
// point (scaled by 0.88); and the fully swept wing (q̂ = 37 845 Pa, scaled
// by 0.82).
const TestCondition kAppendixE = {"L26 M0.70 400ft", 26.0, 0.70, 400.0};
const std::vector<TestCondition> kConditions = {
    kAppendixE,
    {"L26 M0.70 30kft", 26.0, 0.70, 30000.0},
    {"L16 M0.80 10kft", 16.0, 0.80, 10000.0},
    {"L45 M0.85 20kft", 45.0, 0.85, 20000.0},
    {"L72.5 M0.80 10kft", 72.5, 0.80, 10000.0},
};

// Where this model can pull 3 g (at Λ 45°, M 0.85, 20 000 ft it stalls
// near 2.9 g) and has the height to sink in a turn flown without an
// altitude loop.
const std::vector<TestCondition> kThreeGConditions = {
    {"L26 M0.70 10kft", 26.0, 0.70, 10000.0},
    {"L16 M0.80 10kft", 16.0, 0.80, 10000.0},
    {"L45 M0.80 10kft", 45.0, 0.80, 10000.0},
};

struct Flight {
  AircraftModel model;
  TrimSummary trimmed;
  ControllerGains gains;
};

Flight trimmed_flight(const TestCondition& c) {
  AircraftConfig config;
  config.sweep_deg = c.sweep_deg;
  AircraftModel model(windtunnel_database(), config);
  TrimCondition condition;
  condition.mass_kg = c.mass_kg;
  condition.altitude_ft = c.altitude_ft;
  condition.mach = c.mach;
  TrimSummary trimmed = trim(model, condition);
  INFO(c.name << ": " << trimmed.message);
  REQUIRE(trimmed.converged());
  // §3.3: scheduled for the condition at the start of the manoeuvre, held.
  const ControllerGains gains = schedule_controller_gains(
      c.sweep_deg, trimmed.outputs.mach, c.altitude_ft, trimmed.outputs.dynamic_pressure_Pa);
  return {std::move(model), std::move(trimmed), gains};
}

// What the tests look at, one row a step.
struct Sample {
  double t_s = 0.0;
  double alpha_deg = 0.0;
  double altitude_ft = 0.0;
  double gamma_deg = 0.0;
  double bank_deg = 0.0;
  double tas_mps = 0.0;
  double normal_accel_g = 0.0;
  double stick_lon = 0.0;
  double stick_lat = 0.0;
  double lever = 0.0;
};

using Law =
    std::function<void(double t, const AircraftState&, const AircraftDerivative&, PilotInputs&)>;

// The loop of §6.3: at each step the model's derivative at the current
// state (with the inputs of the step before) gives the rates the
// controllers read; the law sets the inputs; RK4 advances with them held.
std::vector<Sample> fly(const Flight& flight, double seconds, const Law& law) {
  AircraftState x = flight.trimmed.state;
  PilotInputs u = flight.trimmed.inputs;
  AircraftScratch scratch;
  AircraftDerivative d;
  std::vector<Sample> samples;
  const int steps = static_cast<int>(std::lround(seconds / kDt_s));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kDt_s;
    evaluate(flight.model, x, u, scratch, d);
    law(t, x, d, u);
    samples.push_back({t, rad_to_deg(x.airframe.alpha_rad), m_to_ft(x.airframe.altitude_m),
                       rad_to_deg(x.airframe.gammaw_rad), rad_to_deg(x.airframe.phi_rad),
                       x.airframe.tas_mps, d.outputs.airframe.normal_accel_g, u.stick_lon,
                       u.stick_lat, u.throttle_lever});
    if (k < steps) {
      x = rk4_step(flight.model, x, u, kDt_s, scratch);
    }
  }
  return samples;
}

using Field = double (*)(const Sample&);
double alpha_of(const Sample& s) { return s.alpha_deg; }
double altitude_of(const Sample& s) { return s.altitude_ft; }
double gamma_of(const Sample& s) { return s.gamma_deg; }
double bank_of(const Sample& s) { return s.bank_deg; }
double tas_of(const Sample& s) { return s.tas_mps; }

// Overshoot (per cent of the step), 10-90 % rise time, settling time into
// ±2 % of the step, final error, and the peak-to-peak movement over the
// last quarter of the run (a sustained oscillation shows there).
struct StepMetrics {
  double overshoot_pct = 0.0;
  double rise_s = 0.0;
  double settling_s = 0.0;
  double final_error = 0.0;
  double tail_peak_to_peak = 0.0;
};

StepMetrics step_metrics(const std::vector<Sample>& samples, Field field, double t0, double initial,
                         double target) {
  const double step = target - initial;
  StepMetrics m;
  double peak = 0.0;
  double t10 = -1.0, t90 = -1.0, last_outside = t0;
  for (const Sample& s : samples) {
    if (s.t_s < t0) continue;
    const double progress = (field(s) - initial) / step;
    peak = std::max(peak, progress - 1.0);
    if (t10 < 0.0 && progress >= 0.1) t10 = s.t_s;
    if (t90 < 0.0 && progress >= 0.9) t90 = s.t_s;
    if (std::abs(progress - 1.0) > 0.02) last_outside = s.t_s + kDt_s;
  }
  m.overshoot_pct = 100.0 * peak;
  m.rise_s = t90 - t10;
  m.settling_s = last_outside - t0;
  m.final_error = field(samples.back()) - target;
  const auto tail = samples.begin() + static_cast<std::ptrdiff_t>(3 * samples.size() / 4);
  const auto [lo, hi] = std::minmax_element(
      tail, samples.end(),
      [field](const Sample& a, const Sample& b) { return field(a) < field(b); });
  m.tail_peak_to_peak = field(*hi) - field(*lo);
  return m;
}

void report(const std::string& what, const StepMetrics& m) {
  std::cout << "[closed loop] " << what << ": overshoot " << m.overshoot_pct << " %, rise "
            << m.rise_s << " s, 2% settling " << m.settling_s << " s, final error " << m.final_error
            << ", tail p-p " << m.tail_peak_to_peak << "\n";
}

// Settled without sustained oscillation: within 2 % of the step at the end
// and moving less than 2 % of it over the last quarter of the run.
void check_settled(const StepMetrics& m, double step) {
  CHECK(std::abs(m.final_error) < 0.02 * std::abs(step));
  CHECK(m.tail_peak_to_peak < 0.02 * std::abs(step));
}

// Largest |reference - value| over [from, to).
double max_tracking_error(const std::vector<Sample>& samples, Field field,
                          const std::function<double(double)>& reference, double from, double to) {
  double worst = 0.0;
  for (const Sample& s : samples) {
    if (s.t_s >= from && s.t_s < to) {
      worst = std::max(worst, std::abs(reference(s.t_s) - field(s)));
    }
  }
  return worst;
}

// Eq. 29: the level turn's bank reference, the step φ_ss from t_on to t_off
// through ωn²/(s + ωn)², in closed form with its rate.
struct TurnBankReference {
  double bank_rad;
  double t_on_s;
  double t_off_s;
  static constexpr double kNaturalFrequency_radps = 1.5;

  static double step_response(double t) {
    const double w = kNaturalFrequency_radps;
    return t <= 0.0 ? 0.0 : 1.0 - (1.0 + w * t) * std::exp(-w * t);
  }
  static double step_rate(double t) {
    const double w = kNaturalFrequency_radps;
    return t <= 0.0 ? 0.0 : w * w * t * std::exp(-w * t);
  }
  double at(double t) const {
    return bank_rad * (step_response(t - t_on_s) - step_response(t - t_off_s));
  }
  double rate(double t) const {
    return bank_rad * (step_rate(t - t_on_s) - step_rate(t - t_off_s));
  }
};

// The three loops of the report's level turn (§4.5): bank on eq. 29's
// reference, altitude held at the trim altitude (the bank reference sets
// its compensation), airspeed held at the trim speed.
struct LevelTurnLoops {
  LevelTurnLoops(const Flight& flight, const TurnBankReference& reference,
                 const AltitudeGains& altitude_gains, const BankGains& bank_gains)
      : bank_ref(reference),
        h0_m(flight.trimmed.state.airframe.altitude_m),
        v0_mps(flight.trimmed.state.airframe.tas_mps),
        altitude(altitude_gains),
        bank(bank_gains),
        velocity(flight.gains.velocity, flight.trimmed.inputs.throttle_lever) {}

  void step(double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
    const double phi_ref = bank_ref.at(t);
    u.stick_lat =
        bank.step({phi_ref, x.airframe.phi_rad, d.rates.airframe.phi_rad, bank_ref.rate(t)}, kDt_s);
    u.stick_lon = altitude.step({h0_m, x.airframe.altitude_m, d.rates.airframe.altitude_m,
                                 x.airframe.gammaw_rad, phi_ref, 0.0, x.airframe.tas_mps},
                                kDt_s);
    u.throttle_lever =
        velocity.step({v0_mps, x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
  }

  TurnBankReference bank_ref;
  double h0_m;
  double v0_mps;
  AltitudeController altitude;
  BankController bank;
  VelocityController velocity;
};

}  // namespace

TEST_CASE("closed loop: alpha step and ramp", "[control][closed_loop][alpha]") {
  for (const TestCondition& c : kConditions) {
    const Flight flight = trimmed_flight(c);
    const double alpha0 = rad_to_deg(flight.trimmed.state.airframe.alpha_rad);
    AlphaController alpha(flight.gains.alpha);
    const auto step = fly(
        flight, 15.0,
        [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
          const double ref = alpha0 + (t < 1.0 ? 0.0 : 1.0);
          u.stick_lon = alpha.step(
              {deg_to_rad(ref), x.airframe.alpha_rad, d.outputs.airframe.alpha_dot_radps}, kDt_s);
        });
    const StepMetrics m = step_metrics(step, alpha_of, 1.0, alpha0, alpha0 + 1.0);
    report(std::string(c.name) + " alpha +1 deg step", m);
    check_settled(m, 1.0);

    // 1 °/s for 2 s, then held.
    alpha.reset();
    const auto ramp_ref = [alpha0](double t) { return alpha0 + std::clamp(t - 1.0, 0.0, 2.0); };
    const auto ramp = fly(
        flight, 15.0,
        [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
          u.stick_lon = alpha.step(
              {deg_to_rad(ramp_ref(t)), x.airframe.alpha_rad, d.outputs.airframe.alpha_dot_radps},
              kDt_s);
        });
    const double ramp_error = max_tracking_error(ramp, alpha_of, ramp_ref, 1.5, 3.0);
    const StepMetrics after = step_metrics(ramp, alpha_of, 3.0, alpha0, alpha0 + 2.0);
    std::cout << "[closed loop] " << c.name << " alpha 1 deg/s ramp: max error during ramp "
              << ramp_error << " deg; after it: overshoot " << after.overshoot_pct
              << " %, settling " << after.settling_s << " s\n";
    CHECK(ramp_error < 0.2);
    check_settled(after, 2.0);
  }
}

TEST_CASE("closed loop: alpha loop at low dynamic pressure and high trim alpha",
          "[control][closed_loop][alpha]") {
  // Table 6's α gains are not scheduled. On this model the loop they close
  // is stable down to q̄ 9.8 kPa (Λ26 M0.55 20 000 ft, trim α 8.5° at
  // 30 000 kg) and diverges at 8.1 kPa (M0.5, trim α 10.5°), even for a
  // 0.2° step: a linear instability, not saturation. It is not the loop
  // gain growing as q̄ falls: scaling the three gains by q̄/34 kPa makes it
  // worse (docs/controllers.md). The valid region is stated in the docs;
  // this test pins both sides of its edge.
  const TestCondition inside = {"L26 M0.55 20kft", 26.0, 0.55, 20000.0};
  const TestCondition outside = {"L26 M0.50 20kft", 26.0, 0.50, 20000.0};
  const auto alpha_step = [](const Flight& flight, double step_deg) {
    const double alpha0 = rad_to_deg(flight.trimmed.state.airframe.alpha_rad);
    AlphaController alpha(flight.gains.alpha);
    const auto s =
        fly(flight, 20.0,
            [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
              u.stick_lon = alpha.step({deg_to_rad(alpha0 + (t < 1.0 ? 0.0 : step_deg)),
                                        x.airframe.alpha_rad, d.outputs.airframe.alpha_dot_radps},
                                       kDt_s);
            });
    return step_metrics(s, alpha_of, 1.0, alpha0, alpha0 + step_deg);
  };
  const Flight stable = trimmed_flight(inside);
  for (const double step_deg : {0.2, 1.0}) {
    const StepMetrics m = alpha_step(stable, step_deg);
    report(std::string(inside.name) + " (q " +
               std::to_string(stable.trimmed.outputs.dynamic_pressure_Pa) + " Pa) alpha +" +
               std::to_string(step_deg) + " deg step",
           m);
    check_settled(m, step_deg);
  }
  const Flight unstable = trimmed_flight(outside);
  const StepMetrics m = alpha_step(unstable, 0.2);
  report(std::string(outside.name) + " (q " +
             std::to_string(unstable.trimmed.outputs.dynamic_pressure_Pa) +
             " Pa, outside the valid region) alpha +0.2 deg step",
         m);
  CHECK(m.tail_peak_to_peak > 10.0 * 0.2);
}

namespace {

// Fig. 7's law with a bare, unlimited integrator: what the integrator
// limits are there to prevent.
struct UnlimitedAlphaLaw {
  AlphaGains gains;
  double integral_deg_s = 0.0;
  double step(double error_deg, double alpha_dot_degps, double dt_s, const StickLonBounds& b) {
    integral_deg_s += error_deg * dt_s;
    return limit_stick_lon(gains.proportional_per_deg * error_deg +
                               gains.integral_per_deg_s * integral_deg_s +
                               gains.alpha_rate_per_degps * alpha_dot_degps,
                           b);
  }
};

}  // namespace

TEST_CASE("closed loop: alpha anti-windup against the eq. 25 stick bound",
          "[control][closed_loop][alpha][windup]") {
  // A pull-up asking for the α of 5 g (eq. 21) while eq. 25 bounds the
  // stick at 3 g: the stick sits on the bound for 5 s with a large α
  // error; then the demand returns to trim α. The report's integrator
  // limits keep the integral term within the stick travel, so the return
  // should look like an ordinary α step, not a wind-up overshoot.
  const Flight flight = trimmed_flight(kAppendixE);
  const double alpha_trim_rad = flight.trimmed.state.airframe.alpha_rad;
  const double v_trim = flight.trimmed.state.airframe.tas_mps;
  constexpr double kHold_s = 5.0;
  const auto demand_rad = [&](double t, double tas_mps) {
    return t < 1.0 || t >= 1.0 + kHold_s
               ? alpha_trim_rad
               : alpha_reference_for_normal_accel(5.0, tas_mps, v_trim, alpha_trim_rad);
  };
  const auto bounds_at = [](const AircraftState& x) {
    return normal_accel_stick_bounds(-1.0, 3.0, x.airframe.gammaw_rad, 0.0, x.airframe.tas_mps);
  };

  AlphaController alpha(flight.gains.alpha);
  double on_bound_s = 0.0, worst_integral_term = 0.0;
  const auto limited =
      fly(flight, 1.0 + kHold_s + 8.0,
          [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
            const StickLonBounds b = bounds_at(x);
            u.stick_lon = alpha.step({demand_rad(t, x.airframe.tas_mps), x.airframe.alpha_rad,
                                      d.outputs.airframe.alpha_dot_radps},
                                     kDt_s, b);
            on_bound_s += u.stick_lon == b.lower ? kDt_s : 0.0;
            worst_integral_term = std::max(
                worst_integral_term,
                std::abs(flight.gains.alpha.integral_per_deg_s * alpha.integrator_deg_s()));
          });
  UnlimitedAlphaLaw bare{flight.gains.alpha};
  const auto wound =
      fly(flight, 1.0 + kHold_s + 8.0,
          [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
            u.stick_lon =
                bare.step(rad_to_deg(demand_rad(t, x.airframe.tas_mps) - x.airframe.alpha_rad),
                          rad_to_deg(d.outputs.airframe.alpha_dot_radps), kDt_s, bounds_at(x));
          });
  const double alpha_trim = rad_to_deg(alpha_trim_rad);
  const auto at_return = [](const std::vector<Sample>& s) { return s[6 * 60].alpha_deg; };
  const StepMetrics m_limited =
      step_metrics(limited, alpha_of, 1.0 + kHold_s, at_return(limited), alpha_trim);
  const StepMetrics m_wound =
      step_metrics(wound, alpha_of, 1.0 + kHold_s, at_return(wound), alpha_trim);

  // The same return from the same α without saturation: α held at the
  // bounded value by the controller alone, then the step back to trim.
  AlphaController fresh(flight.gains.alpha);
  const double held_deg = at_return(limited);
  const auto unsaturated = fly(
      flight, 1.0 + kHold_s + 8.0,
      [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
        const double ref_deg = t < 1.0 || t >= 1.0 + kHold_s ? alpha_trim : held_deg;
        u.stick_lon = fresh.step(
            {deg_to_rad(ref_deg), x.airframe.alpha_rad, d.outputs.airframe.alpha_dot_radps}, kDt_s);
      });
  const StepMetrics m_unsaturated =
      step_metrics(unsaturated, alpha_of, 1.0 + kHold_s, at_return(unsaturated), alpha_trim);
  std::cout << "[closed loop] alpha wind-up: stick on the 3 g bound " << on_bound_s
            << " s at alpha " << held_deg << " deg; undershoot after the return "
            << m_limited.overshoot_pct << " % (report's integrator limits), "
            << m_wound.overshoot_pct << " % (bare integrator), " << m_unsaturated.overshoot_pct
            << " % (same return, never saturated); worst |Kai I| " << worst_integral_term << "\n";
  CHECK(on_bound_s > kHold_s - 1.0);
  CHECK(worst_integral_term <= 1.0 + 1e-12);
  CHECK(m_limited.overshoot_pct <= m_unsaturated.overshoot_pct + 5.0);
  CHECK(m_wound.overshoot_pct > m_limited.overshoot_pct + 20.0);
  check_settled(m_limited, held_deg - alpha_trim);
}

TEST_CASE("closed loop: altitude step and ramp", "[control][closed_loop][altitude]") {
  for (const TestCondition& c : kConditions) {
    const Flight flight = trimmed_flight(c);
    const double h0 = flight.trimmed.state.airframe.altitude_m;
    AltitudeController altitude(flight.gains.altitude);
    const double step_m = ft_to_m(50.0);
    const auto step =
        fly(flight, 80.0,
            [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
              u.stick_lon = altitude.step({h0 + (t < 1.0 ? 0.0 : step_m), x.airframe.altitude_m,
                                           d.rates.airframe.altitude_m, x.airframe.gammaw_rad, 0.0,
                                           0.0, x.airframe.tas_mps},
                                          kDt_s);
            });
    const StepMetrics m = step_metrics(step, altitude_of, 1.0, m_to_ft(h0), m_to_ft(h0) + 50.0);
    report(std::string(c.name) + " altitude +50 ft step", m);
    check_settled(m, 50.0);

    // A 10 ft/s climb for 20 s with the rate given, then level.
    altitude.reset();
    const auto ramp_ref_ft = [&](double t) {
      return m_to_ft(h0) + 10.0 * std::clamp(t - 1.0, 0.0, 20.0);
    };
    const auto ramp =
        fly(flight, 60.0,
            [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
              const double rate_mps = t >= 1.0 && t < 21.0 ? ft_to_m(10.0) : 0.0;
              u.stick_lon = altitude.step(
                  {ft_to_m(ramp_ref_ft(t)), x.airframe.altitude_m, d.rates.airframe.altitude_m,
                   x.airframe.gammaw_rad, 0.0, rate_mps, x.airframe.tas_mps},
                  kDt_s);
            });
    const double ramp_error = max_tracking_error(ramp, altitude_of, ramp_ref_ft, 11.0, 21.0);
    const StepMetrics after =
        step_metrics(ramp, altitude_of, 21.0, m_to_ft(h0), m_to_ft(h0) + 200.0);
    std::cout << "[closed loop] " << c.name << " altitude 10 ft/s ramp: max error in the climb "
              << ramp_error << " ft; after levelling: overshoot " << after.overshoot_pct
              << " %, final error " << after.final_error << " ft\n";
    check_settled(after, 200.0);
  }
}

namespace {

struct TurnHoldResult {
  double steady_droop_ft = 0.0;  // mean over 30–40 s, positive below h0
  double worst_ft = 0.0;
  double predicted_droop_ft = 0.0;  // the PD relation e = δlon(eq. 20) / (2 Khp)
};

// Bank, altitude and airspeed controllers together, as the report's level
// turn (§4.5) flies them: a 60° reference bank from 2 s to 42 s.
TurnHoldResult fly_60_deg_turn(const TestCondition& c, bool feedforward) {
  const Flight flight = trimmed_flight(c);
  const double h0 = flight.trimmed.state.airframe.altitude_m;
  AltitudeGains altitude_gains = flight.gains.altitude;
  altitude_gains.turn_stick_feedforward = feedforward;
  LevelTurnLoops loops(flight, {deg_to_rad(60.0), 2.0, 42.0}, altitude_gains, flight.gains.bank);
  TurnHoldResult result;
  const auto s = fly(
      flight, 52.0,
      [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
        loops.step(t, x, d, u);
        const double phi_ref = loops.bank_ref.at(t);
        if (t > 30.0 && t < 40.0) {
          const double stick =
              steady_state_stick_lon(2.0, 0.0, deg_to_rad(60.0), x.airframe.tas_mps);
          result.predicted_droop_ft = m_to_ft(stick / (altitude_bank_compensation(phi_ref) *
                                                       flight.gains.altitude.proportional_per_m));
        }
      });
  int steady_n = 0;
  for (const Sample& x : s) {
    result.worst_ft = std::max(result.worst_ft, std::abs(x.altitude_ft - m_to_ft(h0)));
    if (x.t_s > 30.0 && x.t_s < 40.0) {
      result.steady_droop_ft += m_to_ft(h0) - x.altitude_ft;
      ++steady_n;
    }
  }
  result.steady_droop_ft /= steady_n;
  return result;
}

}  // namespace

TEST_CASE("closed loop: altitude hold in a 60 deg level turn, the report's PD design",
          "[control][closed_loop][altitude]") {
  // The altitude controller has no integrator and no stick feed-forward
  // ("manipulates the longitudinal stick position as a function of the
  // departure of the aircraft altitude from the trimmed altitude", §4.5),
  // so the extra stick a 2 g turn needs (eq. 20) can only come from an
  // altitude error: e = δlon(eq. 20) / (2 Khp) in steady state, about 16 m
  // (52 ft). The same relation gives 62 ft at 3 g, the report's own "of
  // order 60 ft" (Fig. 23). The test asserts the design's droop and bounds
  // the transient over it.
  for (const TestCondition& c : {kConditions[0], kConditions[2], kConditions[3]}) {
    const TurnHoldResult r = fly_60_deg_turn(c, false);
    std::cout << "[closed loop] " << c.name << " 60 deg level turn (report's PD): steady droop "
              << r.steady_droop_ft << " ft (PD prediction " << r.predicted_droop_ft
              << " ft), worst " << r.worst_ft << " ft\n";
    CHECK(r.steady_droop_ft == Approx(r.predicted_droop_ft).epsilon(0.1));
    // The transient over the droop: the report's own Fig. 23 turn has the
    // same PD relation (61.9 ft of droop at 3 g, "throttle chatter" test)
    // and a worst altitude error "of the order of 60 ft", read as at most
    // 80 ft (issue 14); its worst-to-droop ratio bounds ours.
    constexpr double kReportWorstOverDroop = 80.0 / 61.86;
    CHECK(r.worst_ft < kReportWorstOverDroop * r.predicted_droop_ft);
  }
}

TEST_CASE("closed loop: altitude hold in a 60 deg level turn within 50 ft, turn feed-forward",
          "[control][closed_loop][altitude]") {
  // With eq. 20's turn stick fed forward the altitude error no longer has to
  // supply it: the hold meets the 50 ft, and the steady droop all
  // but vanishes (what is left is eq. 20's approximation of the pitch loop).
  for (const TestCondition& c : {kConditions[0], kConditions[2], kConditions[3]}) {
    const TurnHoldResult r = fly_60_deg_turn(c, true);
    std::cout << "[closed loop] " << c.name << " 60 deg level turn (turn feed-forward): steady "
              << r.steady_droop_ft << " ft, worst " << r.worst_ft << " ft\n";
    CHECK(r.worst_ft < 50.0);
    CHECK(std::abs(r.steady_droop_ft) < 0.25 * r.predicted_droop_ft);
  }
}

namespace {

// As the report's dive and climb (§4.8) at constant speed: the velocity
// controller holds the trim airspeed, which a climb at fixed throttle
// would bleed away. Returns the step's metrics.
StepMetrics climb_angle_step_and_ramp(const TestCondition& c, double seconds,
                                      const ControllerGainOverrides& overrides = {}) {
  const Flight flight = trimmed_flight(c);
  const ControllerGains gains = apply_gain_overrides(flight.gains, overrides);
  const double v0 = flight.trimmed.state.airframe.tas_mps;
  const auto climb_to = [&](const std::function<double(double)>& reference_deg) {
    ClimbAngleController climb(gains.climb_angle);
    VelocityController velocity(gains.velocity, flight.trimmed.inputs.throttle_lever);
    return fly(flight, seconds,
               [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
                 u.stick_lon = climb.step({deg_to_rad(reference_deg(t)), x.airframe.gammaw_rad,
                                           d.rates.airframe.gammaw_rad},
                                          kDt_s);
                 u.throttle_lever = velocity.step(
                     {v0, x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
               });
  };
  const auto step = climb_to([](double t) { return t < 1.0 ? 0.0 : 1.0; });
  const StepMetrics m = step_metrics(step, gamma_of, 1.0, 0.0, 1.0);
  report(std::string(c.name) + " climb angle +1 deg step", m);
  check_settled(m, 1.0);

  const auto ramp_ref = [](double t) { return 0.5 * std::clamp(t - 1.0, 0.0, 4.0); };
  const auto ramp = climb_to(ramp_ref);
  const double ramp_error = max_tracking_error(ramp, gamma_of, ramp_ref, 3.0, 5.0);
  const StepMetrics after = step_metrics(ramp, gamma_of, 5.0, 0.0, 2.0);
  std::cout << "[closed loop] " << c.name << " climb angle 0.5 deg/s ramp: max error " << ramp_error
            << " deg; after it: overshoot " << after.overshoot_pct << " %, settling "
            << after.settling_s << " s\n";
  check_settled(after, 2.0);
  return m;
}

}  // namespace

TEST_CASE("closed loop: climb angle step and ramp", "[control][closed_loop][climb]") {
  for (std::size_t i = 0; i + 1 < kConditions.size(); ++i) {
    CHECK(climb_angle_step_and_ramp(kConditions[i], 60.0).settling_s < 30.0);
  }
}

// At full sweep the Table 6 climb-angle gains ("otherwise" branch, with no
// sweep term) leave a slow, lightly damped mode: after the fast 117 %
// overshoot γ sags to about half the step at 10 s and comes back over some
// 40 s. The mode is there with the throttle held too (not the airspeed
// loop). It decays: the loop is stable but slow, which the test asserts
// over a run long enough to see the decay. The report's remedy for a
// condition its schedule serves badly is the gain override after trim
// (§6.4): more γ̇ feedback (Kγd 0.06) settles the same step in seconds.
TEST_CASE("closed loop: climb angle at full sweep", "[control][closed_loop][climb]") {
  const StepMetrics table6 = climb_angle_step_and_ramp(kConditions.back(), 120.0);
  CHECK(table6.settling_s > 30.0);  // the limitation: the slow mode
  CHECK(table6.settling_s < 90.0);
  ControllerGainOverrides more_damping;
  more_damping.climb_angle.climb_rate_per_degps = 0.06;
  const StepMetrics overridden = climb_angle_step_and_ramp(kConditions.back(), 60.0, more_damping);
  CHECK(overridden.settling_s < 15.0);
}

namespace {

// Fig. 9's law with only the report's integrator limits (the integral term
// alone within the physical travel) and no conditional integration: what
// ClimbAngleController adds against a narrower eq. 25 band.
struct ClampOnlyClimbAngleLaw {
  ClimbAngleGains gains;
  LimitedIntegrator integrator{integrator_limits_for_output(
      gains.integral_per_deg_s, kStickLonFullAft, kStickLonFullForward)};
  SecondOrderLowPass filter{kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping};
  double step(double error_deg, double gamma_dot_degps, double dt_s, const StickLonBounds& b) {
    const double integral = integrator.update(error_deg, dt_s);
    return limit_stick_lon(
        filter.step(gains.proportional_per_deg * error_deg + gains.integral_per_deg_s * integral +
                        gains.climb_rate_per_degps * gamma_dot_degps,
                    dt_s),
        b);
  }
};

}  // namespace

TEST_CASE("closed loop: climb angle anti-windup against the eq. 25 stick bound",
          "[control][closed_loop][climb][windup]") {
  // A 10° climb-angle step while eq. 25 bounds the stick at 1.5 g: the
  // aircraft cannot follow it, the stick sits on the bound for seconds, and
  // the small Kγi would integrate the large error all that time. With the
  // integrator held while the stick is on the bound, the approach to 10° is
  // that of an unsaturated loop: its overshoot is compared with the 1° step
  // (in per cent of the step), as for the bank controller's saturated steps.
  constexpr double kTarget_deg = 10.0;
  for (const TestCondition& c : {kConditions[0], kConditions[2]}) {
    const Flight flight = trimmed_flight(c);
    const double v0 = flight.trimmed.state.airframe.tas_mps;
    const auto bounds_at = [](const AircraftState& x) {
      return normal_accel_stick_bounds(0.0, 1.5, x.airframe.gammaw_rad, 0.0, x.airframe.tas_mps);
    };
    const auto fly_climb =
        [&](const std::function<double(double, const AircraftState&, const AircraftDerivative&)>&
                stick,
            double target_deg, double& on_bound_s) {
          VelocityController velocity(flight.gains.velocity, flight.trimmed.inputs.throttle_lever);
          return fly(
              flight, 40.0,
              [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
                u.stick_lon = stick(t < 1.0 ? 0.0 : target_deg, x, d);
                on_bound_s += u.stick_lon == bounds_at(x).lower ? kDt_s : 0.0;
                u.throttle_lever = velocity.step(
                    {v0, x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
              });
        };
    ClimbAngleController climb(flight.gains.climb_angle);
    double on_bound_s = 0.0, unused_s = 0.0, clamp_only_on_bound_s = 0.0;
    const auto held = fly_climb(
        [&](double ref_deg, const AircraftState& x, const AircraftDerivative& d) {
          return climb.step(
              {deg_to_rad(ref_deg), x.airframe.gammaw_rad, d.rates.airframe.gammaw_rad}, kDt_s,
              bounds_at(x));
        },
        kTarget_deg, on_bound_s);
    ClampOnlyClimbAngleLaw clamp_only{flight.gains.climb_angle};
    const auto wound = fly_climb(
        [&](double ref_deg, const AircraftState& x, const AircraftDerivative& d) {
          return clamp_only.step(ref_deg - rad_to_deg(x.airframe.gammaw_rad),
                                 rad_to_deg(d.rates.airframe.gammaw_rad), kDt_s, bounds_at(x));
        },
        kTarget_deg, clamp_only_on_bound_s);
    ClimbAngleController small_step(flight.gains.climb_angle);
    const auto unsaturated = fly_climb(
        [&](double ref_deg, const AircraftState& x, const AircraftDerivative& d) {
          return small_step.step(
              {deg_to_rad(ref_deg), x.airframe.gammaw_rad, d.rates.airframe.gammaw_rad}, kDt_s,
              bounds_at(x));
        },
        1.0, unused_s);
    const StepMetrics m_held = step_metrics(held, gamma_of, 1.0, 0.0, kTarget_deg);
    const StepMetrics m_wound = step_metrics(wound, gamma_of, 1.0, 0.0, kTarget_deg);
    const StepMetrics m_small = step_metrics(unsaturated, gamma_of, 1.0, 0.0, 1.0);
    std::cout << "[closed loop] " << c.name << " climb angle wind-up: 10 deg step, stick on the "
              << "1.5 g bound " << on_bound_s << " s; overshoot " << m_held.overshoot_pct
              << " % (conditional integration), " << m_wound.overshoot_pct
              << " % (report's integrator limits only, on the bound " << clamp_only_on_bound_s
              << " s), " << m_small.overshoot_pct << " % (1 deg step, unsaturated); settling "
              << m_held.settling_s << " s\n";
    CHECK(on_bound_s > 3.0);
    CHECK(m_held.overshoot_pct <= m_small.overshoot_pct + 5.0);
    CHECK(m_wound.overshoot_pct > m_held.overshoot_pct + 20.0);
    check_settled(m_held, kTarget_deg);
  }
}

namespace {

// A bank step at 1 s from trim. The altitude controller keeps the aircraft
// level, within the eq. 67 limit of 2 g, which keeps it clear of the stall
// during the roll.
StepMetrics bank_step_metrics(const Flight& flight, const BankGains& gains, double target_deg) {
  const double h0 = flight.trimmed.state.airframe.altitude_m;
  BankController bank(gains);
  AltitudeController altitude(flight.gains.altitude);
  const auto s =
      fly(flight, 25.0,
          [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
            const double ref = deg_to_rad(t < 1.0 ? 0.0 : target_deg);
            u.stick_lat =
                bank.step({ref, x.airframe.phi_rad, d.rates.airframe.phi_rad, std::nullopt}, kDt_s);
            u.stick_lon = altitude.step(
                {h0, x.airframe.altitude_m, d.rates.airframe.altitude_m, x.airframe.gammaw_rad, ref,
                 0.0, x.airframe.tas_mps},
                kDt_s,
                normal_accel_upper_limit_bounds(2.0, x.airframe.gammaw_rad, x.airframe.phi_rad,
                                                x.airframe.tas_mps));
          });
  return step_metrics(s, bank_of, 1.0, 0.0, target_deg);
}

}  // namespace

TEST_CASE("closed loop: bank step, ramp and saturation", "[control][closed_loop][bank]") {
  for (const TestCondition& c : kConditions) {
    const Flight flight = trimmed_flight(c);
    const auto bank_step = [&](double target_deg) {
      return bank_step_metrics(flight, flight.gains.bank, target_deg);
    };
    const StepMetrics small = bank_step(30.0);
    report(std::string(c.name) + " bank +30 deg step", small);
    check_settled(small, 30.0);
    if (c.altitude_ft > 25000.0) {
      continue;  // 45° level needs 1.41 g, close to this point's stall: not a bank test
    }
    // 45° in one step saturates the lateral stick (Kφp * 45 = -1.125):
    // the anti-windup keeps the overshoot that of the small step.
    const StepMetrics large = bank_step(45.0);
    report(std::string(c.name) + " bank +45 deg step (stick saturated)", large);
    check_settled(large, 45.0);
    CHECK(large.overshoot_pct <= small.overshoot_pct + 5.0);
  }
}

namespace {

double peak_to_peak(const std::vector<Sample>& samples, Field field, double from, double to) {
  double lo = 1e300, hi = -1e300;
  for (const Sample& s : samples) {
    if (s.t_s >= from && s.t_s < to) {
      lo = std::min(lo, field(s));
      hi = std::max(hi, field(s));
    }
  }
  return hi - lo;
}

double lever_of(const Sample& s) { return s.lever; }

// Afterburner zone changes of the lever (crossings of the gaps (5,6),
// (7,8), ... counted once per crossing).
int gap_crossings(const std::vector<Sample>& samples, double from, double to) {
  const auto zone = [](double lever) {
    int z = 0;
    for (const double edge : kAfterburnerGapLowerEdges) {
      z += lever > edge + 0.5 ? 1 : 0;
    }
    return z;
  };
  int crossings = 0;
  std::optional<int> last;
  for (const Sample& s : samples) {
    if (s.t_s < from || s.t_s >= to) continue;
    const int z = zone(s.lever);
    crossings += last && z != *last ? 1 : 0;
    last = z;
  }
  return crossings;
}

// The speed loop as a linear system (docs/fidelity.md, reading 3). With the
// altitude held, ΔV̇ = k x − a ΔV, τe ẋ = δT − x (C46) and Fig. 11's
// δT = KVp e + KVi ∫e + KVd ė, e = V_ref − V. k is the model's ∂V̇/∂x51 at
// trim (the thrust slope over the mass), a its −∂V̇/∂V at fixed α (the drag
// slope at fixed CL, an upper bound on the drag's damping at fixed lift).
// The characteristic polynomial τe s³ + (1 + aτe + kKVd) s² + (a + kKVp) s
// + kKVi has its damping set by KVp/KVi against τe, not by k: Table 6's
// 2.5 s against the 2 s lag gives ζ ≈ 0.07 for any thrust slope.
struct LinearSpeedLoop {
  double k_mps2_per_lever = 0.0;
  double a_per_s = 0.0;
};

LinearSpeedLoop linear_speed_loop(const Flight& flight) {
  AircraftScratch scratch;
  AircraftDerivative d;
  const auto tas_dot = [&](const AircraftState& x) {
    evaluate(flight.model, x, flight.trimmed.inputs, scratch, d);
    return d.outputs.airframe.tas_dot_mps2;
  };
  constexpr double kLever = 0.05;
  constexpr double kSpeed_mps = 0.5;
  AircraftState lever_up = flight.trimmed.state;
  AircraftState lever_down = flight.trimmed.state;
  lever_up.fcs.x51 += kLever;
  lever_down.fcs.x51 -= kLever;
  AircraftState faster = flight.trimmed.state;
  AircraftState slower = flight.trimmed.state;
  faster.airframe.tas_mps += kSpeed_mps;
  slower.airframe.tas_mps -= kSpeed_mps;
  return {(tas_dot(lever_up) - tas_dot(lever_down)) / (2.0 * kLever),
          -(tas_dot(faster) - tas_dot(slower)) / (2.0 * kSpeed_mps)};
}

// The same +2 m/s step through the linear loop (no throttle profile, no
// altitude coupling), at the flight loop's step.
std::vector<Sample> linear_speed_step(const LinearSpeedLoop& plant, const VelocityGains& g,
                                      double v0, double lever0, double step_mps, double seconds) {
  double dv = 0.0, x = 0.0, integral = 0.0, dv_dot = 0.0;
  std::vector<Sample> samples;
  const int steps = static_cast<int>(std::lround(seconds / kDt_s));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kDt_s;
    const double error = (t < 1.0 ? 0.0 : step_mps) - dv;
    integral += error * kDt_s;
    const double lever = g.proportional_per_mps * error + g.integral_per_m * integral -
                         g.derivative_per_mps2 * dv_dot;
    Sample s;
    s.t_s = t;
    s.tas_mps = v0 + dv;
    s.lever = lever0 + lever;
    samples.push_back(s);
    dv_dot = plant.k_mps2_per_lever * x - plant.a_per_s * dv;
    x += (lever - x) / kEngineTimeConstant_s * kDt_s;
    dv += dv_dot * kDt_s;
  }
  return samples;
}

}  // namespace

TEST_CASE("closed loop: airspeed step and ramp", "[control][closed_loop][velocity]") {
  // With altitude held, as in the report's acceleration/deceleration (§4.2).
  // Table 6's velocity gains give a lightly damped loop with this engine
  // model (2 s lag, C46): the response is shown to decay, not to be quick.
  for (const TestCondition& c : kConditions) {
    const Flight flight = trimmed_flight(c);
    const double h0 = flight.trimmed.state.airframe.altitude_m;
    const double v0 = flight.trimmed.state.airframe.tas_mps;
    const auto fly_speed = [&](const std::function<double(double)>& reference) {
      AltitudeController altitude(flight.gains.altitude);
      VelocityController velocity(flight.gains.velocity, flight.trimmed.inputs.throttle_lever);
      return fly(
          flight, 240.0,
          [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
            u.stick_lon = altitude.step({h0, x.airframe.altitude_m, d.rates.airframe.altitude_m,
                                         x.airframe.gammaw_rad, 0.0, 0.0, x.airframe.tas_mps},
                                        kDt_s);
            u.throttle_lever = velocity.step(
                {reference(t), x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, std::nullopt},
                kDt_s);
          });
    };
    const auto step = fly_speed([v0](double t) { return v0 + (t < 1.0 ? 0.0 : 2.0); });
    const StepMetrics m = step_metrics(step, tas_of, 1.0, v0, v0 + 2.0);
    const double early = peak_to_peak(step, tas_of, 40.0, 80.0);
    const double late = peak_to_peak(step, tas_of, 200.0, 240.0);
    report(std::string(c.name) + " airspeed +2 m/s step", m);
    std::cout << "[closed loop]   p-p 40-80 s " << early << " m/s, 200-240 s " << late
              << " m/s; lever " << peak_to_peak(step, lever_of, 200.0, 240.0)
              << " p-p late, afterburner gap crossings " << gap_crossings(step, 1.0, 240.0) << "\n";
    const LinearSpeedLoop plant = linear_speed_loop(flight);
    const auto linear = linear_speed_step(plant, flight.gains.velocity, v0,
                                          flight.trimmed.inputs.throttle_lever, 2.0, 240.0);
    const StepMetrics lm = step_metrics(linear, tas_of, 1.0, v0, v0 + 2.0);
    std::cout << "[closed loop]   linear loop (k " << plant.k_mps2_per_lever
              << " m/s2 per lever, a " << plant.a_per_s << " /s): overshoot " << lm.overshoot_pct
              << " %, 2% settling " << lm.settling_s << " s, p-p 200-240 s "
              << peak_to_peak(linear, tas_of, 200.0, 240.0) << " m/s\n";
    CHECK(late < 0.5 * early);  // decaying, not sustained
    // The flown loop is the linear one plus the throttle profile (gaps, rate
    // limit) and the altitude loop's coupling, so the linear loop predicts
    // it: overshoot within 10 points (measured at c5875b5: 0.4 to 3.1), 2 %
    // settling no later than 1.5 times the linear loop's (measured 0.82 to
    // 1.15 times), and at the end within 2 % of the step plus twice the
    // linear loop's remaining oscillation. This is the check that the
    // lightly damped speed loop (83-89 % overshoot, 100-240 s settling) is
    // Table 6's PI through the 2 s engine lag and not the plant.
    CHECK(std::abs(m.overshoot_pct - lm.overshoot_pct) < 10.0);
    CHECK(m.settling_s < 1.5 * lm.settling_s);
    CHECK(std::abs(m.final_error) < 0.02 * 2.0 + 2.0 * peak_to_peak(linear, tas_of, 200.0, 240.0));

    // 0.5 m/s² for 10 s, then held.
    const auto ramp_ref = [v0](double t) { return v0 + 0.5 * std::clamp(t - 1.0, 0.0, 10.0); };
    const auto ramp = fly_speed(ramp_ref);
    std::cout << "[closed loop] " << c.name << " airspeed 0.5 m/s2 ramp: max error in the ramp "
              << max_tracking_error(ramp, tas_of, ramp_ref, 5.0, 11.0)
              << " m/s, overshoot after it "
              << step_metrics(ramp, tas_of, 11.0, v0, v0 + 5.0).overshoot_pct << " %\n";
  }
}

namespace {

// Fig. 11's PID with a bare integrator (no limits, no conditional
// integration), through the same throttle profile.
struct BareVelocityLaw {
  VelocityGains gains;
  ThrottleProfile profile;
  double integral_m;
  double step(double error_mps, double error_rate_mps2, double dt_s) {
    integral_m += error_mps * dt_s;
    return profile.step(gains.proportional_per_mps * error_mps + gains.integral_per_m * integral_m +
                            gains.derivative_per_mps2 * error_rate_mps2,
                        dt_s);
  }
};

}  // namespace

TEST_CASE("closed loop: airspeed anti-windup against the throttle upper limit",
          "[control][closed_loop][velocity][windup]") {
  // With the lever limited to military power (5), a demand 30 m/s above
  // trim for 20 s is beyond the aircraft: the lever sits on the limit and
  // the speed error stays large. When the demand returns to the trim speed
  // the speed must come back without the wind-up undershoot. The limit
  // implied is that of the loop itself: the undershoot is compared with an
  // unsaturated return of the same size (a step down from the speed
  // reached, flown without the limit ever being met).
  constexpr double kMilitary = 5.0;
  constexpr double kExcess_mps = 30.0;
  constexpr double kReturn_s = 21.0;
  const Flight flight = trimmed_flight(kAppendixE);
  const double h0 = flight.trimmed.state.airframe.altitude_m;
  const double v0 = flight.trimmed.state.airframe.tas_mps;
  const double lever0 = flight.trimmed.inputs.throttle_lever;
  const auto fly_speed = [&](const std::function<double(double, const AircraftState&,
                                                        const AircraftDerivative&)>& lever) {
    AltitudeController altitude(flight.gains.altitude);
    return fly(flight, 120.0,
               [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
                 u.stick_lon =
                     altitude.step({h0, x.airframe.altitude_m, d.rates.airframe.altitude_m,
                                    x.airframe.gammaw_rad, 0.0, 0.0, x.airframe.tas_mps},
                                   kDt_s);
                 u.throttle_lever = lever(t, x, d);
               });
  };
  const auto demand = [&](double t) { return t >= 1.0 && t < kReturn_s ? v0 + kExcess_mps : v0; };
  VelocityController velocity(flight.gains.velocity, lever0, kMilitary);
  double on_limit_s = 0.0, worst_integral_term = 0.0;
  const auto limited =
      fly_speed([&](double t, const AircraftState& x, const AircraftDerivative& d) {
        const double lever = velocity.step(
            {demand(t), x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
        on_limit_s += lever == kMilitary ? kDt_s : 0.0;
        worst_integral_term = std::max(
            worst_integral_term, flight.gains.velocity.integral_per_m * velocity.integrator_m());
        return lever;
      });
  BareVelocityLaw bare{flight.gains.velocity, ThrottleProfile(lever0, kMilitary),
                       lever0 / flight.gains.velocity.integral_per_m};
  const auto wound = fly_speed([&](double t, const AircraftState& x, const AircraftDerivative& d) {
    return bare.step(demand(t) - x.airframe.tas_mps, -d.outputs.airframe.tas_dot_mps2, kDt_s);
  });
  const auto at_return = [](const std::vector<Sample>& s) {
    return s[static_cast<std::size_t>(kReturn_s * 60)].tas_mps;
  };
  const double reached = at_return(limited);
  // The unsaturated return: the controller (no upper limit) holds the speed
  // reached, then steps back to trim at the same instant.
  VelocityController fresh(flight.gains.velocity, lever0);
  const auto unsaturated =
      fly_speed([&](double t, const AircraftState& x, const AircraftDerivative& d) {
        const double ref = t >= 1.0 && t < kReturn_s ? std::min(reached, v0 + (t - 1.0)) : v0;
        return fresh.step({ref, x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
      });
  const StepMetrics m_limited = step_metrics(limited, tas_of, kReturn_s, reached, v0);
  const StepMetrics m_wound = step_metrics(wound, tas_of, kReturn_s, at_return(wound), v0);
  const StepMetrics m_unsaturated =
      step_metrics(unsaturated, tas_of, kReturn_s, at_return(unsaturated), v0);
  std::cout << "[closed loop] airspeed wind-up: lever on the military limit " << on_limit_s
            << " s, speed reached +" << reached - v0 << " m/s; undershoot after the return "
            << m_limited.overshoot_pct << " % (integrator limits + conditional integration), "
            << m_wound.overshoot_pct << " % (bare integrator, from +" << at_return(wound) - v0
            << " m/s), " << m_unsaturated.overshoot_pct
            << " % (same return, never on the limit, from +" << at_return(unsaturated) - v0
            << " m/s); worst KVi I " << worst_integral_term << "\n";
  CHECK(on_limit_s > 15.0);
  CHECK(worst_integral_term <= kMilitary + 1e-9);
  CHECK(m_limited.overshoot_pct <= m_unsaturated.overshoot_pct + 10.0);
  CHECK(m_wound.overshoot_pct > m_limited.overshoot_pct + 20.0);
}

namespace {

struct AppendixETurn {
  std::vector<Sample> samples;
  double end_heading_deg = 0.0;
  // ∫ (g/V) tan φ_ref dt at the flown V: the heading of an aircraft that
  // flies eq. 29's bank reference exactly, level (docs/manoeuvres.md).
  double reference_heading_deg = 0.0;
  double peak_bank_deg = 0.0;
};

// Appendix E manoeuvre 1: right turn at 3 g (φ_ss = 70.53°), banked for
// 18 s from 2 s, flown for 30 s with the altitude, bank and airspeed
// controllers.
AppendixETurn fly_appendix_e_turn(const Flight& flight, const BankGains& bank_gains) {
  LevelTurnLoops loops(flight, {std::acos(1.0 / 3.0), 2.0, 20.0}, flight.gains.altitude,
                       bank_gains);
  AppendixETurn turn;
  turn.samples =
      fly(flight, 1799.0 / 60.0,
          [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
            loops.step(t, x, d, u);
            turn.end_heading_deg = rad_to_deg(x.airframe.psi_rad);
          });
  for (std::size_t k = 0; k + 1 < turn.samples.size(); ++k) {
    const Sample& x = turn.samples[k];
    turn.reference_heading_deg +=
        rad_to_deg(kGravity_mps2 / x.tas_mps * std::tan(loops.bank_ref.at(x.t_s))) * kDt_s;
    turn.peak_bank_deg = std::max(turn.peak_bank_deg, x.bank_deg);
  }
  return turn;
}

}  // namespace

TEST_CASE("closed loop: the Appendix E 3 g turn, throttle chatter",
          "[control][closed_loop][velocity][chatter]") {
  // The turn's drag needs afterburner, so the lever meets the gaps between
  // zones: the chatter of §3.2.5, allowed but bounded.
  const Flight flight = trimmed_flight(kAppendixE);
  const double h0 = flight.trimmed.state.airframe.altitude_m;
  const double v0 = flight.trimmed.state.airframe.tas_mps;
  const AppendixETurn turn = fly_appendix_e_turn(flight, flight.gains.bank);
  const std::vector<Sample>& s = turn.samples;
  const double heading_deg = turn.end_heading_deg;
  double worst_speed_error = 0.0, worst_altitude_error = 0.0, max_lever = 0.0;
  for (const Sample& x : s) {
    worst_speed_error = std::max(worst_speed_error, std::abs(x.tas_mps - v0));
    worst_altitude_error = std::max(worst_altitude_error, std::abs(x.altitude_ft - m_to_ft(h0)));
    max_lever = std::max(max_lever, x.lever);
  }
  const int crossings = gap_crossings(s, 0.0, 30.0);
  std::cout << "[closed loop] Appendix E 3 g turn: end heading " << heading_deg
            << " deg (report 105.0), end altitude " << s.back().altitude_ft
            << " ft (report 395.8), end TAS " << s.back().tas_mps
            << " m/s (report 237.746), end lever " << s.back().lever
            << " (report 3.068); worst TAS error " << worst_speed_error
            << " m/s, worst altitude error " << worst_altitude_error << " ft, max lever "
            << max_lever << ", afterburner gap crossings " << crossings << "\n";
  CHECK(max_lever > 6.0);  // the turn did reach the afterburner zones
  CHECK(worst_speed_error < 0.05 * v0);
  CHECK(crossings < 30);  // chatter bounded: fewer than one zone change a second
  // The PD droop of a 3 g turn, eq. 20 / (3 Khp) = 62 ft, is the steady
  // part of the altitude error; the report puts the worst of this turn's
  // altitude error (Fig. 23, the same flight) at "of the order of 60 ft",
  // which issue 14 reads as at most 80 ft.
  const double droop_ft = m_to_ft(steady_state_stick_lon(3.0, 0.0, std::acos(1.0 / 3.0), v0) /
                                  (3.0 * flight.gains.altitude.proportional_per_m));
  std::cout << "[closed loop]   PD droop of the 3 g turn " << droop_ft << " ft\n";
  CHECK(worst_altitude_error > 0.8 * droop_ft);  // the droop is there: no hidden integrator
  CHECK(worst_altitude_error < 80.0);
}

TEST_CASE("closed loop: bank integrator held outside the band, Appendix E roll-in",
          "[control][closed_loop][bank][roll_in]") {
  // The report's PID (Fig. 10) integrates the roll-in lag of eq. 29's
  // smooth reference with the stick far from its limit, and holds the
  // aircraft above φ_ss for seconds: the Appendix E heading excess
  // (docs/manoeuvres.md). With the band rule the integrator stays at its
  // start value until |e| ≤ 2°, so the roll-in is the PD's and the turn
  // gains the heading of the reference itself.
  const Flight flight = trimmed_flight(kAppendixE);
  const double bank_ss_deg = rad_to_deg(std::acos(1.0 / 3.0));
  BankGains banded = flight.gains.bank;
  banded.integrate_near_reference_only = true;
  BankGains pd_only = flight.gains.bank;
  pd_only.integral_per_deg_s = 0.0;
  const AppendixETurn report_pid = fly_appendix_e_turn(flight, flight.gains.bank);
  const AppendixETurn band = fly_appendix_e_turn(flight, banded);
  const AppendixETurn pd = fly_appendix_e_turn(flight, pd_only);
  for (const auto& [name, turn] : {std::pair{"report's PID", &report_pid},
                                   std::pair{"band rule", &band}, std::pair{"Kphi_i = 0", &pd}}) {
    std::cout << "[closed loop] Appendix E roll-in to " << bank_ss_deg << " deg, " << name
              << ": peak bank " << turn->peak_bank_deg << " deg (overshoot "
              << turn->peak_bank_deg - bank_ss_deg << " deg), end heading " << turn->end_heading_deg
              << " deg, reference's " << turn->reference_heading_deg << " deg\n";
  }
  CHECK(report_pid.peak_bank_deg - bank_ss_deg > 3.0);
  CHECK(report_pid.end_heading_deg - report_pid.reference_heading_deg > 5.0);
  CHECK(band.peak_bank_deg - bank_ss_deg < 0.25 * (report_pid.peak_bank_deg - bank_ss_deg));
  CHECK(pd.peak_bank_deg <= band.peak_bank_deg);
  CHECK(band.end_heading_deg == Approx(band.reference_heading_deg).margin(1.5));
}

TEST_CASE("closed loop: bank 60 deg step with the integrator band",
          "[control][closed_loop][bank][roll_in]") {
  // A 60° step saturates the stick at first (Kφp·60 = −1.5); the band rule
  // holds the integrator for the rest of the rise too, so the overshoot is
  // no larger than the report's PID's and the step still settles. At
  // 10 000 ft, where 60° level (2 g) is within reach and there is height to
  // sink while the altitude loop catches up.
  for (const TestCondition& c : kThreeGConditions) {
    const Flight flight = trimmed_flight(c);
    BankGains banded = flight.gains.bank;
    banded.integrate_near_reference_only = true;
    const StepMetrics report_pid = bank_step_metrics(flight, flight.gains.bank, 60.0);
    const StepMetrics band = bank_step_metrics(flight, banded, 60.0);
    report(std::string(c.name) + " bank +60 deg step, report's PID", report_pid);
    report(std::string(c.name) + " bank +60 deg step, band rule", band);
    check_settled(band, 60.0);
    CHECK(band.overshoot_pct <= report_pid.overshoot_pct);
  }
}

TEST_CASE("closed loop: eq. 20 flies a 3 g turn", "[control][closed_loop][normal_accel]") {
  // Stick from eq. 20 with the instantaneous γ, φ and V, for the coordinated
  // load factor of the bank reference (a_n = 1 / cos φ_ref); bank and speed
  // closed loop. No altitude loop: the prediction alone sets a_n.
  for (const TestCondition& c : kThreeGConditions) {
    const Flight flight = trimmed_flight(c);
    const double v0 = flight.trimmed.state.airframe.tas_mps;
    const TurnBankReference bank_ref{std::acos(1.0 / 3.0), 1.0, 1000.0};
    BankController bank(flight.gains.bank);
    VelocityController velocity(flight.gains.velocity, flight.trimmed.inputs.throttle_lever);
    const auto s = fly(
        flight, 25.0,
        [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
          const double phi_ref = bank_ref.at(t);
          u.stick_lat = bank.step(
              {phi_ref, x.airframe.phi_rad, d.rates.airframe.phi_rad, bank_ref.rate(t)}, kDt_s);
          u.stick_lon =
              limit_stick_lon(steady_state_stick_lon(1.0 / std::cos(phi_ref), x.airframe.gammaw_rad,
                                                     x.airframe.phi_rad, x.airframe.tas_mps));
          u.throttle_lever =
              velocity.step({v0, x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
        });
    double worst = 0.0, mean = 0.0;
    int n = 0;
    for (const Sample& x : s) {
      if (x.t_s >= 15.0) {
        worst = std::max(worst, std::abs(x.normal_accel_g - 3.0));
        mean += x.normal_accel_g;
        ++n;
      }
    }
    mean /= n;
    std::cout << "[closed loop] " << c.name << " eq. 20 3 g turn: a_n from 15 s: mean " << mean
              << " g, worst error " << worst << " g\n";
    CHECK(worst < 0.2);
  }
}

TEST_CASE("closed loop: eq. 21 alpha reference for a 3 g turn",
          "[control][closed_loop][normal_accel]") {
  for (const TestCondition& c : kThreeGConditions) {
    const Flight flight = trimmed_flight(c);
    const double v0 = flight.trimmed.state.airframe.tas_mps;
    const double alpha_trim = flight.trimmed.state.airframe.alpha_rad;
    const TurnBankReference bank_ref{std::acos(1.0 / 3.0), 1.0, 1000.0};
    AlphaController alpha(flight.gains.alpha);
    BankController bank(flight.gains.bank);
    VelocityController velocity(flight.gains.velocity, flight.trimmed.inputs.throttle_lever);
    double worst_alpha_error_deg = 0.0, mean_an = 0.0;
    int n = 0;
    fly(flight, 25.0,
        [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
          const double phi_ref = bank_ref.at(t);
          const double alpha_ref = alpha_reference_for_normal_accel(
              1.0 / std::cos(phi_ref), x.airframe.tas_mps, v0, alpha_trim);
          if (t >= 15.0) {
            worst_alpha_error_deg = std::max(
                worst_alpha_error_deg, std::abs(rad_to_deg(alpha_ref - x.airframe.alpha_rad)));
            mean_an += d.outputs.airframe.normal_accel_g;
            ++n;
          }
          u.stick_lat = bank.step(
              {phi_ref, x.airframe.phi_rad, d.rates.airframe.phi_rad, bank_ref.rate(t)}, kDt_s);
          u.stick_lon = alpha.step(
              {alpha_ref, x.airframe.alpha_rad, d.outputs.airframe.alpha_dot_radps}, kDt_s);
          u.throttle_lever =
              velocity.step({v0, x.airframe.tas_mps, d.outputs.airframe.tas_dot_mps2, 0.0}, kDt_s);
        });
    mean_an /= n;
    std::cout << "[closed loop] " << c.name
              << " eq. 21 3 g turn: worst alpha tracking error from 15 s " << worst_alpha_error_deg
              << " deg; a_n reached " << mean_an << " g (eq. 21 is an approximation)\n";
    CHECK(worst_alpha_error_deg < 0.2);
  }
}

// Evidence for docs/controllers.md, not a check (hidden; run with
// `test_control "[.envelope]"`): across the subsonic envelope, a 1° α step
// and a 20 ft altitude step with Table 6's altitude gains read per metre
// (as implemented) and per foot (by override).
TEST_CASE("closed loop: envelope scan", "[.envelope]") {
  ControllerGainOverrides per_foot;
  for (const double sweep : {16.0, 26.0, 45.0, 72.5}) {
    for (const double mach : {0.4, 0.6, 0.8, 0.9}) {
      for (const double altitude_ft : {400.0, 10000.0, 20000.0, 30000.0}) {
        AircraftConfig config;
        config.sweep_deg = sweep;
        const AircraftModel model(windtunnel_database(), config);
        TrimCondition condition;
        condition.altitude_ft = altitude_ft;
        condition.mach = mach;
        const TrimSummary trimmed = trim(model, condition);
        if (!trimmed.converged()) continue;
        const ControllerGains gains = schedule_controller_gains(
            sweep, trimmed.outputs.mach, altitude_ft, trimmed.outputs.dynamic_pressure_Pa);
        per_foot.altitude.proportional_per_m = m_to_ft(gains.altitude.proportional_per_m);
        per_foot.altitude.derivative_per_mps = m_to_ft(gains.altitude.derivative_per_mps);
        std::cout << "[envelope] L" << sweep << " M" << mach << " " << altitude_ft << " ft q "
                  << trimmed.outputs.dynamic_pressure_Pa;
        {
          const Flight flight{model, trimmed, gains};
          const double alpha0 = rad_to_deg(trimmed.state.airframe.alpha_rad);
          AlphaController alpha(gains.alpha);
          try {
            const auto s = fly(
                flight, 15.0,
                [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
                  u.stick_lon =
                      alpha.step({deg_to_rad(alpha0 + (t < 1.0 ? 0.0 : 1.0)), x.airframe.alpha_rad,
                                  d.outputs.airframe.alpha_dot_radps},
                                 kDt_s);
                });
            const StepMetrics m = step_metrics(s, alpha_of, 1.0, alpha0, alpha0 + 1.0);
            std::cout << " | alpha os " << m.overshoot_pct << " % p-p " << m.tail_peak_to_peak;
          } catch (const ComputationError&) {
            std::cout << " | alpha left the model's domain";
          }
        }
        for (const ControllerGains& g : {gains, apply_gain_overrides(gains, per_foot)}) {
          const Flight flight{model, trimmed, g};
          const double h0 = trimmed.state.airframe.altitude_m;
          AltitudeController altitude(g.altitude);
          try {
            const auto s = fly(
                flight, 40.0,
                [&](double t, const AircraftState& x, const AircraftDerivative& d, PilotInputs& u) {
                  u.stick_lon = altitude.step({h0 + ft_to_m(t < 1.0 ? 0.0 : 20.0),
                                               x.airframe.altitude_m, d.rates.airframe.altitude_m,
                                               x.airframe.gammaw_rad, 0.0, 0.0, x.airframe.tas_mps},
                                              kDt_s);
                });
            const StepMetrics m =
                step_metrics(s, altitude_of, 1.0, m_to_ft(h0), m_to_ft(h0) + 20.0);
            std::cout << " | h os " << m.overshoot_pct << " % ts " << m.settling_s << " s p-p "
                      << m.tail_peak_to_peak;
          } catch (const ComputationError&) {
            std::cout << " | h left the model's domain";
          }
        }
        std::cout << "\n";
      }
    }
  }
}

}  // namespace f111

// The generators flying the full model (flight-test database) from the trims
// of the report's Tables 8–17, in the loop of §6.3: evaluate at the current
// state with the last inputs, step the generator, one RK4 step of 1/60 s.
// Each run checks the bumpless start (first command = trim controls, first
// references = the aircraft's values) and that the aircraft moves the way
// the manoeuvre asks; the figures are printed for docs/manoeuvres.md.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "f111/common/units.h"
#include "f111/control/controller_gains.h"
#include "f111/control/normal_accel_control.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/specs.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

constexpr double kDt_s = 1.0 / 60.0;

struct Condition {
  double mass_kg;
  double sweep_deg;
  double mach;
  double altitude_ft;
};

struct Sample {
  double t_s = 0.0;
  double alpha_deg = 0.0;
  double tas_mps = 0.0;
  double altitude_ft = 0.0;
  double gamma_deg = 0.0;
  double bank_deg = 0.0;
  double heading_change_deg = 0.0;            // track, unwrapped, from the start
  double heading_deg = 0.0;                   // track, unwrapped, from the trim heading
  double body_minus_track_heading_deg = 0.0;  // ψ - ψw
  double normal_accel_g = 0.0;
  PilotInputs inputs;
  ManoeuvreReferences references;
};

struct Flight {
  PilotInputs start_inputs;  // the controls in force at the start
  Sample start;              // the aircraft at the start (t = 0, before the first command)
  std::vector<Sample> samples;
  Sample end;  // after the last step

  const Sample& at(double t_s) const {
    const auto k = static_cast<std::size_t>(std::lround(t_s / kDt_s));
    return samples.at(std::min(k, samples.size() - 1));
  }
  double max_of(double (*f)(const Sample&), double from_s = 0.0, double to_s = 1e9) const {
    double best = -1e300;
    for (const Sample& s : samples) {
      if (s.t_s >= from_s && s.t_s <= to_s) best = std::max(best, f(s));
    }
    return best;
  }
  double min_of(double (*f)(const Sample&), double from_s = 0.0, double to_s = 1e9) const {
    double best = 1e300;
    for (const Sample& s : samples) {
      if (s.t_s >= from_s && s.t_s <= to_s) best = std::min(best, f(s));
    }
    return best;
  }
};

Sample sample_of(double t_s, const AircraftState& x, const AircraftDerivative& d, double psi0,
                 double unwrapped_psi) {
  Sample s;
  s.t_s = t_s;
  s.alpha_deg = rad_to_deg(x.airframe.alpha_rad);
  s.tas_mps = x.airframe.tas_mps;
  s.altitude_ft = m_to_ft(x.airframe.altitude_m);
  s.gamma_deg = rad_to_deg(x.airframe.gammaw_rad);
  s.bank_deg = rad_to_deg(x.airframe.phi_rad);
  s.heading_change_deg = rad_to_deg(unwrapped_psi - psi0);
  s.heading_deg = rad_to_deg(unwrapped_psi);
  s.body_minus_track_heading_deg =
      rad_to_deg(std::remainder(x.airframe.psi_rad - x.airframe.psiw_rad, 2.0 * std::numbers::pi));
  s.normal_accel_g = d.outputs.airframe.normal_accel_g;
  return s;
}

void dump(const Flight& flight, const std::string& type) {
  const char* folder = std::getenv("F111_MANOEUVRE_DUMP");
  if (!folder) return;
  std::ofstream out(std::string(folder) + "/" + type + ".csv", std::ios::app);
  out << "t,alpha,tas,h,gamma,phi,dpsi,an,lon,lat,lever,href,phiref,psiref,aref,gref\n";
  for (const Sample& s : flight.samples) {
    out << s.t_s << ',' << s.alpha_deg << ',' << s.tas_mps << ',' << s.altitude_ft << ','
        << s.gamma_deg << ',' << s.bank_deg << ',' << s.heading_change_deg << ','
        << s.normal_accel_g << ',' << s.inputs.stick_lon << ',' << s.inputs.stick_lat << ','
        << s.inputs.throttle_lever << ',' << m_to_ft(s.references.altitude_m) << ','
        << rad_to_deg(s.references.phi_rad) << ',' << rad_to_deg(s.references.heading_rad) << ','
        << rad_to_deg(s.references.alpha_rad) << ',' << rad_to_deg(s.references.gamma_rad) << '\n';
  }
}

// Trims, then flies the manoeuvres in order, each started from the state
// and controls the previous one ended with and with gains rescheduled there
// (§3.3), as the run loop does. Set F111_MANOEUVRE_DUMP to a folder to get
// each flight as CSV.
std::vector<Flight> fly_sequence(const std::string& variant, const Condition& c,
                                 const std::vector<Manoeuvre*>& manoeuvres) {
  const AircraftModel model = test::make_model(variant, c.sweep_deg);
  const TrimSummary trim = test::trimmed(model, c.mass_kg, c.mach, c.altitude_ft);
  AircraftState state = trim.state;
  PilotInputs inputs = trim.inputs;
  AircraftScratch scratch;
  AircraftDerivative derivative;
  evaluate(model, state, inputs, scratch, derivative);
  double psi = state.airframe.psiw_rad;
  double last_psi = psi;
  std::vector<Flight> flights;
  for (Manoeuvre* manoeuvre : manoeuvres) {
    const ControllerGains gains = schedule_controller_gains(c.sweep_deg, derivative.outputs.mach,
                                                            m_to_ft(state.airframe.altitude_m),
                                                            derivative.outputs.dynamic_pressure_Pa);
    manoeuvre->start(ManoeuvreStart{model, state, derivative, inputs, gains, kDt_s});
    Flight flight;
    flight.start_inputs = inputs;
    const double psi0 = psi;
    flight.start = sample_of(0.0, state, derivative, psi0, psi);
    const long steps = std::lround(manoeuvre->duration_s() / kDt_s);
    for (long k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k) * kDt_s;
      const ManoeuvreCommand command =
          manoeuvre->step(ManoeuvreContext{model, state, derivative, t, kDt_s});
      Sample s = sample_of(t, state, derivative, psi0, psi);
      s.inputs = command.inputs;
      s.references = command.references;
      flight.samples.push_back(s);
      inputs = command.inputs;
      state = rk4_step(model, state, inputs, kDt_s, scratch);
      evaluate(model, state, inputs, scratch, derivative);
      psi += std::remainder(state.airframe.psiw_rad - last_psi, 2.0 * std::numbers::pi);
      last_psi = state.airframe.psiw_rad;
    }
    flight.end = sample_of(manoeuvre->duration_s(), state, derivative, psi0, psi);
    dump(flight, manoeuvre->type());
    flights.push_back(std::move(flight));
  }
  return flights;
}

Flight fly(const Condition& c, Manoeuvre& manoeuvre) {
  return fly_sequence("flighttest", c, {&manoeuvre}).front();
}

// The first command is the start's controls and the used references start
// at the aircraft's values. The altitude controller has no integrator to
// preload (§3.2.2): its first stick is its law's, which from a trim is the
// trim's neutral stick; after another manoeuvre it may differ slightly.
enum class StickLonStart { kExact, kAltitudeLaw };

void check_bumpless(const Flight& f, StickLonStart stick_lon = StickLonStart::kExact) {
  const Sample& first = f.samples.front();
  if (stick_lon == StickLonStart::kExact) {
    CHECK(first.inputs.stick_lon == Approx(f.start_inputs.stick_lon).margin(1e-9));
  } else {
    CHECK(std::abs(first.inputs.stick_lon - f.start_inputs.stick_lon) < 0.01);
  }
  CHECK(first.inputs.stick_lat == Approx(f.start_inputs.stick_lat).margin(1e-9));
  CHECK(first.inputs.pedal == Approx(f.start_inputs.pedal).margin(1e-12));
  CHECK(first.inputs.throttle_lever == Approx(f.start_inputs.throttle_lever).margin(1e-5));
  const ManoeuvreReferences& r = first.references;
  if (!std::isnan(r.altitude_m)) CHECK(m_to_ft(r.altitude_m) == Approx(f.start.altitude_ft));
  if (!std::isnan(r.tas_mps)) CHECK(r.tas_mps == Approx(f.start.tas_mps));
  if (!std::isnan(r.alpha_rad)) CHECK(rad_to_deg(r.alpha_rad) == Approx(f.start.alpha_deg));
  if (!std::isnan(r.gamma_rad))
    CHECK(rad_to_deg(r.gamma_rad) == Approx(f.start.gamma_deg).margin(1e-9));
  if (!std::isnan(r.phi_rad)) CHECK(rad_to_deg(r.phi_rad) == Approx(f.start.bank_deg).margin(1e-6));
}

double altitude(const Sample& s) { return s.altitude_ft; }
double tas(const Sample& s) { return s.tas_mps; }
double alpha(const Sample& s) { return s.alpha_deg; }
double accel(const Sample& s) { return s.normal_accel_g; }
double gamma(const Sample& s) { return s.gamma_deg; }
double bank(const Sample& s) { return s.bank_deg; }
double lever(const Sample& s) { return s.inputs.throttle_lever; }

TEST_CASE("flight: Table 8 throttle step holds altitude", "[manoeuvre][flight]") {
  ThrottleStepSpec spec{ThrottleChangeMode::kAbsolute, 1.282, 20.0, 5.0, 50.0};
  auto m = make_manoeuvre(spec);
  const Flight f = fly({30000, 55, 0.8, 2000}, *m);
  check_bumpless(f);
  const double lever0 = f.start_inputs.throttle_lever;
  CHECK(f.at(4.9).inputs.throttle_lever == Approx(lever0));
  CHECK(f.at(6.0).inputs.throttle_lever == Approx(std::min(lever0 + 1.282, 5.0)).margin(0.3));
  CHECK(f.at(30.0).inputs.throttle_lever == Approx(lever0));
  const double h_min = f.min_of(altitude), h_max = f.max_of(altitude);
  WARN("Table 8: lever " << lever0 << " -> " << f.at(10.0).inputs.throttle_lever << ", h " << h_min
                         << " to " << h_max << " ft, V " << f.start.tas_mps << " -> "
                         << f.at(25.0).tas_mps << " m/s");
  CHECK(f.at(25.0).tas_mps > f.start.tas_mps);
  CHECK(h_max - f.start.altitude_ft < 5.0);
  CHECK(f.start.altitude_ft - h_min < 5.0);
}

TEST_CASE("flight: a throttle step to a target lever (military) whatever the trim lever",
          "[manoeuvre][flight]") {
  ThrottleStepSpec spec{ThrottleChangeMode::kTarget, 5.0, 100.0, 2.0, 12.0};
  auto m = make_manoeuvre(spec);
  const Flight f = fly({30000, 55, 0.8, 2000}, *m);
  check_bumpless(f);
  CHECK(f.start_inputs.throttle_lever < 4.0);
  CHECK(f.at(10.0).inputs.throttle_lever == Approx(5.0).margin(1e-9));
  CHECK(f.at(10.0).tas_mps > f.start.tas_mps);
}

TEST_CASE("flight: Table 9 acceleration/deceleration", "[manoeuvre][flight]") {
  AccelDecelSpec spec{SpeedChangeProfile::kAccelDecel, 34.0, 10.0, 10.0, 80.0};
  auto m = make_manoeuvre(spec);
  const Flight f = fly({25000, 45, 0.8, 25000}, *m);
  check_bumpless(f);
  const double v_peak = f.max_of(tas);
  const double ref_peak = f.max_of([](const Sample& s) { return s.references.tas_mps; });
  WARN("Table 9: V0 " << f.start.tas_mps << ", peak V " << v_peak << ", peak ref " << ref_peak
                      << ", lever min " << f.min_of(lever, 27.0, 50.0) << ", h "
                      << f.min_of(altitude) << " to " << f.max_of(altitude) << " ft, end V "
                      << f.samples.back().tas_mps);
  CHECK(f.at(27.0).tas_mps > f.start.tas_mps + 10.0);
  // The filtered reference peaks below the preliminary 1.1 V0.
  CHECK(ref_peak < 1.1 * f.start.tas_mps);
  CHECK(ref_peak > 1.08 * f.start.tas_mps);
}

TEST_CASE("flight: Table 10 push-over/pull-up follows the α doublet", "[manoeuvre][flight]") {
  PushOverPullUpSpec spec;
  spec.throttle = {ThrottleMode::kStep, ThrottleChangeMode::kAbsolute, 0.0, 0.0, 0.5, {}};
  spec.alpha_change_deg = 5.5;
  spec.alpha_rate_degps = 3.0;
  spec.hold_s = 4.0;
  spec.delay_s = 2.0;
  spec.duration_s = 20.0;
  auto m = make_manoeuvre(spec);
  const Flight f = fly({30000, 35, 0.6, 15000}, *m);
  check_bumpless(f);
  const double a0 = f.start.alpha_deg;
  WARN("Table 10: α0 " << a0 << ", α min " << f.min_of(alpha) << ", max " << f.max_of(alpha)
                       << ", a_n " << f.min_of(accel) << " to " << f.max_of(accel) << " g");
  CHECK(f.at(5.8).alpha_deg < a0 - 4.0);   // in the push-over hold
  CHECK(f.at(13.5).alpha_deg > a0 + 4.0);  // in the pull-up hold
  CHECK(f.samples.back().alpha_deg == Approx(a0).margin(1.0));
  // The lever is held.
  CHECK(f.max_of(lever) == Approx(f.start_inputs.throttle_lever));
}

TEST_CASE("flight: Table 11 pull-up to 4 g under the eq. 25 stick limit", "[manoeuvre][flight]") {
  PullUpSpec spec;
  spec.throttle = {ThrottleMode::kRamp, ThrottleChangeMode::kAbsolute, 7.21, 3.0, 3.0, {}};
  spec.specification = PitchSpecification::kNormalAccel;
  spec.normal_accel_limit_g = 4.0;
  spec.normal_accel_rate_gps = 2.0;
  spec.hold_s = 7.0;
  spec.delay_s = 5.0;
  spec.duration_s = 20.0;
  for (double zero_lift_alpha_deg : {kDefaultZeroLiftAlpha_deg, 0.0}) {
    spec.zero_lift_alpha_deg = zero_lift_alpha_deg;
    auto m = make_manoeuvre(spec);
    const Flight f = fly({25000, 45, 0.8, 1000}, *m);
    check_bumpless(f);
    const double peak = f.max_of(accel);
    // Time on the eq. 25 limit for 4 g.
    double limited_from = -1.0, limited_to = -1.0;
    for (const Sample& s : f.samples) {
      const double limit = pull_up_stick_limit(4.0, deg_to_rad(s.gamma_deg), s.tas_mps);
      if (std::abs(s.inputs.stick_lon - limit) < 1e-9) {
        if (limited_from < 0.0) limited_from = s.t_s;
        limited_to = s.t_s;
      }
    }
    const double alpha_ref_max =
        rad_to_deg(f.max_of([](const Sample& s) { return s.references.alpha_rad; }));
    WARN("Table 11 (α_zl " << zero_lift_alpha_deg << "°): peak a_n " << peak << " g, α max "
                           << f.max_of(alpha) << " vs ref " << alpha_ref_max << ", lever "
                           << f.at(2.0).inputs.throttle_lever << " -> "
                           << f.at(7.0).inputs.throttle_lever << ", V " << f.start.tas_mps << " -> "
                           << f.samples.back().tas_mps << ", on the stick limit from "
                           << limited_from << " to " << limited_to << " s");
    CHECK(f.at(7.0).inputs.throttle_lever > f.start_inputs.throttle_lever + 5.0);
    if (zero_lift_alpha_deg == kDefaultZeroLiftAlpha_deg) {
      // The report: α well below α_ref, the limiter active from about 6 s
      // to 14 s, a peak of almost exactly 4 g.
      CHECK(peak == Approx(4.0).margin(0.3));
      CHECK(limited_from > 5.0);
      CHECK(limited_to > limited_from + 2.0);
    } else {
      // Eq. 24 as printed under-estimates α on an aircraft whose zero-lift
      // α is negative: the limit is never reached.
      CHECK(peak < 3.5);
      CHECK(limited_from < 0.0);
    }
  }
}

TEST_CASE("flight: Table 12 level turn to a 90° heading change at 4 g", "[manoeuvre][flight]") {
  LevelTurnSpec spec;
  spec.direction = TurnDirection::kRight;
  spec.termination = TurnTermination::kHeadingChange;
  spec.heading_change_deg = 90.0;
  spec.specification = TurnSpecification::kNormalAccel;
  spec.normal_accel_g = 4.0;
  spec.delay_s = 3.0;
  spec.duration_s = 30.0;
  for (HeadingIntegrand integrand :
       {HeadingIntegrand::kPreliminaryBank, HeadingIntegrand::kFilteredBank,
        HeadingIntegrand::kAircraftBank}) {
    auto m = make_level_turn(spec, {integrand});
    const Flight f = fly({25000, 35, 0.8, 1000}, *m);
    check_bumpless(f);
    const double end_heading = f.end.heading_change_deg;
    // The steady part: between the roll-in and the roll-out.
    const double an_mid = f.at(10.0).normal_accel_g;
    WARN("Table 12 (" << static_cast<int>(integrand) << "): end heading change " << end_heading
                      << "°, a_n at 10 s " << an_mid << " g, peak " << f.max_of(accel)
                      << " g, bank at 10 s " << f.at(10.0).bank_deg << "°, h " << f.min_of(altitude)
                      << " to " << f.max_of(altitude) << " ft, body - track heading at 13 s "
                      << f.at(13.0).body_minus_track_heading_deg << "°, a_n at 13 s "
                      << f.at(13.0).normal_accel_g << " g");
    CHECK(f.at(5.0).bank_deg > 20.0);
    CHECK(end_heading == Approx(90.0).margin(2.0));
    if (integrand == HeadingIntegrand::kFilteredBank) {
      CHECK(an_mid == Approx(4.0).margin(0.3));
      CHECK(f.max_of(accel) < 4.3);
    } else if (integrand == HeadingIntegrand::kPreliminaryBank) {
      // The ideal ramp leads the aircraft through the roll-in; eq. 35
      // over-banks it past 80° and the altitude loop pulls far beyond 4 g.
      CHECK(f.max_of(bank) > 80.0);
      CHECK(f.max_of(accel) > 5.0);
    } else {
      CHECK(an_mid < 3.5);  // the literal reading flies the 4 g turn short of 4 g
    }
  }
}

TEST_CASE("flight: Table 13 turn by angle of attack", "[manoeuvre][flight]") {
  AlphaTurnSpec spec{TurnDirection::kRight, 6.6, 1.0, 2.0, 10.0, 3.0, 20.0};
  auto m = make_manoeuvre(spec);
  const Flight f = fly({25000, 26, 0.6, 10000}, *m);
  check_bumpless(f);
  WARN("Table 13: α0 " << f.start.alpha_deg << "°, α at 10 s " << f.at(10.0).alpha_deg << ", bank "
                       << f.at(10.0).bank_deg << "°, a_n at 10 s " << f.at(10.0).normal_accel_g
                       << " g, h max " << f.max_of(altitude) << " end "
                       << f.samples.back().altitude_ft << " ft");
  CHECK(f.at(10.0).alpha_deg == Approx(f.start.alpha_deg + 6.6).margin(0.5));
  CHECK(f.at(10.0).bank_deg > 45.0);
  CHECK(f.samples.back().altitude_ft < f.start.altitude_ft);
}

TEST_CASE("flight: Table 14 altitude change of 4000 ft at constant speed", "[manoeuvre][flight]") {
  AltitudeChangeSpec spec;
  spec.altitude_change_ft = 4000.0;
  spec.normal_accel_max_g = 4.0;
  spec.normal_accel_min_g = 0.0;
  spec.delay_s = 4.0;
  spec.duration_s = 40.0;
  auto m = make_manoeuvre(spec);
  const Flight f = fly({30000, 50, 0.8, 1000}, *m);
  check_bumpless(f);
  WARN("Table 14: h end " << f.samples.back().altitude_ft << " ft (ref "
                          << m_to_ft(f.samples.back().references.altitude_m) << "), a_n "
                          << f.min_of(accel) << " to " << f.max_of(accel) << " g, V "
                          << f.min_of(tas) << " to " << f.max_of(tas) << ", lever max "
                          << f.max_of(lever));
  CHECK(f.at(10.0).altitude_ft > f.start.altitude_ft + 500.0);
  CHECK(f.samples.back().altitude_ft == Approx(f.start.altitude_ft + 4000.0).margin(300.0));
  CHECK(f.max_of(accel) < 4.3);
  CHECK(f.min_of(accel) > -0.3);
}

TEST_CASE("flight: Table 15 climb then dive", "[manoeuvre][flight]") {
  DiveClimbSpec spec;
  spec.sequence = DiveClimbSequence::kClimbDive;
  spec.gamma_min_deg = -25.0;
  spec.gamma_max_deg = 20.0;
  spec.altitude_min_ft = 20000.0;
  spec.altitude_max_ft = 25000.0;
  spec.normal_accel_max_g = 4.0;
  spec.normal_accel_min_g = 0.0;
  spec.delay_s = 10.0;
  spec.duration_s = 100.0;
  auto m = make_manoeuvre(spec);
  const Flight f = fly({25000, 45, 0.8, 15000}, *m);
  check_bumpless(f);
  WARN("Table 15: γ " << f.min_of(gamma) << " to " << f.max_of(gamma) << "°, h max "
                      << f.max_of(altitude) << ", h min after the peak " << f.min_of(altitude, 40.0)
                      << " ft, a_n " << f.min_of(accel) << " to " << f.max_of(accel) << " g, V "
                      << f.min_of(tas) << " to " << f.max_of(tas) << ", end γ "
                      << f.samples.back().gamma_deg);
  // With the climb-angle controller's conditional integration on the eq. 25
  // band (docs/controllers.md, "Anti-windup") γ peaks at 21.8° against
  // γ_max 20° and dips to −23.9° against γ_min −25°; the reference's bounds
  // and angles are reached.
  CHECK(f.at(20.0).gamma_deg > 15.0);
  CHECK(f.max_of(gamma) > 19.0);
  CHECK(f.min_of(gamma) < -22.0);
  CHECK(f.max_of(altitude) > 24500.0);
  CHECK(f.max_of(altitude) < 26000.0);
  CHECK(f.min_of(altitude, 40.0) == Approx(20000.0).margin(1000.0));
  CHECK(std::abs(f.samples.back().gamma_deg) < 2.0);
}

TEST_CASE("flight: Table 16 altitude change and turn", "[manoeuvre][flight]") {
  AltitudeChangeTurnSpec spec;
  spec.altitude_change_ft = 4600.0;
  spec.normal_accel_max_g = 4.0;
  spec.normal_accel_min_g = 0.0;
  spec.turn_start_altitude_ft = 1600.0;
  spec.direction = TurnDirection::kRight;
  spec.termination = TurnTermination::kHeadingChange;
  spec.heading_change_deg = 120.0;
  spec.specification = TurnSpecification::kNormalAccel;
  spec.normal_accel_g = 3.0;
  spec.delay_s = 12.0;
  spec.duration_s = 80.0;
  auto m = make_manoeuvre(spec);
  const Flight f = fly({30000, 45, 0.8, 400}, *m);
  check_bumpless(f);
  double turn_start_ft = 0.0;
  for (const Sample& s : f.samples) {
    if (s.references.phi_rad > deg_to_rad(1.0)) {
      turn_start_ft = s.altitude_ft;
      break;
    }
  }
  WARN("Table 16: end h " << f.samples.back().altitude_ft << " ft, end heading change "
                          << f.samples.back().heading_change_deg << "°, turn starts at "
                          << turn_start_ft << " ft, a_n " << f.min_of(accel) << " to "
                          << f.max_of(accel) << " g");
  CHECK(f.at(11.9).altitude_ft == Approx(f.start.altitude_ft).margin(5.0));
  CHECK(turn_start_ft > 1900.0);
  CHECK(turn_start_ft < 2300.0);
  CHECK(f.samples.back().altitude_ft == Approx(5000.0).margin(300.0));
  CHECK(f.samples.back().heading_change_deg == Approx(120.0).margin(3.0));
  CHECK(f.max_of(accel) < 4.3);
}

TEST_CASE("flight: Table 17 hook turn reverses the heading", "[manoeuvre][flight]") {
  HookTurnSpec spec;
  spec.direction = TurnDirection::kLeft;
  spec.specification = TurnSpecification::kNormalAccel;
  spec.normal_accel_g = 2.0;
  spec.delay_s = 10.0;
  spec.duration_s = 100.0;
  auto m = make_manoeuvre(spec);
  const Flight f = fly({30000, 35, 0.6, 1000}, *m);
  check_bumpless(f);
  const double most_left = f.min_of([](const Sample& s) { return s.heading_change_deg; });
  WARN("Table 17: most left " << most_left << "°, end heading change "
                              << f.samples.back().heading_change_deg << "°, h "
                              << f.min_of(altitude) << " to " << f.max_of(altitude) << " ft, V "
                              << f.min_of(tas) << " to " << f.max_of(tas));
  CHECK(f.at(13.0).bank_deg < -20.0);
  CHECK(most_left == Approx(-90.0).margin(10.0));
  CHECK(std::abs(f.samples.back().heading_change_deg) == Approx(180.0).margin(15.0));
}

// One predictive figure: the report's value, issue 14's target tolerance,
// ours at c5875b5 and the regression margin beyond c5875b5's error.
struct ReportFigure {
  double report = 0.0;
  double target = 0.0;
  double today = 0.0;
  double margin = 0.0;
};

void check_against_report(const char* name, double here, const ReportFigure& f) {
  const double error = std::abs(here - f.report);
  const double held = std::abs(f.today - f.report) + f.margin;
  INFO(name << ": report " << f.report << ", here " << here << "; target ±" << f.target
            << (error <= f.target ? " met" : " UNMET (docs/fidelity.md)") << ", regression bound "
            << held);
  CHECK((error <= f.target || error <= held));
}

TEST_CASE("flight: Appendix E's two manoeuvres in sequence (wind-tunnel database)",
          "[manoeuvre][flight]") {
  LevelTurnSpec turn;
  turn.direction = TurnDirection::kRight;
  turn.termination = TurnTermination::kDuration;
  turn.bank_duration_s = 18.0;
  turn.specification = TurnSpecification::kNormalAccel;
  turn.normal_accel_g = 3.0;
  turn.delay_s = 2.0;
  turn.duration_s = 30.0;
  AltitudeChangeTurnSpec climb;
  climb.altitude_change_ft = 2000.0;
  climb.normal_accel_max_g = 4.0;
  climb.normal_accel_min_g = 0.0;
  climb.throttle.upper_limit = 13.0;
  climb.turn_start_altitude_ft = 1000.0;
  climb.direction = TurnDirection::kLeft;
  climb.termination = TurnTermination::kDuration;
  climb.bank_duration_s = 18.0;
  climb.specification = TurnSpecification::kNormalAccel;
  climb.normal_accel_g = 2.0;
  climb.delay_s = 1.0;
  climb.duration_s = 50.0;
  auto first = make_manoeuvre(turn);
  auto second = make_manoeuvre(climb);
  const std::vector<Flight> flights =
      fly_sequence("windtunnel", {30000, 26, 0.7, 400}, {first.get(), second.get()});
  REQUIRE(flights.size() == 2);
  check_bumpless(flights[0]);
  check_bumpless(flights[1], StickLonStart::kAltitudeLaw);
  // The second starts from the first's last controls.
  const PilotInputs& last = flights[0].samples.back().inputs;
  CHECK(flights[1].start_inputs.stick_lon == last.stick_lon);
  CHECK(flights[1].start_inputs.throttle_lever == last.throttle_lever);
  const Sample& end1 = flights[0].end;
  const Sample& end2 = flights[1].end;
  WARN("Appendix E: after 1, heading "
       << end1.heading_deg << "° (report 105.0), h " << end1.altitude_ft << " ft (395.8), V "
       << end1.tas_mps << " (237.746); after 2, heading " << end2.heading_deg << "° (54.4), h "
       << end2.altitude_ft << " ft (240?.8), V " << end2.tas_mps << " (237.748), lever max "
       << flights[1].max_of(lever) << " (limit 13); stick at the switch " << last.stick_lon
       << " -> " << flights[1].samples.front().inputs.stick_lon);
  CHECK(end2.heading_deg < end1.heading_deg - 30.0);
  CHECK(flights[1].max_of(lever) <= 13.0);
  // The predictive figures of Appendix E (issue 14; docs/fidelity.md): each
  // meets the target, or else lies no further from the report than
  // at c5875b5 plus a margin smaller than the differences between the
  // readings docs/fidelity.md tests, so a regression shows. ψ is the body
  // heading the report prints.
  const auto body_heading = [](const Sample& s) {
    return s.heading_deg + s.body_minus_track_heading_deg;
  };
  check_against_report("psi end 1 (deg)", body_heading(end1), {105.039, 5.0, 122.363, 1.0});
  check_against_report("psi end 2 (deg)", body_heading(end2), {54.395, 5.0, 65.292, 1.0});
  check_against_report("V end 1 (m/s)", end1.tas_mps, {237.746, 0.5, 235.522, 0.3});
  check_against_report("V end 2 (m/s)", end2.tas_mps, {237.748, 0.5, 234.279, 0.3});
  check_against_report("phi end 1 (deg)", end1.bank_deg, {0.538, 1.0, -1.833, 0.5});
  check_against_report("phi end 2 (deg)", end2.bank_deg, {0.123, 1.0, -0.213, 0.5});
  check_against_report("lever end 1", last.throttle_lever, {3.06828, 0.1, 4.389, 0.2});
  check_against_report("lever end 2", flights[1].samples.back().inputs.throttle_lever,
                       {3.05732, 0.1, 4.530, 0.2});
  // h: the report's altitude loop holds about ±2 ft in level flight (Table
  // 9); the second end is printed "240?.8", the interval 2400.8-2409.8 ft,
  // which ours misses by 3.98 ft at c5875b5 (docs/fidelity.md, reading 4).
  check_against_report("h end 1 (ft)", end1.altitude_ft, {395.8, 2.0, 396.95, 1.0});
  check_against_report("h end 2 (ft), from the printed interval's middle", end2.altitude_ft,
                       {2405.3, 4.5, 2396.82, 1.0});
}

TEST_CASE("eqs. 38–41 at the Table 14 and Table 16 starts", "[manoeuvre][flight]") {
  struct Case {
    const char* name;
    Condition condition;
    double altitude_change_ft;
  };
  for (const Case& c : {Case{"Table 14", {30000, 50, 0.8, 1000}, 4000.0},
                        Case{"Table 16", {30000, 45, 0.8, 400}, 4600.0}}) {
    const AircraftModel model = test::make_model("flighttest", c.condition.sweep_deg);
    const TrimSummary trim =
        test::trimmed(model, c.condition.mass_kg, c.condition.mach, c.condition.altitude_ft);
    AircraftScratch scratch;
    AircraftDerivative derivative;
    evaluate(model, trim.state, trim.inputs, scratch, derivative);
    const ManoeuvreStart start{model, trim.state, derivative, trim.inputs, {}, kDt_s};
    const AltitudeFilterDesign design = design_altitude_filter(
        {ft_to_m(c.altitude_change_ft), 4.0, 0.0, 1.3, {}, true, 15.0}, start);
    WARN(c.name << ": ωn(a_n) " << design.normal_accel_frequency_radps << ", ωn(T) "
                << design.thrust_frequency_radps.value_or(-1.0) << " rad/s (K_T " << design.k_t
                << ", T_max " << design.thrust_max_N << " N, T_trim " << design.thrust_trim_N
                << " N), chosen " << design.natural_frequency_radps);
    CHECK(design.k_t == 0.90);
    REQUIRE(design.thrust_frequency_radps);
    CHECK(design.natural_frequency_radps ==
          std::min(design.normal_accel_frequency_radps, *design.thrust_frequency_radps));
    CHECK(design.thrust_max_N > design.thrust_trim_N);
    // The excess-thrust identity of eq. 39 at this start.
    const double climb_rate = design.k_t * trim.state.airframe.tas_mps *
                              (design.thrust_max_N - design.thrust_trim_N) /
                              (trim.state.airframe.mass_kg * kGravity_mps2);
    CHECK(*design.thrust_frequency_radps * ft_to_m(c.altitude_change_ft) / std::exp(1.0) ==
          Approx(climb_rate));
    if (c.altitude_change_ft == 4000.0) {
      CHECK(design.normal_accel_frequency_radps == Approx(0.1771).margin(5e-5));
    }
    // A lever limit of 5 (military) lowers T_max and with it the contender.
    const AltitudeFilterDesign military = design_altitude_filter(
        {ft_to_m(c.altitude_change_ft), 4.0, 0.0, 1.3, {}, true, 5.0}, start);
    CHECK(military.thrust_max_N < design.thrust_max_N);
  }
}

}  // namespace
}  // namespace f111

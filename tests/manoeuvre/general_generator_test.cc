// The general manoeuvre (§5) flown from tracks built in memory: the eq.
// 48–49 lead-lag against its continuous transfer function, the spec rules,
// and closed-loop flights of the full model (wind tunnel, Table 18's
// 30000 kg, Λ 26°, M 0.7, 400 ft) whose expected outcome follows from the
// track alone (a track equal to the trim is flown without a transient, a
// bank ramp is tracked, a ground-track offset is closed only with the
// augmentation of eqs. 60–65).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

constexpr double kDt_s = 1.0 / 60.0;
constexpr double kMass_kg = 30000.0;
constexpr double kSweep_deg = 26.0;
constexpr double kMach = 0.7;
constexpr double kAltitude_ft = 400.0;

class Collect : public FlightObserver {
 public:
  void on_sample(const Sample& sample) override { samples.push_back(sample); }
  std::vector<Sample> samples;
};

TrimSummary table18_trim() {
  const AircraftModel model = test::make_model("windtunnel", kSweep_deg);
  return test::trimmed(model, kMass_kg, kMach, kAltitude_ft);
}

// A track of `kind` sampled at 60 Hz for `duration_s`, each column a
// function of time.
template <class Fill>
std::shared_ptr<const Track> make_track(TrackKind kind, double duration_s, Fill fill) {
  auto track = std::make_shared<Track>();
  track->kind = kind;
  track->source = "in-memory track";
  const long n = std::lround(duration_s / kDt_s);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kDt_s;
    track->time_s.push_back(t);
    fill(*track, t);
  }
  return track;
}

std::vector<Sample> fly_general(const GeneralSpec& spec) {
  FlightPlan plan;
  plan.database = test::shipped_database("windtunnel");
  plan.aircraft.sweep_deg = kSweep_deg;
  plan.trim.mass_kg = kMass_kg;
  plan.trim.mach = kMach;
  plan.trim.altitude_ft = kAltitude_ft;
  plan.options.simulation_rate_hz = 60.0;
  plan.options.output_rate_hz = 60.0;
  plan.manoeuvres.push_back(make_manoeuvre(spec));
  Collect collect;
  const FlightSummary summary = fly(plan, collect);
  REQUIRE(summary.ok());
  return collect.samples;
}

GeneralSpec spec_for(std::shared_ptr<const Track> track) {
  GeneralSpec spec;
  spec.track_file = "in-memory";
  spec.kind = track->kind;
  spec.track = std::move(track);
  return spec;
}

// The achieved a_n against a_n,ref over the samples after `from_s`: the
// least-squares λ of a_n = λ a_n,ref. The flight's last sample, after the
// last manoeuvre, has no references.
double fitted_scale(const std::vector<Sample>& samples, double from_s) {
  double num = 0.0;
  double den = 0.0;
  for (const Sample& s : samples) {
    if (s.time_s < from_s || std::isnan(s.references.normal_accel_g)) continue;
    num += s.outputs.airframe.normal_accel_g * s.references.normal_accel_g;
    den += s.references.normal_accel_g * s.references.normal_accel_g;
  }
  return num / den;
}

// The last sample flown under the manoeuvre (with its references).
const Sample& last_referenced(const std::vector<Sample>& samples) {
  REQUIRE(samples.size() >= 2);
  return samples[samples.size() - 2];
}

TEST_CASE("lead-lag eq. 48 by Tustin gives eq. 49's coefficients at 60 Hz", "[general]") {
  const LeadLagCoefficients c = normal_accel_lead_lag_coefficients(kDt_s);
  // Eq. 49 prints four decimals.
  CHECK(c.input_now == Approx(13.6667).margin(5e-5));
  CHECK(c.input_previous == Approx(-13.0000).margin(5e-5));
  CHECK(c.output_previous == Approx(0.3333).margin(5e-5));
  // By hand: (41 - 39 z⁻¹)/(3 - z⁻¹).
  CHECK(c.input_now == Approx(41.0 / 3.0).epsilon(1e-12));
  CHECK(c.output_previous == Approx(1.0 / 3.0).epsilon(1e-12));
}

TEST_CASE("lead-lag keeps eq. 48's DC gain, high-frequency gain and ramp lead at any rate",
          "[general]") {
  for (const double rate_hz : {30.0, 60.0, 120.0, 1000.0}) {
    const double dt = 1.0 / rate_hz;
    const LeadLagCoefficients c = normal_accel_lead_lag_coefficients(dt);
    // z = 1: H(0) = 1; z = -1: Tustin maps s = ∞ there, H(∞) = ω_lag/ω_lead = 20.
    CHECK((c.input_now + c.input_previous) / (1.0 - c.output_previous) == Approx(1.0));
    CHECK((c.input_now - c.input_previous) / (1.0 + c.output_previous) == Approx(20.0));
    // A ramp r·t is led by H'(0) = 1/3 - 1/60 s once the lag has settled
    // (Tustin keeps the first derivative of H at s = 0).
    NormalAccelLeadLag filter(dt);
    filter.reset(0.0);
    const double ramp_gps = 0.5;
    double output = 0.0;
    const long steps = std::lround(3.0 / dt);
    for (long k = 1; k <= steps; ++k) output = filter.step(ramp_gps * static_cast<double>(k) * dt);
    const double lead_s = 1.0 / 3.0 - 1.0 / 60.0;
    CHECK(output == Approx(ramp_gps * (3.0 + lead_s)).epsilon(1e-6));
  }
  CHECK_THROWS_AS(normal_accel_lead_lag_coefficients(0.0), InputError);
}

TEST_CASE("general spec rules", "[general]") {
  GeneralSpec spec;
  spec.track_file = "t.dat";
  CHECK(check_spec(spec).empty());

  GeneralSpec wrong_kind = spec;  // vbh
  wrong_kind.lead_lag_filter = true;
  wrong_kind.turn_normal_accel_limit_g = 3.0;
  wrong_kind.throttle.mode = ThrottleMode::kStep;
  const auto problems = check_spec(wrong_kind);
  const auto has = [&problems](const std::string& field) {
    for (const auto& p : problems) {
      if (p.field == field) return true;
    }
    return false;
  };
  CHECK(has("lead_lag_filter"));
  CHECK(has("turn_normal_accel_limit_g"));
  CHECK(has("throttle/mode"));

  GeneralSpec limits = spec;
  limits.kind = TrackKind::kCartesian;
  limits.turn_normal_accel_limit_g = 4.0;
  limits.normal_accel_limit_g = 3.0;
  const auto limit_problems = check_spec(limits);
  REQUIRE(limit_problems.size() == 1);
  CHECK(limit_problems[0].field == "normal_accel_limit_g");

  GeneralSpec vban = spec;
  vban.kind = TrackKind::kVelocityBankNormalAccel;
  vban.throttle.mode = ThrottleMode::kRamp;
  vban.throttle.change = 2.0;
  vban.throttle.delay_s = 1.0;
  vban.throttle.rise_time_s = 2.0;
  vban.lead_lag_filter = true;
  vban.time_advance_s = kReportNormalAccelTimeAdvance_s;
  CHECK(check_spec(vban).empty());

  GeneralSpec too_long =
      spec_for(make_track(TrackKind::kVelocityBankAltitude, 5.0, [](Track& t, double) {
        t.tas_mps.push_back(200.0);
        t.bank_rad.push_back(0.0);
        t.altitude_m.push_back(100.0);
      }));
  too_long.duration_s = 6.0;
  const auto long_problems = check_spec(too_long);
  REQUIRE(long_problems.size() == 1);
  CHECK(long_problems[0].field == "duration_s");
  CHECK_THROWS_AS(make_manoeuvre(too_long), InputError);
  too_long.duration_s.reset();
  CHECK(make_manoeuvre(too_long)->duration_s() == Approx(5.0));
}

TEST_CASE("vbh: a track equal to the trim is flown without a transient", "[general][flight]") {
  const TrimSummary trim = table18_trim();
  const AirframeState& x0 = trim.state.airframe;
  const auto track = make_track(TrackKind::kVelocityBankAltitude, 10.0, [&](Track& t, double) {
    t.tas_mps.push_back(x0.tas_mps);
    t.bank_rad.push_back(0.0);
    t.altitude_m.push_back(x0.altitude_m);
  });
  const std::vector<Sample> samples = fly_general(spec_for(track));
  REQUIRE(samples.size() > 500);
  CHECK(samples.front().inputs.stick_lon == Approx(trim.inputs.stick_lon).margin(1e-9));
  CHECK(samples.front().inputs.stick_lat == Approx(trim.inputs.stick_lat).margin(1e-9));
  CHECK(samples.front().inputs.throttle_lever == Approx(trim.inputs.throttle_lever).margin(1e-9));
  double worst_h_ft = 0.0;
  double worst_v_mps = 0.0;
  for (const Sample& s : samples) {
    worst_h_ft =
        std::max(worst_h_ft, std::abs(m_to_ft(s.state.airframe.altitude_m - x0.altitude_m)));
    worst_v_mps = std::max(worst_v_mps, std::abs(s.state.airframe.tas_mps - x0.tas_mps));
  }
  INFO("vbh trim hold: |dh| " << worst_h_ft << " ft, |dV| " << worst_v_mps << " m/s");
  // Fuel burn only: the trim is an equilibrium of the tracked references.
  CHECK(worst_h_ft < 1.0);
  CHECK(worst_v_mps < 0.1);
}

TEST_CASE("vbh: a bank ramp to 30 deg is tracked with altitude and speed held",
          "[general][flight]") {
  const TrimSummary trim = table18_trim();
  const AirframeState& x0 = trim.state.airframe;
  const double bank_rad = deg_to_rad(30.0);
  const auto track = make_track(TrackKind::kVelocityBankAltitude, 20.0, [&](Track& t, double time) {
    // 15 deg/s from t = 2 s, then held.
    const double ramp = std::clamp((time - 2.0) / 2.0, 0.0, 1.0);
    t.tas_mps.push_back(x0.tas_mps);
    t.bank_rad.push_back(bank_rad * ramp);
    t.altitude_m.push_back(x0.altitude_m);
  });
  const std::vector<Sample> samples = fly_general(spec_for(track));
  const Sample& end = last_referenced(samples);
  double worst_h_ft = 0.0;
  for (const Sample& s : samples) {
    worst_h_ft =
        std::max(worst_h_ft, std::abs(m_to_ft(s.state.airframe.altitude_m - x0.altitude_m)));
  }
  WARN("vbh 30 deg bank: end bank " << rad_to_deg(end.state.airframe.phi_rad) << " deg, max |dh| "
                                    << worst_h_ft << " ft, end dV "
                                    << end.state.airframe.tas_mps - x0.tas_mps << " m/s");
  CHECK(rad_to_deg(end.state.airframe.phi_rad) == Approx(30.0).margin(0.5));
  // 1.155 g: the altitude loop (no integrator) droops a few tens of feet at
  // most (docs/controllers.md: about 52 ft at 2 g).
  CHECK(worst_h_ft < 40.0);
  CHECK(std::abs(end.state.airframe.tas_mps - x0.tas_mps) < 1.0);
  CHECK(rad_to_deg(end.references.phi_rad) == Approx(30.0).margin(1e-6));
}

TEST_CASE("vban: a 2 g bank-to-turn is flown by both a_n methods", "[general][flight]") {
  const TrimSummary trim = table18_trim();
  const AirframeState& x0 = trim.state.airframe;
  const double turn_bank_rad = std::acos(1.0 / 2.0);  // eq. 28 at 2 g
  const auto track =
      make_track(TrackKind::kVelocityBankNormalAccel, 16.0, [&](Track& t, double time) {
        const double ramp = std::clamp((time - 2.0) / 4.0, 0.0, 1.0);
        const double bank = turn_bank_rad * ramp;
        t.tas_mps.push_back(x0.tas_mps);
        t.bank_rad.push_back(bank);
        t.normal_accel_g.push_back(1.0 / std::cos(bank));
      });
  for (const auto method :
       {NormalAccelMethod::kAlphaController, NormalAccelMethod::kStickPrediction}) {
    GeneralSpec spec = spec_for(track);
    spec.normal_accel_method = method;
    const std::vector<Sample> samples = fly_general(spec);
    const double lambda = fitted_scale(samples, 8.0);
    const Sample& end = last_referenced(samples);
    WARN("vban " << enum_name(method) << ": lambda " << lambda << ", end an "
                 << end.outputs.airframe.normal_accel_g << " g, end bank "
                 << rad_to_deg(end.state.airframe.phi_rad) << " deg");
    // Eq. 20 balances the pitch CAS exactly in steady state; eq. 21 is an
    // approximation of the lift curve (§5.2: "may not be quite as specified").
    const double margin = method == NormalAccelMethod::kStickPrediction ? 0.03 : 0.15;
    CHECK(lambda == Approx(1.0).margin(margin));
    CHECK(rad_to_deg(end.state.airframe.phi_rad) == Approx(60.0).margin(1.5));
    CHECK(end.references.normal_accel_g == Approx(2.0).margin(1e-9));
  }
}

TEST_CASE("xyh: a ground-track offset is closed only with augmentation", "[general][flight]") {
  const TrimSummary trim = table18_trim();
  const AirframeState& x0 = trim.state.airframe;
  // Straight and level along the trim heading, 150 m to the right of the
  // aircraft (eq. 60's Δd_n > 0).
  const double offset_m = 150.0;
  const auto track = make_track(TrackKind::kCartesian, 60.0, [&](Track& t, double time) {
    const double along = x0.tas_mps * time;
    t.xe_m.push_back(x0.xe_m + along * std::cos(x0.psiw_rad) - offset_m * std::sin(x0.psiw_rad));
    t.ye_m.push_back(x0.ye_m + along * std::sin(x0.psiw_rad) + offset_m * std::cos(x0.psiw_rad));
    t.altitude_m.push_back(x0.altitude_m);
  });
  const auto cross_track_error = [&](const Sample& s) {
    const double dx = s.references.xe_m - s.state.airframe.xe_m;
    const double dy = s.references.ye_m - s.state.airframe.ye_m;
    return -dx * std::sin(x0.psiw_rad) + dy * std::cos(x0.psiw_rad);
  };
  GeneralSpec open = spec_for(track);
  const std::vector<Sample> open_loop = fly_general(open);
  GeneralSpec closed = open;
  closed.ground_track_augmentation = true;
  const std::vector<Sample> closed_loop = fly_general(closed);
  const auto worst_and_best = [&](const std::vector<Sample>& samples) {
    double worst = 0.0;
    double best = 1e300;
    for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
      const double e = std::abs(cross_track_error(samples[k]));
      worst = std::max(worst, e);
      best = std::min(best, e);
    }
    return std::pair{worst, best};
  };
  const auto [open_worst, open_best] = worst_and_best(open_loop);
  const auto [closed_worst, closed_best] = worst_and_best(closed_loop);
  // A stream, not string +: GCC 12 warns (-Wrestrict) on operator+ here.
  std::ostringstream history;
  for (int t = 10; t <= 50; t += 10) {
    history << ' '
            << std::lround(cross_track_error(closed_loop.at(static_cast<std::size_t>(t * 60 - 1))));
  }
  WARN("xyh 150 m offset: without augmentation "
       << open_best << ".." << open_worst << " m; with: smallest " << closed_best
       << " m, cross-track error at 10..50 s:" << history.str());
  // Open loop: nothing closes the offset.
  CHECK(open_best > 0.9 * offset_m);
  CHECK(open_worst < 1.1 * offset_m);
  // Augmented: the track is reached. Eqs. 60-65 feed the position error
  // back without a heading-error term, so the track is crossed rather than
  // settled on, and the swing grows (docs/general_manoeuvres.md); only the
  // crossing is asserted.
  CHECK(closed_best < 0.05 * offset_m);
  CHECK(std::abs(cross_track_error(closed_loop.at(10 * 60))) < 0.5 * offset_m);
  WARN("xyh 150 m offset, augmented: largest swing " << closed_worst << " m");
  // The straight track converts to the trim speed and wings level.
  CHECK(open_loop[open_loop.size() / 2].references.tas_mps == Approx(x0.tas_mps).margin(0.5));
  CHECK(rad_to_deg(open_loop[open_loop.size() / 2].references.phi_rad) == Approx(0.0).margin(0.5));
}

}  // namespace
}  // namespace f111

#include "loop_tests.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

#include "f111/common/units.h"

namespace f111::tune_detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kG_mps2 = 9.80665;

// The bank captures (§4.5 level turn by bank angle, held for t_ss).
constexpr double kBankHold_s = 10.0;
constexpr double kBankTestDuration_s = 22.0;
// The steepest capture (issue 26's 30/60/75°), flown where the condition
// holds the level turn's 1/cos 75° = 3.86 g.
constexpr double kSteepestBank_deg = 75.0;
constexpr double kSteepestBankMinG = 4.0;
// The speed changes (§4.2, one way): ±5 % over 10 s.
constexpr double kSpeedChange_pct = 5.0;
constexpr double kSpeedChangeTime_s = 10.0;
constexpr double kSpeedTestDuration_s = 35.0;
constexpr double kTestDelay_s = 1.0;
// The altitude changes (§4.7, Table 14's limits where the condition allows).
constexpr double kAltitudeChange_ft = 2000.0;
constexpr double kAltitudeChangeMaxG = 3.0;
constexpr double kAltitudeChangeMinG = 0.0;
constexpr double kAltitudeChangeDuration_s = 60.0;
// An altitude change's speed error is scored at this fraction of a turn's:
// the climb asks the engine for far more than a turn's induced drag.
constexpr double kClimbSpeedErrorScale_mps = 1.5;
// Its altitude tracking, on a reference that moves 2000 ft in about 30 s.
constexpr double kClimbAltitudeErrorScale_ft = 60.0;
// The α loop's tests (§4.3, Table 10; §4.4, Table 11): a push-over/pull-up
// doublet (pull-up first) of ±3° at 3 deg/s held 3 s, and a pull-up to a_n,max (at most 3 g)
// at 2 g/s held 3 s.
constexpr double kAlphaTestChange_deg = 3.0;
constexpr double kAlphaTestRate_degps = 3.0;
constexpr double kPitchTestHold_s = 3.0;
constexpr double kPullUpTestMaxG = 3.0;
constexpr double kPullUpTestRate_gps = 2.0;
constexpr double kPitchTestDuration_s = 16.0;
// The γ loop's tests (§4.8, Table 15): a climb at 10° to 2000 ft above the
// trim and back to level, and the dive as deep where there is room.
constexpr double kClimbAngleTest_deg = 10.0;
constexpr double kClimbAngleTestDuration_s = 50.0;
// No descent is flown from below this (the ground is 2000 ft down).
constexpr double kLowestTestAltitude_ft = 1000.0;
// The window a held bank's limit cycle is measured over.
constexpr double kHeldWindow_s = 5.0;
// A test flight that ends early costs more than any flown one.
constexpr double kFailedTestCost = 1000.0;
// Cost weights (docs/tuning.md, "Costs"): each term is 1 at the size a
// flight-control engineer would call just acceptable.
constexpr double kBankOvershootFree_deg = 0.25;  // overshoot below this is free
constexpr double kBankOvershootScale_deg = 0.5;
constexpr double kBankRmsScale_deg = 2.0;
constexpr double kBankHeldStdScale_deg = 0.1;
constexpr double kSpeedErrorScale_mps = 0.5;
constexpr double kSpeedOvershootScale_mps = 0.3;
constexpr double kLeverTravelScale_per_s = 0.3;
constexpr double kAltitudeErrorScale_ft = 20.0;
// ... and in level flight through a speed change (Table 6 holds about 1 ft).
constexpr double kLevelAltitudeErrorScale_ft = 5.0;
constexpr double kNormalAccelFree_g = 0.05;
constexpr double kNormalAccelScale_g = 0.05;
// The α and γ tests: tracking of their references and overshoot past a
// held value, and a_n past the manoeuvre's limit.
constexpr double kAlphaErrorScale_deg = 0.5;
constexpr double kAlphaOvershootScale_deg = 0.25;
constexpr double kClimbAngleErrorScale_deg = 1.0;
constexpr double kClimbAngleOvershootScale_deg = 0.5;
constexpr double kPitchNormalAccelScale_g = 0.1;
// The γ tests' altitude past the level-off, on a 2000 ft climb (Table 15
// allows 600 ft on 5000).
constexpr double kClimbAngleAltitudeScale_ft = 60.0;
// Longitudinal stick travel per second (the α and γ loops fly the stick
// directly: a chattering loop is a bad loop even when it tracks).
constexpr double kStickTravelScale_per_s = 0.15;
constexpr double kTurbulencePenaltyWeight = 50.0;
// A margin short of the required by this much costs 1 (a tenth of the
// required 6 dB and a sixth of 30°): steep enough to act as a constraint
// wherever the loop can meet it.
constexpr double kGainMarginScale_db = 1.0;
constexpr double kPhaseMarginScale_deg = 5.0;
// The bank loop's margins are required over the lateral stick it holds a
// bank and flies a capture with (a 30° capture's reaction-curve step is
// 0.1); at larger amplitudes the quadratic gearing's describing function
// rises past what a PID with Table 6's form can keep 6 dB from, on Table
// 6's gains too (docs/tuning.md, "Margins"): there the cell check and the
// flown limit-cycle test bound it.
constexpr double kBankMarginMaxStick = 0.2;
// A predicted limit cycle between the nodes costs like a held bank swinging
// by 1° (1 dB short costs 100): at a fifth of this weight the search kept
// the H16 limit cycle (docs/tuning.md, "Margins").
constexpr double kCellGainMarginScale_db = 0.1;

double sq(double x) { return x * x; }

bool finite(double x) { return std::isfinite(x); }

LevelTurnSpec bank_capture(double bank_deg) {
  LevelTurnSpec s;
  s.direction = TurnDirection::kRight;
  s.termination = TurnTermination::kDuration;
  s.bank_duration_s = kBankHold_s;
  s.specification = TurnSpecification::kBankAngle;
  s.bank_deg = bank_deg;
  s.delay_s = kTestDelay_s;
  s.duration_s = kBankTestDuration_s;
  return s;
}

// A level turn through 90° at n g, with time to roll in, turn and roll out.
LevelTurnSpec g_turn(double n, double tas_mps) {
  LevelTurnSpec s;
  s.direction = TurnDirection::kRight;
  s.termination = TurnTermination::kHeadingChange;
  s.heading_change_deg = 90.0;
  s.specification = TurnSpecification::kNormalAccel;
  s.normal_accel_g = n;
  s.delay_s = kTestDelay_s;
  const double turn_rate_radps = kG_mps2 * std::sqrt(n * n - 1.0) / tas_mps;
  s.duration_s = std::ceil(0.5 * std::numbers::pi / turn_rate_radps + 14.0);
  return s;
}

// §4.7's altitude change at constant speed, ±2000 ft, its pull-up and
// push-over within what the condition can pull.
AltitudeChangeSpec altitude_change(double change_ft, double max_g) {
  AltitudeChangeSpec s;
  s.altitude_change_ft = change_ft;
  s.normal_accel_max_g = std::min(kAltitudeChangeMaxG, max_g);
  s.normal_accel_min_g = kAltitudeChangeMinG;
  s.throttle.mode = ThrottleMode::kConstantSpeed;
  s.delay_s = kTestDelay_s;
  s.duration_s = kAltitudeChangeDuration_s;
  return s;
}

// The doublet's Δα: 3°, or less where that would pull past the condition's
// load factor or push below 0 g (a_n ∝ α − α_zl, eq. 21).
double alpha_test_change_deg(const TestCondition& c) {
  const double lift_alpha_deg =
      rad_to_deg(c.trim.state.airframe.alpha_rad) - kDefaultZeroLiftAlpha_deg;
  const double headroom_g = std::min(1.0, c.max_turn_g.value_or(1.0) - 1.0);
  return std::min(kAlphaTestChange_deg, std::max(0.0, lift_alpha_deg * headroom_g));
}

PushOverPullUpSpec alpha_doublet(double change_deg) {
  PushOverPullUpSpec s;
  s.throttle.mode = ThrottleMode::kConstantSpeed;
  s.specification = PitchSpecification::kAlphaChange;
  // Pulled up first (a negative change, §4.3): pushed over first from 400 ft
  // the doublet meets the ground.
  s.alpha_change_deg = -change_deg;
  s.alpha_rate_degps = kAlphaTestRate_degps;
  s.hold_s = kPitchTestHold_s;
  s.delay_s = kTestDelay_s;
  s.duration_s = kPitchTestDuration_s;
  return s;
}

PullUpSpec normal_accel_pullup(double max_g) {
  PullUpSpec s;
  s.throttle.mode = ThrottleMode::kConstantSpeed;
  s.specification = PitchSpecification::kNormalAccel;
  s.normal_accel_limit_g = std::min(kPullUpTestMaxG, max_g);
  s.normal_accel_rate_gps = kPullUpTestRate_gps;
  s.hold_s = kPitchTestHold_s;
  s.delay_s = kTestDelay_s;
  s.duration_s = kPitchTestDuration_s;
  return s;
}

DiveClimbSpec climb_angle_test(double h0_ft, double max_g, bool climb) {
  DiveClimbSpec s;
  s.throttle.mode = ThrottleMode::kConstantSpeed;
  s.sequence = climb ? DiveClimbSequence::kClimb : DiveClimbSequence::kDive;
  if (climb) {
    s.gamma_max_deg = kClimbAngleTest_deg;
    s.altitude_max_ft = h0_ft + kAltitudeChange_ft;
  } else {
    s.gamma_min_deg = -kClimbAngleTest_deg;
    s.altitude_min_ft = h0_ft - kAltitudeChange_ft;
  }
  s.normal_accel_max_g = std::min(kAltitudeChangeMaxG, max_g);
  s.normal_accel_min_g = kAltitudeChangeMinG;
  s.delay_s = kTestDelay_s;
  s.duration_s = kClimbAngleTestDuration_s;
  return s;
}

AccelDecelSpec speed_change(double pct) {
  AccelDecelSpec s;
  s.profile = SpeedChangeProfile::kOneWay;
  s.change_duration_s = kSpeedChangeTime_s;
  s.speed_change_pct = pct;
  s.delay_s = kTestDelay_s;
  s.duration_s = kSpeedTestDuration_s;
  return s;
}

double max_abs_error(const std::vector<double>& x, const std::vector<double>& ref, double fallback,
                     std::size_t from = 0) {
  double worst = 0.0;
  for (std::size_t i = from; i < x.size(); ++i) {
    const double r = finite(ref[i]) ? ref[i] : fallback;
    worst = std::max(worst, std::abs(x[i] - r));
  }
  return worst;
}

double rms_rate(const std::vector<double>& u, double dt_s) {
  if (u.size() < 2) {
    return 0.0;
  }
  double sum = 0.0;
  for (std::size_t i = 1; i < u.size(); ++i) {
    sum += sq((u[i] - u[i - 1]) / dt_s);
  }
  return std::sqrt(sum / static_cast<double>(u.size() - 1));
}

double total_variation(const std::vector<double>& u) {
  double tv = 0.0;
  for (std::size_t i = 1; i < u.size(); ++i) {
    tv += std::abs(u[i] - u[i - 1]);
  }
  return tv;
}

double std_dev(const std::vector<double>& x, std::size_t from, std::size_t to) {
  if (to <= from + 1) {
    return 0.0;
  }
  const double n = static_cast<double>(to - from);
  const double mean = std::accumulate(x.begin() + from, x.begin() + to, 0.0) / n;
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    sum += sq(x[i] - mean);
  }
  return std::sqrt(sum / n);
}

// A test flight that ended early (ground, α off the tables, divergence)
// costs more than any flown one; false for such a flight.
bool flew(const TestFlight& f, LoopMetrics& m) {
  if (f.completed) {
    return true;
  }
  m.failed = true;
  m.cost += kFailedTestCost;
  return false;
}

struct BankScore {
  double overshoot = 0.0, rms = 0.0, worst = 0.0, held_std = 0.0, rollout = 0.0;
};

BankScore score_bank_capture(const Trace& t, double bank_deg) {
  BankScore s;
  std::size_t hold_begin = 0, hold_end = 0;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.t_s.size(); ++i) {
    s.overshoot = std::max(s.overshoot, t.phi_deg[i] - bank_deg);
    if (finite(t.phi_ref_deg[i])) {
      const double e = t.phi_deg[i] - t.phi_ref_deg[i];
      sum += e * e;
      ++n;
      s.worst = std::max(s.worst, std::abs(e));
      if (std::abs(t.phi_ref_deg[i] - bank_deg) < 0.01 * bank_deg) {
        if (hold_end == 0) {
          hold_begin = i;
        }
        hold_end = i + 1;
      }
    }
  }
  s.rms = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  if (hold_end > hold_begin) {
    const double dt = t.t_s.size() > 1 ? t.t_s[1] - t.t_s[0] : 1.0 / 60.0;
    const auto window = static_cast<std::size_t>(kHeldWindow_s / dt);
    const std::size_t from = hold_end > hold_begin + window ? hold_end - window : hold_begin;
    s.held_std = std_dev(t.phi_deg, from, hold_end);
    for (std::size_t i = hold_end; i < t.t_s.size(); ++i) {
      s.rollout = std::max(s.rollout, -t.phi_deg[i]);
    }
  }
  return s;
}

double bank_cost(const BankScore& s) {
  return sq(std::max(0.0, s.overshoot - kBankOvershootFree_deg) / kBankOvershootScale_deg) +
         sq(s.rms / kBankRmsScale_deg) + sq(s.held_std / kBankHeldStdScale_deg) +
         sq(s.rollout / kBankOvershootScale_deg);
}

void score_bank(const TestCondition& c, const std::shared_ptr<const GainSchedule>& gains,
                LoopMetrics& m) {
  std::vector<double> banks = {bank_test_angle(c, false), bank_test_angle(c, true)};
  if (c.max_turn_g.value_or(1.0) >= kSteepestBankMinG) {
    banks.push_back(kSteepestBank_deg);
  }
  for (const double bank : banks) {
    const TestFlight f = fly_test(c.model, c.trim, bank_capture(bank), gains, false);
    if (!flew(f, m)) {
      continue;
    }
    const BankScore s = score_bank_capture(f.trace, bank);
    m.overshoot = std::max(m.overshoot, s.overshoot);
    m.tracking_error = std::max(m.tracking_error, s.worst);
    m.held_std = std::max(m.held_std, s.held_std);
    m.cost += bank_cost(s);
  }
}

void score_velocity(const TestCondition& c, const std::shared_ptr<const GainSchedule>& gains,
                    LoopMetrics& m) {
  const double v0 = c.trim.state.airframe.tas_mps;
  for (const double pct : {kSpeedChange_pct, -kSpeedChange_pct}) {
    const TestFlight f = fly_test(c.model, c.trim, speed_change(pct), gains, false);
    if (!flew(f, m)) {
      continue;
    }
    const Trace& t = f.trace;
    const double target = v0 * (1.0 + pct / 100.0);
    const double error = max_abs_error(t.tas_mps, t.tas_ref_mps, v0);
    double past = 0.0;
    for (const double v : t.tas_mps) {
      past = std::max(past, pct > 0 ? v - target : target - v);
    }
    const double duration_s = t.t_s.back() - t.t_s.front();
    m.tracking_error = std::max(m.tracking_error, error);
    m.overshoot = std::max(m.overshoot, past);
    m.cost += sq(error / kSpeedErrorScale_mps) + sq(past / kSpeedOvershootScale_mps) +
              sq(total_variation(t.throttle) / duration_s / kLeverTravelScale_per_s);
  }
  if (c.max_turn_g) {
    const double n = std::min(3.0, *c.max_turn_g);
    const TestFlight f = fly_test(c.model, c.trim, g_turn(n, v0), gains, false);
    if (!flew(f, m)) {
      return;
    }
    const double error = max_abs_error(f.trace.tas_mps, f.trace.tas_ref_mps, v0);
    m.tracking_error = std::max(m.tracking_error, error);
    m.cost += sq(error / kSpeedErrorScale_mps);
    const TestFlight climb =
        fly_test(c.model, c.trim, altitude_change(kAltitudeChange_ft, *c.max_turn_g), gains, false);
    if (!flew(climb, m)) {
      return;
    }
    const double climb_error = max_abs_error(climb.trace.tas_mps, climb.trace.tas_ref_mps, v0);
    m.cost += sq(climb_error / kClimbSpeedErrorScale_mps);
  }
}

void score_altitude(const TestCondition& c, const std::shared_ptr<const GainSchedule>& gains,
                    LoopMetrics& m) {
  if (!c.max_turn_g) {
    return;
  }
  const double v0 = c.trim.state.airframe.tas_mps;
  const double h0 = m_to_ft(c.trim.state.airframe.altitude_m);
  std::vector<double> loads = {std::min(2.0, *c.max_turn_g)};
  if (*c.max_turn_g >= 2.5) {
    loads.push_back(*c.max_turn_g);
  }
  for (const double n : loads) {
    const TestFlight f = fly_test(c.model, c.trim, g_turn(n, v0), gains, false);
    if (!flew(f, m)) {
      continue;
    }
    const Trace& t = f.trace;
    const double error = max_abs_error(t.h_ft, t.h_ref_ft, h0);
    // Past the turn's own a_n (Appendix E's 3 g turn peaking at 3.90 g is
    // 0.90 g of excess): the peak against the reference's steady value.
    double peak = 0.0;
    for (const double an : t.an_g) {
      peak = std::max(peak, an);
    }
    const double excess = peak - n;
    m.tracking_error = std::max(m.tracking_error, error);
    m.normal_accel_excess_g = std::max(m.normal_accel_excess_g, excess);
    m.cost += sq(error / kAltitudeErrorScale_ft) +
              sq(std::max(0.0, excess - kNormalAccelFree_g) / kNormalAccelScale_g);
  }
  // The altitude held through the speed changes: a stiff altitude loop
  // that tracks climbs well can go unstable in pitch as the speed moves
  // (issue 26: α diverging at idle), so the loop is scored on them too.
  for (const double pct : {kSpeedChange_pct, -kSpeedChange_pct}) {
    const TestFlight f = fly_test(c.model, c.trim, speed_change(pct), gains, false);
    if (!flew(f, m)) {
      continue;
    }
    const double error = max_abs_error(f.trace.h_ft, f.trace.h_ref_ft, h0);
    m.tracking_error = std::max(m.tracking_error, error);
    m.cost += sq(error / kLevelAltitudeErrorScale_ft);
  }
  for (const double change : {kAltitudeChange_ft, -kAltitudeChange_ft}) {
    if (change < 0.0 && h0 + change < kLowestTestAltitude_ft) {
      continue;
    }
    const TestFlight f =
        fly_test(c.model, c.trim, altitude_change(change, *c.max_turn_g), gains, false);
    if (!flew(f, m)) {
      continue;
    }
    const double error = max_abs_error(f.trace.h_ft, f.trace.h_ref_ft, h0);
    m.tracking_error = std::max(m.tracking_error, error);
    m.cost += sq(error / kClimbAltitudeErrorScale_ft);
  }
}

// Tracking, overshoot past the reference's extremes and stick travel of a
// longitudinal test: α or γ against its reference, a_n against `limit_g`.
struct PitchScore {
  double error = 0.0, overshoot = 0.0, an_excess = 0.0, travel_per_s = 0.0;
};

PitchScore score_pitch(const std::vector<double>& x, const std::vector<double>& ref, const Trace& t,
                       double limit_g) {
  PitchScore s;
  double ref_max = -std::numeric_limits<double>::infinity();
  double ref_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!finite(ref[i])) {
      continue;
    }
    s.error = std::max(s.error, std::abs(x[i] - ref[i]));
    ref_max = std::max(ref_max, ref[i]);
    ref_min = std::min(ref_min, ref[i]);
  }
  for (std::size_t i = 0; i < x.size() && finite(ref_max); ++i) {
    s.overshoot = std::max({s.overshoot, x[i] - ref_max, ref_min - x[i]});
  }
  for (const double an : t.an_g) {
    s.an_excess = std::max(s.an_excess, an - limit_g);
  }
  const double duration_s = t.t_s.back() - t.t_s.front();
  s.travel_per_s = duration_s > 0.0 ? total_variation(t.stick_lon) / duration_s : 0.0;
  return s;
}

void add_pitch(const PitchScore& s, double error_scale, double overshoot_scale, LoopMetrics& m) {
  m.tracking_error = std::max(m.tracking_error, s.error);
  m.overshoot = std::max(m.overshoot, s.overshoot);
  m.normal_accel_excess_g = std::max(m.normal_accel_excess_g, s.an_excess);
  m.cost += sq(s.error / error_scale) + sq(s.overshoot / overshoot_scale) +
            sq(std::max(0.0, s.an_excess) / kPitchNormalAccelScale_g) +
            sq(s.travel_per_s / kStickTravelScale_per_s);
}

void score_alpha(const TestCondition& c, const std::shared_ptr<const GainSchedule>& gains,
                 LoopMetrics& m) {
  if (!c.max_turn_g) {
    return;
  }
  const TestFlight doublet =
      fly_test(c.model, c.trim, alpha_doublet(alpha_test_change_deg(c)), gains, false);
  if (flew(doublet, m)) {
    const Trace& t = doublet.trace;
    add_pitch(score_pitch(t.alpha_deg, t.alpha_ref_deg, t, std::numeric_limits<double>::infinity()),
              kAlphaErrorScale_deg, kAlphaOvershootScale_deg, m);
  }
  const PullUpSpec spec = normal_accel_pullup(*c.max_turn_g);
  const TestFlight pull = fly_test(c.model, c.trim, spec, gains, false);
  if (!flew(pull, m)) {
    return;
  }
  const Trace& t = pull.trace;
  add_pitch(score_pitch(t.alpha_deg, t.alpha_ref_deg, t, *spec.normal_accel_limit_g),
            kAlphaErrorScale_deg, kAlphaOvershootScale_deg, m);
}

void score_climb_angle(const TestCondition& c, const std::shared_ptr<const GainSchedule>& gains,
                       LoopMetrics& m) {
  if (!c.max_turn_g) {
    return;
  }
  const double h0 = m_to_ft(c.trim.state.airframe.altitude_m);
  for (const bool climb : {true, false}) {
    if (!climb && h0 - kAltitudeChange_ft < kLowestTestAltitude_ft) {
      continue;
    }
    const DiveClimbSpec spec = climb_angle_test(h0, *c.max_turn_g, climb);
    const TestFlight f = fly_test(c.model, c.trim, spec, gains, false);
    if (!flew(f, m)) {
      continue;
    }
    const Trace& t = f.trace;
    add_pitch(score_pitch(t.gamma_deg, t.gamma_ref_deg, t, spec.normal_accel_max_g),
              kClimbAngleErrorScale_deg, kClimbAngleOvershootScale_deg, m);
    // Past the altitude the push-over levels at (Table 15's "tops 25 000 ±
    // 600 ft"): eq. 42's reference starts the push-over for it, and a loop
    // that lags γ_ref carries on climbing.
    const auto [low, high] = std::minmax_element(t.h_ft.begin(), t.h_ft.end());
    const double past_ft = climb ? *high - *spec.altitude_max_ft : *spec.altitude_min_ft - *low;
    m.cost += sq(std::max(0.0, past_ft) / kClimbAngleAltitudeScale_ft);
  }
}

// A loop's control and the response its reaction curve reads.
struct LoopSignals {
  const std::vector<double>* control;
  const std::vector<double>* response;
};

LoopSignals loop_signals(const Trace& t, TunedLoop loop) {
  switch (loop) {
    case TunedLoop::kVelocity:
      return {&t.throttle, &t.tas_mps};
    case TunedLoop::kAltitude:
      return {&t.stick_lon, &t.h_ft};
    case TunedLoop::kAlpha:
      return {&t.stick_lon, &t.alpha_deg};
    case TunedLoop::kClimbAngle:
      return {&t.stick_lon, &t.gamma_deg};
    case TunedLoop::kBank:
      break;
  }
  return {&t.stick_lat, &t.phi_deg};
}

// The loop's smallest margins over the condition's plants: the bank loop
// about the trim and the steady steep turn, the others about the trim
// (their tests are flown wings level, and in a turn the altitude stick is
// bounded by eq. 67's a_n limit).
void score_margins(const TestCondition& c, TunedLoop loop,
                   const std::array<double, kScheduledGainCount>& gains, const TuneOptions& options,
                   LoopMetrics& m) {
  if (std::find(kMarginLoops.begin(), kMarginLoops.end(), loop) == kMarginLoops.end()) {
    m.gain_margin_db = kNaN;  // not analysed (loop_margins.h)
    m.phase_margin_deg = kNaN;
    return;
  }
  m.gain_margin_db = std::numeric_limits<double>::infinity();
  m.phase_margin_deg = std::numeric_limits<double>::infinity();
  const std::size_t plants = loop == TunedLoop::kBank ? c.plants.size() : 1;
  for (std::size_t k = 0; k < std::min(plants, c.plants.size()); ++k) {
    const LoopMargin w = worst_loop_margin(c.plants[k], gains, loop,
                                           loop == TunedLoop::kBank ? kBankMarginMaxStick : 1.0);
    m.gain_margin_db = std::min(m.gain_margin_db, w.gain_margin_db);
    m.phase_margin_deg = std::min(m.phase_margin_deg, w.phase_margin_deg);
  }
  if (loop == TunedLoop::kBank && options.min_cell_bank_gain_margin_db > 0.0) {
    double cell = std::numeric_limits<double>::infinity();
    for (const LoopPlant& p : c.cell_plants) {
      cell = std::min(cell, worst_loop_margin(p, gains, loop).gain_margin_db);
    }
    m.cell_gain_margin_db = cell;
    m.cost +=
        sq(std::max(0.0, options.min_cell_bank_gain_margin_db - cell) / kCellGainMarginScale_db);
  }
  if (options.min_gain_margin_db > 0.0) {
    m.cost +=
        sq(std::max(0.0, options.min_gain_margin_db - m.gain_margin_db) / kGainMarginScale_db);
  }
  if (options.min_phase_margin_deg > 0.0) {
    m.cost += sq(std::max(0.0, options.min_phase_margin_deg - m.phase_margin_deg) /
                 kPhaseMarginScale_deg);
  }
}

}  // namespace

double bank_test_angle(const TestCondition& c, bool steep) {
  const double n = c.max_turn_g.value_or(1.0);
  if (!steep) {
    return n >= 1.2 ? 30.0 : 15.0;
  }
  return n >= 2.0 ? 60.0 : (n >= 1.5 ? 45.0 : 30.0);
}

double turbulence_activity(const TestCondition& c, TunedLoop loop,
                           const std::array<double, kScheduledGainCount>& gains,
                           const GainScheduleStructure& structure) {
  // The loop's own manoeuvre in the gusts: the bank capture flies the bank,
  // speed and altitude loops together; the α and γ loops fly only in theirs.
  const std::shared_ptr<const GainSchedule> schedule = constant_schedule(gains, structure);
  const double h0 = m_to_ft(c.trim.state.airframe.altitude_m);
  const TestFlight f =
      loop == TunedLoop::kAlpha
          ? fly_test(c.model, c.trim, alpha_doublet(alpha_test_change_deg(c)), schedule, true)
      : loop == TunedLoop::kClimbAngle
          ? fly_test(c.model, c.trim, climb_angle_test(h0, c.max_turn_g.value_or(1.0), true),
                     schedule, true)
          : fly_test(c.model, c.trim, bank_capture(bank_test_angle(c, false)), schedule, true);
  if (f.trace.t_s.size() < 2) {
    return kNaN;
  }
  const double dt = f.trace.t_s[1] - f.trace.t_s[0];
  return rms_rate(*loop_signals(f.trace, loop).control, dt);
}

LoopMetrics score_loop(const TestCondition& c, TunedLoop loop,
                       const std::array<double, kScheduledGainCount>& gains,
                       const TuneOptions& options, double table6_activity) {
  LoopMetrics m;
  const GainScheduleStructure& structure = options.structure;
  const double activity_limit = options.turbulence_activity_limit;
  const std::shared_ptr<const GainSchedule> schedule = constant_schedule(gains, structure);
  switch (loop) {
    case TunedLoop::kBank:
      score_bank(c, schedule, m);
      break;
    case TunedLoop::kVelocity:
      score_velocity(c, schedule, m);
      break;
    case TunedLoop::kAltitude:
      score_altitude(c, schedule, m);
      break;
    case TunedLoop::kAlpha:
      score_alpha(c, schedule, m);
      break;
    case TunedLoop::kClimbAngle:
      score_climb_angle(c, schedule, m);
      break;
  }
  if (activity_limit > 0.0 && table6_activity > 0.0) {
    m.turbulence_activity = turbulence_activity(c, loop, gains, structure);
    const double ratio = m.turbulence_activity / table6_activity;
    if (!finite(ratio)) {
      m.cost += kFailedTestCost;
    } else if (ratio > activity_limit) {
      m.cost += kTurbulencePenaltyWeight * sq(ratio - activity_limit);
    }
  }
  score_margins(c, loop, gains, options, m);
  return m;
}

ReactionCurve reaction_curve(const TestCondition& c, TunedLoop loop) {
  // The amplitudes the manoeuvres use: a 30° capture's lateral stick, a
  // speed change's lever move, a 2 g turn's aft stick (docs/tuning.md).
  ReactionCurve r;
  StepInput input = StepInput::kStickLat;
  double duration_s = 4.0;
  switch (loop) {
    case TunedLoop::kBank:
      input = StepInput::kStickLat;
      r.step = -0.1;
      break;
    case TunedLoop::kVelocity:
      input = StepInput::kThrottle;
      r.step = 1.0;
      duration_s = 20.0;
      break;
    case TunedLoop::kAltitude:
      input = StepInput::kStickLon;
      r.step = -0.02;
      duration_s = 6.0;
      break;
    case TunedLoop::kAlpha:
    case TunedLoop::kClimbAngle:
      // The same pull: its α response settles (a_m, g_m), its γ response
      // ramps like the altitude's.
      input = StepInput::kStickLon;
      r.step = -0.02;
      duration_s = 6.0;
      break;
  }
  const TestFlight f = fly_open_loop_step(c.model, c.trim, input, r.step, duration_s);
  const Trace& t = f.trace;
  if (t.t_s.size() < 3) {
    return r;
  }
  // The response in the loop's gain units: deg, m/s, m.
  std::vector<double> y = *loop_signals(t, loop).response;
  if (loop == TunedLoop::kAltitude) {
    for (double& h : y) {
      h = ft_to_m(h);
    }
  }
  const double dt = t.t_s[1] - t.t_s[0];
  const double y0 = y.front();
  std::size_t steepest = 1;
  double slope = 0.0;
  for (std::size_t i = 1; i < y.size(); ++i) {
    const double s = (y[i] - y[i - 1]) / dt;
    if (std::abs(s) > std::abs(slope)) {
      slope = s;
      steepest = i;
    }
  }
  const double step_time_s = t.t_s.front() + 1.0;
  const double t_slope = t.t_s[steepest] - 0.5 * dt;
  const double y_slope = 0.5 * (y[steepest] + y[steepest - 1]);
  r.magnitude = y.back() - y0;
  r.gain = loop == TunedLoop::kVelocity || loop == TunedLoop::kAlpha ? r.magnitude / r.step : kNaN;
  r.max_slope_per_s = slope;
  r.lag_s = std::max(dt, t_slope - (y_slope - y0) / slope - step_time_s);
  r.valid = f.completed && slope != 0.0 && finite(r.lag_s);
  if (r.valid) {
    // Z-N reaction curve (Table 5): R = a*/step per unit control.
    const double rate = slope / r.step;
    const double kp = 1.2 / (rate * r.lag_s);
    r.ziegler_nichols = {kp, kp / (2.0 * r.lag_s), kp * 0.5 * r.lag_s};
  }
  return r;
}

}  // namespace f111::tune_detail

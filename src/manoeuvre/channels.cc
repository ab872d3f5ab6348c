#include "channels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/manoeuvre/manoeuvre_design.h"

namespace f111::manoeuvre_detail {

Measured measure(const AircraftState& state, const AircraftDerivative& derivative) {
  const AirframeState& x = state.airframe;
  const AirframeState& rate = derivative.rates.airframe;
  Measured m;
  m.alpha_rad = x.alpha_rad;
  m.alpha_dot_radps = derivative.outputs.airframe.alpha_dot_radps;
  m.tas_mps = x.tas_mps;
  m.tas_dot_mps2 = derivative.outputs.airframe.tas_dot_mps2;
  m.altitude_m = x.altitude_m;
  m.climb_rate_mps = rate.altitude_m;
  m.gamma_rad = x.gammaw_rad;
  m.gamma_dot_radps = rate.gammaw_rad;
  m.bank_rad = x.phi_rad;
  m.bank_rate_radps = rate.phi_rad;
  m.track_heading_rad = x.psiw_rad;
  m.mach = derivative.outputs.mach;
  m.drag_N = derivative.outputs.airframe.aero_forces.drag_N;
  m.cos_gamma = derivative.outputs.airframe.trig.gammaw.c;
  m.cos_bank = derivative.outputs.airframe.trig.phi.c;
  return m;
}

namespace {

// The map's sampling within each valid lever zone: fine enough that the
// linear inverse is within a few hundredths of the lever of the table's
// own interpolation (the propulsion tables are linear between their lever
// breakpoints, which are whole lever positions).
constexpr double kThrustMapLeverStep = 0.25;

// The valid lever zones ([1, 5], [6, 7], ... [14, 15]) up to `upper_limit`.
std::vector<double> valid_lever_samples(double upper_limit) {
  std::vector<double> levers;
  double zone_bottom = kThrottleLeverMin;
  auto add_zone = [&](double bottom, double top) {
    top = std::min(top, upper_limit);
    for (double lever = bottom; lever < top; lever += kThrustMapLeverStep) {
      levers.push_back(lever);
    }
    if (top >= bottom) {
      levers.push_back(top);
    }
  };
  for (const double gap_bottom : kAfterburnerGapLowerEdges) {
    if (zone_bottom > upper_limit) {
      break;
    }
    add_zone(zone_bottom, gap_bottom);
    zone_bottom = gap_bottom + 1.0;
  }
  if (zone_bottom <= upper_limit) {
    add_zone(zone_bottom, kThrottleLeverMax);
  }
  return levers;
}

}  // namespace

ThrustLeverMap::ThrustLeverMap(const ManoeuvreStart& start, double upper_limit) {
  const Measured m0 = measure(start);
  AircraftScratch scratch;
  for (const double lever : valid_lever_samples(effective_throttle_upper_limit(upper_limit))) {
    const double thrust_N =
        start.model.database().propulsion(m0.altitude_m, m0.mach, lever, scratch.lookup).thrust_N;
    // A flat stretch has no inverse: its first lever stands for it.
    if (!thrusts_N_.empty() && !(thrust_N > thrusts_N_.back())) {
      continue;
    }
    levers_.push_back(lever);
    thrusts_N_.push_back(thrust_N);
  }
  start_thrust_N_ = std::clamp(start.derivative.outputs.propulsion.thrust_N, thrusts_N_.front(),
                               thrusts_N_.back());
  start_lever_ = lever_for_thrust(start_thrust_N_);
}

double ThrustLeverMap::lever_for_thrust(double thrust_N) const {
  if (thrusts_N_.size() < 2 || !(thrust_N > thrusts_N_.front())) {
    return levers_.front();
  }
  if (!(thrust_N < thrusts_N_.back())) {
    return levers_.back();
  }
  const auto upper = std::upper_bound(thrusts_N_.begin(), thrusts_N_.end(), thrust_N);
  const std::size_t i = static_cast<std::size_t>(upper - thrusts_N_.begin());
  const double fraction = (thrust_N - thrusts_N_[i - 1]) / (thrusts_N_[i] - thrusts_N_[i - 1]);
  return levers_[i - 1] + fraction * (levers_[i] - levers_[i - 1]);
}

double ThrustLeverMap::lever_increment(double thrust_increment_N) const {
  return lever_for_thrust(start_thrust_N_ + thrust_increment_N) - start_lever_;
}

double climb_thrust_increment_N(double mass_kg, double sin_gamma_ref, double sin_gamma_start) {
  return mass_kg * kGravity_mps2 * (sin_gamma_ref - sin_gamma_start);
}

ThrottleChannel::ThrottleChannel(double start_lever, PiecewiseLinear demand)
    : start_lever_(start_lever), demand_(std::move(demand)) {}

ThrottleChannel ThrottleChannel::speed_hold(const VelocityGains& gains, double start_lever,
                                            double upper_limit) {
  ThrottleChannel channel(start_lever, constant_profile(start_lever));
  channel.velocity_.emplace(gains, start_lever, upper_limit);
  return channel;
}

ThrottleChannel ThrottleChannel::held(double start_lever) {
  return ThrottleChannel(start_lever, constant_profile(start_lever));
}

ThrottleChannel ThrottleChannel::scripted(PiecewiseLinear demand, double start_lever,
                                          double upper_limit) {
  ThrottleChannel channel(start_lever, std::move(demand));
  channel.profile_.emplace(start_lever, upper_limit);
  return channel;
}

void ThrottleChannel::add_thrust_feedforward(ThrustLeverMap map) {
  thrust_feedforward_.emplace(std::move(map));
}

double ThrottleChannel::step(double time_s, double dt_s, double tas_ref_mps,
                             std::optional<double> tas_ref_rate, const Measured& measured,
                             double thrust_increment_N) {
  if (velocity_) {
    const double lever_feedforward =
        thrust_feedforward_ ? thrust_feedforward_->lever_increment(thrust_increment_N) : 0.0;
    return velocity_->step(
        {tas_ref_mps, measured.tas_mps, measured.tas_dot_mps2, tas_ref_rate, lever_feedforward},
        dt_s);
  }
  if (!profile_) {
    return start_lever_;
  }
  const double demand = demand_.value(time_s);
  // Until the scripted movement begins the lever stays where the start left
  // it, even inside an afterburner gap the profile would resolve.
  if (demand == start_lever_ && profile_->output() == start_lever_) {
    return start_lever_;
  }
  return profile_->step(demand, dt_s);
}

ThrustFeedforward::ThrustFeedforward(const ManoeuvreStart& start, ThrottleChannel& channel,
                                     bool enabled, double upper_limit) {
  if (!enabled || !channel.holds_speed()) {
    return;
  }
  channel.add_thrust_feedforward(ThrustLeverMap(start, upper_limit));
  active_ = true;
  mass_kg_ = start.state.airframe.mass_kg;
  const Measured m0 = measure(start);
  sin_gamma_start_ = std::sin(m0.gamma_rad);
  drag_start_N_ = m0.drag_N;
}

double ThrustFeedforward::climb_increment_N(double sin_gamma_ref, double drag_N) const {
  if (!active_) {
    return 0.0;
  }
  return climb_thrust_increment_N(mass_kg_, sin_gamma_ref, sin_gamma_start_) +
         (drag_N - drag_start_N_);
}

double ThrustFeedforward::level_increment_N(double tas_ref_rate_mps2, double drag_N) const {
  if (!active_) {
    return 0.0;
  }
  return mass_kg_ * tas_ref_rate_mps2 + (drag_N - drag_start_N_);
}

double throttle_upper_limit(const ThrottleSpec& spec) {
  return spec.upper_limit.value_or(kThrottleLeverMax);
}

ThrottleChannel make_throttle_channel(const ThrottleSpec& spec, const VelocityGains& gains,
                                      double start_lever) {
  const double limit = throttle_upper_limit(spec);
  switch (spec.mode) {
    case ThrottleMode::kConstantSpeed:
      return ThrottleChannel::speed_hold(gains, start_lever, limit);
    case ThrottleMode::kConstantThrottle:
      return ThrottleChannel::held(start_lever);
    case ThrottleMode::kStep:
    case ThrottleMode::kRamp:
      break;
  }
  const double change = spec.change.value_or(0.0);
  const double offset = throttle_offset(spec.change_mode, change, start_lever);
  // A step and a ramp are both a linear movement over t_rT; a step's rise
  // time is at least the lever's full-scale time (§4.3, docs/manoeuvres.md).
  return ThrottleChannel::scripted(ramp_and_hold_profile(spec.delay_s.value_or(0.0), start_lever,
                                                         offset, spec.rise_time_s.value_or(0.0)),
                                   start_lever, limit);
}

void start_bumpless(AlphaController& controller, double start_stick_lon, const Measured& m) {
  // δlon = Kαi I + Kαd α̇ at zero error.
  controller.reset(start_stick_lon -
                   controller.gains().alpha_rate_per_degps * rad_to_deg(m.alpha_dot_radps));
}

void start_bumpless(BankController& controller, double start_stick_lat, const Measured& m,
                    double bank_ref_rate_radps) {
  // δlat = Kφi I + Kφd (φ̇_ref - φ̇) at zero error.
  controller.reset(start_stick_lat - controller.gains().derivative_per_degps *
                                         rad_to_deg(bank_ref_rate_radps - m.bank_rate_radps));
}

void start_bumpless(ClimbAngleController& controller, double start_stick_lon) {
  // The stick filter at rest at the start stick makes the first output
  // exactly that (eq. 18 reads past inputs only).
  controller.reset(start_stick_lon);
}

AlphaControllerInput alpha_input(double alpha_ref_rad, const Measured& m) {
  return {alpha_ref_rad, m.alpha_rad, m.alpha_dot_radps};
}

AltitudeControllerInput altitude_input(double altitude_ref_m, std::optional<double> rate_ref_mps,
                                       double bank_ref_rad, const Measured& m) {
  return {altitude_ref_m, m.altitude_m, m.climb_rate_mps, m.gamma_rad,
          bank_ref_rad,   rate_ref_mps, m.tas_mps};
}

BankControllerInput bank_input(double bank_ref_rad, std::optional<double> rate_ref_radps,
                               const Measured& m) {
  return {bank_ref_rad, m.bank_rad, m.bank_rate_radps, rate_ref_radps};
}

ClimbAngleControllerInput climb_angle_input(double gamma_ref_rad, const Measured& m) {
  return {gamma_ref_rad, m.gamma_rad, m.gamma_dot_radps};
}

TurnMeasurement turn_measurement(const Measured& m) {
  return {m.track_heading_rad, m.bank_rad, m.tas_mps};
}

double direction_sign(TurnDirection direction) {
  return direction == TurnDirection::kRight ? 1.0 : -1.0;
}

double steady_bank_rad(TurnSpecification specification, const std::optional<double>& bank_deg,
                       const std::optional<double>& normal_accel_g) {
  return specification == TurnSpecification::kBankAngle
             ? deg_to_rad(bank_deg.value_or(0.0))
             : level_turn_bank_rad(normal_accel_g.value_or(1.0));
}

void GeneratorBase::record_start(const ManoeuvreStart& start) {
  if (!(start.dt_s > 0.0) || !std::isfinite(start.dt_s)) {
    throw InputError({fmt::format("manoeuvre {}", type_), "dt_s", fmt::format("{}", start.dt_s),
                      "a finite step > 0 s", ""});
  }
  start_inputs_ = start.inputs;
  gains_ = start.gains;
  start_measured_ = measure(start);
  if (!(start_measured_.tas_mps > 0.0)) {
    throw InputError({fmt::format("manoeuvre {}", type_), "tas_mps",
                      fmt::format("{}", start_measured_.tas_mps), "> 0 m/s at the start", ""});
  }
  started_ = true;
}

void GeneratorBase::require_started() const {
  if (!started_) {
    throw ComputationError(fmt::format("manoeuvre {}: step() before start()", type_));
  }
}

}  // namespace f111::manoeuvre_detail

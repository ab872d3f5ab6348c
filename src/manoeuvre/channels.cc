#include "channels.h"

#include <fmt/format.h>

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
  m.cos_gamma = derivative.outputs.airframe.trig.gammaw.c;
  m.cos_bank = derivative.outputs.airframe.trig.phi.c;
  return m;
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

double ThrottleChannel::step(double time_s, double dt_s, double tas_ref_mps,
                             std::optional<double> tas_ref_rate, const Measured& measured) {
  if (velocity_) {
    return velocity_->step({tas_ref_mps, measured.tas_mps, measured.tas_dot_mps2, tas_ref_rate},
                           dt_s);
  }
  if (!profile_) return start_lever_;
  const double demand = demand_.value(time_s);
  // Until the scripted movement begins the lever stays where the start left
  // it, even inside an afterburner gap the profile would resolve.
  if (demand == start_lever_ && profile_->output() == start_lever_) return start_lever_;
  return profile_->step(demand, dt_s);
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

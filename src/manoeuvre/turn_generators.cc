// Manoeuvres 5, 6 and 10 (report §4.5, §4.6, §4.10): the level turns and
// the hook turn. Speed is held by the velocity controller, the bank by the
// bank controller; altitude by the altitude controller except in the α
// turn, whose altitude is open loop (Table 7).

#include <cmath>
#include <optional>
#include <string>

#include "channels.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/normal_accel_control.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/manoeuvre_design.h"
#include "f111/manoeuvre/reference_filters.h"

namespace f111 {
namespace {

using manoeuvre_detail::direction_sign;
using manoeuvre_detail::GeneratorBase;
using manoeuvre_detail::Measured;
using manoeuvre_detail::steady_bank_rad;
using manoeuvre_detail::ThrottleChannel;

// Manoeuvres 5 and 10: altitude and speed held at the start's by the
// altitude and velocity controllers, the bank controller on a turn
// reference.
class HeldAltitudeTurn : public GeneratorBase {
 protected:
  using GeneratorBase::GeneratorBase;

  // Records the start and starts the three channels.
  void start_channels(const ManoeuvreStart& start) {
    record_start(start);
    altitude_.emplace(start.gains.altitude);
    bank_.emplace(start.gains.bank);
    manoeuvre_detail::start_bumpless(*bank_, start.inputs.stick_lat, start_measured(), 0.0);
    throttle_.emplace(ThrottleChannel::speed_hold(start.gains.velocity, start.inputs.throttle_lever,
                                                  kThrottleLeverMax));
    turn_thrust_ = manoeuvre_detail::ThrustFeedforward(
        start, *throttle_, start.gains.velocity.turn_thrust_feedforward, kThrottleLeverMax);
  }

  // The start controls with the channels' commands for [t, t + dt), and
  // their references.
  ManoeuvreCommand fly(const ManoeuvreContext& c, const Measured& m, double bank_ref_rad,
                       std::optional<double> bank_rate_radps) {
    const Measured& m0 = start_measured();
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lon =
        altitude_->step(manoeuvre_detail::altitude_input(m0.altitude_m, 0.0, bank_ref_rad, m),
                        c.dt_s, turn_stick_bounds(bank_ref_rad, m));
    command.inputs.stick_lat =
        bank_->step(manoeuvre_detail::bank_input(bank_ref_rad, bank_rate_radps, m), c.dt_s);
    // The turn's induced drag, fed forward as it builds (the reference
    // speed is constant: no acceleration term).
    command.inputs.throttle_lever = throttle_->step(c.time_s, c.dt_s, m0.tas_mps, 0.0, m,
                                                    turn_thrust_.level_increment_N(0.0, m.drag_N));
    command.references.altitude_m = m0.altitude_m;
    command.references.phi_rad = bank_ref_rad;
    command.references.tas_mps = m0.tas_mps;
    return command;
  }

 public:
  ManoeuvreAxes flown_axes() const override {
    return manoeuvre_detail::axes_of(bank_.has_value(), throttle_);
  }

 private:
  // AltitudeGains::turn_normal_accel_margin_g: eq. 67's bound at the
  // reference bank's level-turn load factor plus the margin; none when 0.
  StickLonBounds turn_stick_bounds(double bank_ref_rad, const Measured& m) const {
    const double margin_g = altitude_->gains().turn_normal_accel_margin_g;
    if (!(margin_g > 0.0)) return {};
    return normal_accel_upper_limit_bounds(altitude_bank_compensation(bank_ref_rad) + margin_g,
                                           m.gamma_rad, m.bank_rad, m.tas_mps);
  }

  std::optional<AltitudeController> altitude_;
  std::optional<BankController> bank_;
  std::optional<ThrottleChannel> throttle_;
  manoeuvre_detail::ThrustFeedforward turn_thrust_;
};

// Manoeuvre 5: a level turn at φ_ss, ended by a heading change (with the
// heading reference and eq. 35) or after t_ss.
class LevelTurn final : public HeldAltitudeTurn {
 public:
  LevelTurn(const LevelTurnSpec& spec, const TurnOptions& options)
      : HeldAltitudeTurn("level_turn", spec.duration_s), spec_(spec), options_(options) {}

  void start(const ManoeuvreStart& start) override {
    start_channels(start);
    const Measured& m0 = start_measured();
    turn_.emplace(manoeuvre_detail::level_turn_reference_spec(spec_, options_.heading_integrand),
                  m0.bank_rad, m0.track_heading_rad);
    turn_->begin(spec_.delay_s);
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const TurnReferenceOutput turn =
        turn_->step(c.time_s, c.dt_s, manoeuvre_detail::turn_measurement(m));
    ManoeuvreCommand command = fly(c, m, turn.bank_rad, turn.bank_rate_radps);
    if (turn.heading_rad) command.references.heading_rad = *turn.heading_rad;
    if (spec_.specification == TurnSpecification::kNormalAccel) {
      command.references.normal_accel_g = level_turn_normal_accel_g(turn.filtered_bank_rad);
    }
    return command;
  }

  std::unique_ptr<Manoeuvre> clone() const override { return std::make_unique<LevelTurn>(*this); }

 private:
  LevelTurnSpec spec_;
  TurnOptions options_;
  std::optional<TurnReference> turn_;
};

// Manoeuvre 6: α̃_ref a trapezoid (rise t_r, hold t_h, fall t_f) through
// eq. 26; the bank reference from eq. 36; altitude open loop.
class AlphaTurn final : public GeneratorBase {
 public:
  explicit AlphaTurn(const AlphaTurnSpec& spec)
      : GeneratorBase("alpha_turn", spec.duration_s),
        spec_(spec),
        preliminary_(constant_profile(0.0)),
        alpha_filter_(kAlphaReferenceCorner_radps) {}

  void start(const ManoeuvreStart& start) override {
    record_start(start);
    const Measured& m0 = start_measured();
    if (!(m0.alpha_rad > 0.0)) {
      throw InputError({"manoeuvre alpha_turn", "start alpha_deg",
                        std::to_string(rad_to_deg(m0.alpha_rad)), "> 0",
                        "eq. 36 divides by the angle of attack at the start"});
    }
    preliminary_ =
        trapezoid_profile(spec_.delay_s, m0.alpha_rad, deg_to_rad(spec_.alpha_change_deg),
                          spec_.rise_time_s, spec_.hold_s, spec_.fall_time_s);
    alpha_filter_.reset(m0.alpha_rad);
    alpha_.emplace(start.gains.alpha);
    manoeuvre_detail::start_bumpless(*alpha_, start.inputs.stick_lon, m0);
    bank_.emplace(start.gains.bank);
    manoeuvre_detail::start_bumpless(*bank_, start.inputs.stick_lat, m0, 0.0);
    throttle_.emplace(ThrottleChannel::speed_hold(start.gains.velocity, start.inputs.throttle_lever,
                                                  kThrottleLeverMax));
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const Measured& m0 = start_measured();
    const double alpha_ref = alpha_filter_.step(preliminary_.value(c.time_s), c.dt_s);  // eq. 26
    const double bank_ref =
        direction_sign(spec_.direction) * alpha_turn_bank_rad(m0.alpha_rad, alpha_ref);  // eq. 36
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lon = alpha_->step(manoeuvre_detail::alpha_input(alpha_ref, m), c.dt_s);
    // A bank reference that starts from wings level; its rate by differencing.
    command.inputs.stick_lat =
        bank_->step(manoeuvre_detail::bank_input(bank_ref, std::nullopt, m), c.dt_s);
    command.inputs.throttle_lever = throttle_->step(c.time_s, c.dt_s, m0.tas_mps, 0.0, m);
    command.references.alpha_rad = alpha_ref;
    command.references.phi_rad = bank_ref;
    command.references.tas_mps = m0.tas_mps;
    return command;
  }

  ManoeuvreAxes flown_axes() const override {
    return manoeuvre_detail::axes_of(bank_.has_value(), throttle_);
  }
  std::unique_ptr<Manoeuvre> clone() const override { return std::make_unique<AlphaTurn>(*this); }

 private:
  AlphaTurnSpec spec_;
  PiecewiseLinear preliminary_;
  FirstOrderLag alpha_filter_;
  std::optional<AlphaController> alpha_;
  std::optional<BankController> bank_;
  std::optional<ThrottleChannel> throttle_;
};

// Manoeuvre 10: 90° one way, 270° the other, at φ_ss; altitude and speed
// held.
class HookTurn final : public HeldAltitudeTurn {
 public:
  explicit HookTurn(const HookTurnSpec& spec)
      : HeldAltitudeTurn("hook_turn", spec.duration_s), spec_(spec) {}

  void start(const ManoeuvreStart& start) override {
    start_channels(start);
    const Measured& m0 = start_measured();
    turn_.emplace(direction_sign(spec_.direction),
                  steady_bank_rad(spec_.specification, spec_.bank_deg, spec_.normal_accel_g),
                  m0.bank_rad, m0.track_heading_rad, spec_.delay_s);
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const ReferenceSample bank = turn_->step(c.time_s, c.dt_s, m.track_heading_rad);
    ManoeuvreCommand command = fly(c, m, bank.value, bank.rate);
    if (spec_.specification == TurnSpecification::kNormalAccel) {
      command.references.normal_accel_g = level_turn_normal_accel_g(bank.value);
    }
    return command;
  }

  std::unique_ptr<Manoeuvre> clone() const override { return std::make_unique<HookTurn>(*this); }

 private:
  HookTurnSpec spec_;
  std::optional<HookTurnReference> turn_;
};

}  // namespace

std::unique_ptr<Manoeuvre> make_level_turn(const LevelTurnSpec& spec, const TurnOptions& options) {
  return std::make_unique<LevelTurn>(spec, options);
}

std::unique_ptr<Manoeuvre> make_alpha_turn(const AlphaTurnSpec& spec) {
  return std::make_unique<AlphaTurn>(spec);
}

std::unique_ptr<Manoeuvre> make_hook_turn(const HookTurnSpec& spec) {
  return std::make_unique<HookTurn>(spec);
}

}  // namespace f111

// Manoeuvres 1 and 2 (report §4.1, §4.2): level flight at the start
// altitude with a throttle pulse, or with a filtered speed profile.

#include <optional>

#include "channels.h"
#include "f111/fcs/fcs_config.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/reference_filters.h"

namespace f111 {
namespace {

using manoeuvre_detail::GeneratorBase;
using manoeuvre_detail::Measured;
using manoeuvre_detail::ThrottleChannel;

// Manoeuvre 1: the lever moves by ΔδT at t0, is held for t_h and returns;
// the altitude controller holds h0 (Table 7: h only).
class ThrottleStep final : public GeneratorBase {
 public:
  explicit ThrottleStep(const ThrottleStepSpec& spec)
      : GeneratorBase("throttle_step", spec.duration_s), spec_(spec) {}

  void start(const ManoeuvreStart& start) override {
    record_start(start);
    const double lever0 = start.inputs.throttle_lever;
    const double offset = throttle_offset(spec_.change_mode, spec_.throttle_change, lever0);
    // A step up at t0 and back at t0 + t_h; the profile's rate limit shapes
    // the lever's travel (§2.2.5).
    throttle_.emplace(ThrottleChannel::scripted(
        trapezoid_profile(spec_.delay_s, lever0, offset, 0.0, spec_.hold_s, 0.0), lever0,
        kThrottleLeverMax));
    altitude_.emplace(start.gains.altitude);
    altitude_ref_m_ = start_measured().altitude_m;
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lon =
        altitude_->step(manoeuvre_detail::altitude_input(altitude_ref_m_, 0.0, 0.0, m), c.dt_s);
    command.inputs.throttle_lever = throttle_->step(c.time_s, c.dt_s, m.tas_mps, std::nullopt, m);
    command.references.altitude_m = altitude_ref_m_;
    return command;
  }

  ManoeuvreAxes flown_axes() const override { return manoeuvre_detail::axes_of(false, throttle_); }
  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<ThrottleStep>(*this);
  }

 private:
  ThrottleStepSpec spec_;
  std::optional<ThrottleChannel> throttle_;
  std::optional<AltitudeController> altitude_;
  double altitude_ref_m_ = 0.0;
};

// Manoeuvre 2: Ṽ_ref ramps to V0 (1 + ΔV/100) and back (or one way), is
// filtered by eq. 22, and the velocity controller tracks it while the
// altitude controller holds h0.
class AccelDecel final : public GeneratorBase {
 public:
  explicit AccelDecel(const AccelDecelSpec& spec)
      : GeneratorBase("accel_decel", spec.duration_s),
        spec_(spec),
        preliminary_(constant_profile(0.0)),
        speed_filter_(kSpeedReferenceCorner_radps) {}

  void start(const ManoeuvreStart& start) override {
    record_start(start);
    const double v0 = start_measured().tas_mps;
    const double offset = v0 * spec_.speed_change_pct / 100.0;
    // "The ramp up and ramp down segments are of equal duration" (§4.2); the
    // one-way change ramps over all of t_h (docs/manoeuvres.md).
    preliminary_ = spec_.profile == SpeedChangeProfile::kAccelDecel
                       ? trapezoid_profile(spec_.delay_s, v0, offset, 0.5 * spec_.change_duration_s,
                                           0.0, 0.5 * spec_.change_duration_s)
                       : ramp_and_hold_profile(spec_.delay_s, v0, offset, spec_.change_duration_s);
    speed_filter_.reset(v0);
    throttle_.emplace(ThrottleChannel::speed_hold(start.gains.velocity, start.inputs.throttle_lever,
                                                  kThrottleLeverMax));
    speed_thrust_ = manoeuvre_detail::ThrustFeedforward(
        start, *throttle_, start.gains.velocity.speed_change_thrust_feedforward, kThrottleLeverMax);
    altitude_.emplace(start.gains.altitude);
    altitude_ref_m_ = start_measured().altitude_m;
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const double tas_ref = speed_filter_.step(preliminary_.value(c.time_s), c.dt_s);  // eq. 23
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lon =
        altitude_->step(manoeuvre_detail::altitude_input(altitude_ref_m_, 0.0, 0.0, m), c.dt_s);
    // V̇_ref an engine lag ahead: eq. 23's V̈_ref = ω (V̇_p − V̇_ref), exact
    // for the ramp's slope V̇_p.
    const double ref_accel_mps2 =
        kSpeedReferenceCorner_radps * (preliminary_.rate(c.time_s) - speed_filter_.rate());
    const double led_rate_mps2 = speed_filter_.rate() + kEngineTimeConstant_s * ref_accel_mps2;
    command.inputs.throttle_lever =
        throttle_->step(c.time_s, c.dt_s, tas_ref, speed_filter_.rate(), m,
                        speed_thrust_.level_increment_N(led_rate_mps2, m.drag_N));
    command.references.altitude_m = altitude_ref_m_;
    command.references.tas_mps = tas_ref;
    return command;
  }

  ManoeuvreAxes flown_axes() const override { return manoeuvre_detail::axes_of(false, throttle_); }
  std::unique_ptr<Manoeuvre> clone() const override { return std::make_unique<AccelDecel>(*this); }

 private:
  AccelDecelSpec spec_;
  PiecewiseLinear preliminary_;
  FirstOrderLag speed_filter_;
  std::optional<ThrottleChannel> throttle_;
  manoeuvre_detail::ThrustFeedforward speed_thrust_;
  std::optional<AltitudeController> altitude_;
  double altitude_ref_m_ = 0.0;
};

}  // namespace

std::unique_ptr<Manoeuvre> make_throttle_step(const ThrottleStepSpec& spec) {
  return std::make_unique<ThrottleStep>(spec);
}

std::unique_ptr<Manoeuvre> make_accel_decel(const AccelDecelSpec& spec) {
  return std::make_unique<AccelDecel>(spec);
}

}  // namespace f111

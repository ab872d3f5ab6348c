// Manoeuvres 3 and 4 (report §4.3, §4.4): the push-over/pull-up ramp
// doublet and its one-sided half, flown by the angle of attack controller
// on the filtered α reference of eqs. 24, 26 and 27, with the eq. 25 stick
// limits when the manoeuvre is given in normal acceleration.

#include <algorithm>
#include <optional>

#include "channels.h"
#include "f111/common/units.h"
#include "f111/control/normal_accel_control.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/reference_filters.h"

namespace f111 {
namespace {

using manoeuvre_detail::GeneratorBase;
using manoeuvre_detail::Measured;
using manoeuvre_detail::ThrottleChannel;

enum class PitchShape { kDoublet, kPulse };

// The parameters manoeuvres 3 and 4 share.
struct PitchParameters {
  ThrottleSpec throttle;
  PitchSpecification specification = PitchSpecification::kAlphaChange;
  double offset = 0.0;  // Δα (rad) or a_n,lim - 1 (g)
  double rate = 0.0;    // rad/s or g/s
  double zero_lift_alpha_rad = 0.0;
  double hold_s = 0.0;
  double delay_s = 0.0;
};

template <class Spec>
PitchParameters pitch_parameters(const Spec& spec) {
  PitchParameters p;
  p.throttle = spec.throttle;
  p.specification = spec.specification;
  if (spec.specification == PitchSpecification::kAlphaChange) {
    p.offset = deg_to_rad(spec.alpha_change_deg.value_or(0.0));
    p.rate = deg_to_rad(spec.alpha_rate_degps.value_or(1.0));
  } else {
    p.offset = spec.normal_accel_limit_g.value_or(1.0) - 1.0;
    p.rate = spec.normal_accel_rate_gps.value_or(1.0);
  }
  p.zero_lift_alpha_rad = deg_to_rad(spec.zero_lift_alpha_deg);
  p.hold_s = spec.hold_s;
  p.delay_s = spec.delay_s;
  return p;
}

class PitchManoeuvre final : public GeneratorBase {
 public:
  PitchManoeuvre(std::string_view type, double duration_s, PitchShape shape,
                 const PitchParameters& parameters)
      : GeneratorBase(type, duration_s),
        shape_(shape),
        parameters_(parameters),
        preliminary_(constant_profile(0.0)),
        alpha_filter_(kAlphaReferenceCorner_radps) {}

  void start(const ManoeuvreStart& start) override {
    record_start(start);
    const Measured& m0 = start_measured();
    const double base = by_alpha() ? m0.alpha_rad : 1.0;
    preliminary_ = shape_ == PitchShape::kDoublet
                       ? ramp_doublet_profile(parameters_.delay_s, base, parameters_.offset,
                                              parameters_.rate, parameters_.hold_s)
                       : ramp_pulse_profile(parameters_.delay_s, base, parameters_.offset,
                                            parameters_.rate, parameters_.hold_s);
    alpha_filter_.reset(m0.alpha_rad);
    alpha_.emplace(start.gains.alpha);
    manoeuvre_detail::start_bumpless(*alpha_, start.inputs.stick_lon, m0);
    throttle_.emplace(manoeuvre_detail::make_throttle_channel(
        parameters_.throttle, start.gains.velocity, start.inputs.throttle_lever));
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const Measured& m0 = start_measured();
    const double preliminary = preliminary_.value(c.time_s);
    // Eq. 24 (eq. 21 with α_zl): the α for the a_n reference, corrected
    // for the lift lost or gained with speed.
    const double alpha_preliminary =
        by_alpha()
            ? preliminary
            : alpha_reference_for_normal_accel(preliminary, m.tas_mps, m0.tas_mps, m0.alpha_rad,
                                               parameters_.zero_lift_alpha_rad);
    const double alpha_ref = alpha_filter_.step(alpha_preliminary, c.dt_s);  // eqs. 26, 27
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lon =
        alpha_->step(manoeuvre_detail::alpha_input(alpha_ref, m), c.dt_s, stick_bounds(m));
    command.inputs.throttle_lever = throttle_->step(c.time_s, c.dt_s, m0.tas_mps, 0.0, m);
    command.references.alpha_rad = alpha_ref;
    if (!by_alpha()) command.references.normal_accel_g = preliminary;
    if (throttle_->holds_speed()) command.references.tas_mps = m0.tas_mps;
    return command;
  }

  ManoeuvreAxes flown_axes() const override { return manoeuvre_detail::axes_of(false, throttle_); }
  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<PitchManoeuvre>(*this);
  }

 private:
  bool by_alpha() const { return parameters_.specification == PitchSpecification::kAlphaChange; }

  // Eq. 25 for the a_n extremes of the manoeuvre: both for the doublet
  // (a_n,lim and 2 - a_n,lim), the one reached for the pulse. None for a
  // manoeuvre given in α, which names no normal acceleration.
  StickLonBounds stick_bounds(const Measured& m) const {
    if (by_alpha()) return {};
    const double limit_g = 1.0 + parameters_.offset;
    if (shape_ == PitchShape::kDoublet) {
      const double mirror_g = 1.0 - parameters_.offset;
      return normal_accel_stick_bounds(std::min(limit_g, mirror_g), std::max(limit_g, mirror_g),
                                       m.gamma_rad, 0.0, m.tas_mps);
    }
    const double stick_limit = pull_up_stick_limit(limit_g, m.gamma_rad, m.tas_mps);
    StickLonBounds bounds;
    if (limit_g > 1.0) {
      bounds.lower = stick_limit;
    } else {
      bounds.upper = stick_limit;
    }
    return bounds;
  }

  PitchShape shape_;
  PitchParameters parameters_;
  PiecewiseLinear preliminary_;
  FirstOrderLag alpha_filter_;
  std::optional<AlphaController> alpha_;
  std::optional<ThrottleChannel> throttle_;
};

}  // namespace

std::unique_ptr<Manoeuvre> make_pushover_pullup(const PushOverPullUpSpec& spec) {
  return std::make_unique<PitchManoeuvre>("pushover_pullup", spec.duration_s, PitchShape::kDoublet,
                                          pitch_parameters(spec));
}

std::unique_ptr<Manoeuvre> make_pullup(const PullUpSpec& spec) {
  return std::make_unique<PitchManoeuvre>("pullup", spec.duration_s, PitchShape::kPulse,
                                          pitch_parameters(spec));
}

}  // namespace f111

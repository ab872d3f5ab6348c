// Manoeuvres 7, 8 and 9 (report §4.7–4.9): the altitude change (and turn)
// on a critically damped altitude reference whose ωn is the smaller of the
// normal-acceleration and excess-thrust contenders (eqs. 37–41), and the
// dive and climb on the climb-angle reference of eqs. 42–46. All bound the
// stick by the normal-acceleration limits (eq. 25; eq. 47 when banked).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "channels.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/normal_accel_control.h"
#include "f111/fcs/fcs_config.h"
#include "f111/manoeuvre/dive_climb_reference.h"
#include "f111/manoeuvre/generators.h"
#include "f111/manoeuvre/manoeuvre_design.h"
#include "f111/manoeuvre/reference_filters.h"

namespace f111 {
namespace {

using manoeuvre_detail::GeneratorBase;
using manoeuvre_detail::Measured;
using manoeuvre_detail::ThrottleChannel;

// The turn of manoeuvre 9, as given.
struct TurnPart {
  double turn_start_altitude_m = 0.0;  // h0, relative, signed as Δh
  TurnReferenceSpec reference;
};

struct AltitudeChangeParameters {
  std::string_view type;
  double duration_s = 0.0;
  double altitude_change_m = 0.0;
  double normal_accel_max_g = 4.0;
  double normal_accel_min_g = 0.0;
  ThrottleSpec throttle;
  double delay_s = 0.0;
  double k_an = kDefaultNormalAccelFactor;
  std::optional<double> k_t;
  std::optional<TurnPart> turn;
};

// Manoeuvres 7 and 9: h̃_ref steps by Δh at t0 and eq. 37 smooths it. The
// turn of 9 starts when the altitude has changed by h0 and then follows the
// level turn's references (§4.5).
class AltitudeChange final : public GeneratorBase {
 public:
  explicit AltitudeChange(const AltitudeChangeParameters& p)
      : GeneratorBase(p.type, p.duration_s), p_(p), altitude_filter_(1.0) {}

  void start(const ManoeuvreStart& start) override {
    record_start(start);
    const Measured& m0 = start_measured();
    require_above_ground(m0.altitude_m);
    design_ =
        design_altitude_filter({p_.altitude_change_m, p_.normal_accel_max_g, p_.normal_accel_min_g,
                                p_.k_an, p_.k_t, p_.throttle.mode == ThrottleMode::kConstantSpeed,
                                manoeuvre_detail::throttle_upper_limit(p_.throttle)},
                               start);
    altitude_filter_.set_natural_frequency(design_.natural_frequency_radps);
    altitude_filter_.reset(m0.altitude_m);
    altitude_.emplace(start.gains.altitude);
    throttle_.emplace(manoeuvre_detail::make_throttle_channel(p_.throttle, start.gains.velocity,
                                                              start.inputs.throttle_lever));
    climb_thrust_ = manoeuvre_detail::ThrustFeedforward(
        start, *throttle_, start.gains.velocity.climb_thrust_feedforward,
        manoeuvre_detail::throttle_upper_limit(p_.throttle));
    if (p_.turn) {
      turn_.emplace(p_.turn->reference, m0.bank_rad, m0.track_heading_rad);
      bank_.emplace(start.gains.bank);
      manoeuvre_detail::start_bumpless(*bank_, start.inputs.stick_lat, m0, 0.0);
    }
  }

  // A target altitude below the ground is no manoeuvre: refused at the
  // start, naming the change and the start altitude, rather than flown
  // into the ground as "ground contact".
  void require_above_ground(double start_altitude_m) const {
    if (start_altitude_m + p_.altitude_change_m >= 0.0) return;
    throw InputError({"manoeuvre " + std::string(p_.type), "altitude_change_ft",
                      fmt::format("{:g}", m_to_ft(p_.altitude_change_m)),
                      fmt::format("at least {:.0f} ft: the start altitude {:.0f} ft down to the "
                                  "ground",
                                  -m_to_ft(start_altitude_m), m_to_ft(start_altitude_m)),
                      "the target altitude is below the ground"});
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const Measured& m0 = start_measured();
    const double preliminary =
        m0.altitude_m + (c.time_s >= p_.delay_s ? p_.altitude_change_m : 0.0);
    const ReferenceSample altitude_ref = altitude_filter_.step(preliminary, c.dt_s);  // eq. 37
    ManoeuvreCommand command{start_inputs(), {}};
    double bank_ref = 0.0;
    double cos_bank_for_limit = 1.0;  // cos 0: wings level until the turn
    if (turn_) {
      const double climbed_m =
          std::copysign(1.0, p_.altitude_change_m) * (m.altitude_m - m0.altitude_m);
      if (!turn_->begun() && climbed_m >= std::abs(p_.turn->turn_start_altitude_m)) {
        turn_->begin(c.time_s);
      }
      const TurnReferenceOutput turn =
          turn_->step(c.time_s, c.dt_s, manoeuvre_detail::turn_measurement(m));
      bank_ref = turn.bank_rad;
      cos_bank_for_limit = m.cos_bank;  // eq. 47: the aircraft's bank
      command.inputs.stick_lat =
          bank_->step(manoeuvre_detail::bank_input(bank_ref, turn.bank_rate_radps, m), c.dt_s);
      command.references.phi_rad = bank_ref;
      if (turn.heading_rad) command.references.heading_rad = *turn.heading_rad;
    }
    // Eqs. 25 / 47: the stick that would settle at a_n,max and a_n,min
    // (with the limit feedback, at limits moved by the measured shortfall).
    const double feedback = gains().altitude.normal_accel_limit_feedback;
    const double normal_accel_g = c.derivative.outputs.airframe.normal_accel_g;
    const StickLonBounds bounds = normal_accel_stick_bounds(
        p_.normal_accel_min_g + feedback * (p_.normal_accel_min_g - normal_accel_g),
        p_.normal_accel_max_g + feedback * (p_.normal_accel_max_g - normal_accel_g),
        steady_stick_condition(m.cos_gamma, cos_bank_for_limit, m.tas_mps));
    command.inputs.stick_lon = altitude_->step(
        manoeuvre_detail::altitude_input(altitude_ref.value, altitude_ref.rate, bank_ref, m),
        c.dt_s, bounds);
    command.inputs.throttle_lever = throttle_->step(
        c.time_s, c.dt_s, m0.tas_mps, 0.0, m,
        climb_thrust_.climb_increment_N(led_climb_sine(altitude_ref, preliminary, m0), m.drag_N));
    command.references.altitude_m = altitude_ref.value;
    if (throttle_->holds_speed()) command.references.tas_mps = m0.tas_mps;
    return command;
  }

  ManoeuvreAxes flown_axes() const override {
    return manoeuvre_detail::axes_of(bank_.has_value(), throttle_);
  }
  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<AltitudeChange>(*this);
  }

 private:
  // sin γ_ref a engine lag ahead, (ḣ_ref + τ ḧ_ref) / V0: eq. 37's
  // reference acceleration is exact from the filter's state and input,
  // ḧ = ωn² (h̃_ref − h_ref) − 2 ωn ḣ_ref.
  double led_climb_sine(const ReferenceSample& altitude_ref, double preliminary_m,
                        const manoeuvre_detail::Measured& m0) const {
    const double wn = design_.natural_frequency_radps;
    const double accel_mps2 =
        wn * wn * (preliminary_m - altitude_ref.value) - 2.0 * wn * altitude_ref.rate;
    const double rate_mps = altitude_ref.rate + kEngineTimeConstant_s * accel_mps2;
    return std::clamp(rate_mps / m0.tas_mps, -1.0, 1.0);
  }

  AltitudeChangeParameters p_;
  AltitudeFilterDesign design_;
  CriticallyDampedFilter altitude_filter_;
  std::optional<AltitudeController> altitude_;
  std::optional<ThrottleChannel> throttle_;
  manoeuvre_detail::ThrustFeedforward climb_thrust_;
  std::optional<TurnReference> turn_;
  std::optional<BankController> bank_;
};

// Manoeuvre 8: the climb angle controller on eq. 42's reference.
class DiveClimb final : public GeneratorBase {
 public:
  explicit DiveClimb(const DiveClimbSpec& spec)
      : GeneratorBase("dive_climb", spec.duration_s), spec_(spec) {}

  void start(const ManoeuvreStart& start) override {
    record_start(start);
    const Measured& m0 = start_measured();
    const DiveClimbPlan plan = make_plan();
    require_reachable(plan, m0.altitude_m);
    reference_.emplace(plan, m0.gamma_rad);
    climb_.emplace(start.gains.climb_angle);
    manoeuvre_detail::start_bumpless(*climb_, start.inputs.stick_lon);
    throttle_.emplace(manoeuvre_detail::make_throttle_channel(spec_.throttle, start.gains.velocity,
                                                              start.inputs.throttle_lever));
    climb_thrust_ = manoeuvre_detail::ThrustFeedforward(
        start, *throttle_, start.gains.velocity.climb_thrust_feedforward,
        manoeuvre_detail::throttle_upper_limit(spec_.throttle));
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const Measured& m0 = start_measured();
    const ReferenceSample gamma_ref = reference_->step(c.time_s, c.dt_s, m.altitude_m, m.tas_mps);
    const StickLonBounds bounds = normal_accel_stick_bounds(
        spec_.normal_accel_min_g, spec_.normal_accel_max_g,
        steady_stick_condition(m.cos_gamma, 1.0, m.tas_mps));  // eq. 25, wings level
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lon =
        climb_->step(manoeuvre_detail::climb_angle_input(gamma_ref.value, m), c.dt_s, bounds);
    // sin γ_ref an engine lag ahead (γ_ref + τ γ̇_ref).
    const double led_climb_sine =
        std::sin(gamma_ref.value + kEngineTimeConstant_s * gamma_ref.rate);
    command.inputs.throttle_lever =
        throttle_->step(c.time_s, c.dt_s, m0.tas_mps, 0.0, m,
                        climb_thrust_.climb_increment_N(led_climb_sine, m.drag_N));
    command.references.gamma_rad = gamma_ref.value;
    if (throttle_->holds_speed()) command.references.tas_mps = m0.tas_mps;
    return command;
  }

  ManoeuvreAxes flown_axes() const override { return manoeuvre_detail::axes_of(false, throttle_); }
  std::unique_ptr<Manoeuvre> clone() const override { return std::make_unique<DiveClimb>(*this); }

 private:
  DiveClimbPlan make_plan() const {
    DiveClimbPlan plan;
    plan.sequence = spec_.sequence;
    plan.gamma_min_rad = deg_to_rad(spec_.gamma_min_deg.value_or(0.0));
    plan.gamma_max_rad = deg_to_rad(spec_.gamma_max_deg.value_or(0.0));
    plan.altitude_min_m = ft_to_m(spec_.altitude_min_ft.value_or(0.0));
    plan.altitude_max_m = ft_to_m(spec_.altitude_max_ft.value_or(0.0));
    plan.normal_accel_max_g = spec_.normal_accel_max_g;
    plan.normal_accel_min_g = spec_.normal_accel_min_g;
    plan.k_an = spec_.k_an;
    plan.delay_s = spec_.delay_s;
    return plan;
  }

  // The first segment must head for a bound on its side of the start.
  static void require_reachable(const DiveClimbPlan& plan, double start_altitude_m) {
    const DiveClimbSegment first = dive_climb_segments(plan).front();
    const bool climbs = first.until == DiveClimbSegment::Until::kAltitudeAbove;
    if (climbs ? first.bound_altitude_m > start_altitude_m
               : first.bound_altitude_m < start_altitude_m) {
      return;
    }
    throw InputError({"manoeuvre dive_climb", climbs ? "altitude_max_ft" : "altitude_min_ft",
                      std::to_string(m_to_ft(first.bound_altitude_m)),
                      std::string(climbs ? "above" : "below") + " the start altitude " +
                          std::to_string(m_to_ft(start_altitude_m)) + " ft",
                      "the first segment could not fly towards it"});
  }

  DiveClimbSpec spec_;
  std::optional<DiveClimbReference> reference_;
  std::optional<ClimbAngleController> climb_;
  std::optional<ThrottleChannel> throttle_;
  manoeuvre_detail::ThrustFeedforward climb_thrust_;
};

}  // namespace

AltitudeFilterDesign design_altitude_filter(const AltitudeFilterRequest& request,
                                            const ManoeuvreStart& start) {
  const Measured m0 = manoeuvre_detail::measure(start);
  const bool climb = request.altitude_change_m > 0.0;
  AltitudeFilterDesign design;
  design.normal_accel_frequency_radps = altitude_filter_frequency_for_normal_accel_radps(
      request.k_an, climb ? request.normal_accel_max_g : request.normal_accel_min_g,
      request.altitude_change_m);  // eq. 38
  design.natural_frequency_radps = design.normal_accel_frequency_radps;
  design.k_t = request.k_t.value_or(thrust_factor(m_to_ft(m0.altitude_m)));  // eq. 41
  design.thrust_trim_N = start.derivative.outputs.propulsion.thrust_N;
  AircraftScratch scratch;
  design.thrust_max_N =
      start.model.database()
          .propulsion(m0.altitude_m, m0.mach,
                      effective_throttle_upper_limit(request.throttle_upper_limit), scratch.lookup)
          .thrust_N;
  if (request.constant_speed && climb) {
    design.thrust_frequency_radps = altitude_filter_frequency_for_thrust_radps(
        design.k_t, design.thrust_max_N, design.thrust_trim_N, m0.tas_mps,
        start.state.airframe.mass_kg, request.altitude_change_m);  // eq. 39
    design.natural_frequency_radps =
        std::min(design.natural_frequency_radps, *design.thrust_frequency_radps);
  }
  return design;
}

std::unique_ptr<Manoeuvre> make_altitude_change(const AltitudeChangeSpec& spec) {
  AltitudeChangeParameters p;
  p.type = "altitude_change";
  p.duration_s = spec.duration_s;
  p.altitude_change_m = ft_to_m(spec.altitude_change_ft);
  p.normal_accel_max_g = spec.normal_accel_max_g;
  p.normal_accel_min_g = spec.normal_accel_min_g;
  p.throttle = spec.throttle;
  p.delay_s = spec.delay_s;
  p.k_an = spec.k_an;
  p.k_t = spec.k_t;
  return std::make_unique<AltitudeChange>(p);
}

std::unique_ptr<Manoeuvre> make_altitude_change_turn(const AltitudeChangeTurnSpec& spec,
                                                     const TurnOptions& options) {
  AltitudeChangeParameters p;
  p.type = "altitude_change_turn";
  p.duration_s = spec.duration_s;
  p.altitude_change_m = ft_to_m(spec.altitude_change_ft);
  p.normal_accel_max_g = spec.normal_accel_max_g;
  p.normal_accel_min_g = spec.normal_accel_min_g;
  p.throttle = spec.throttle;
  p.delay_s = spec.delay_s;
  p.k_an = spec.k_an;
  p.k_t = spec.k_t;
  TurnPart turn;
  turn.turn_start_altitude_m = ft_to_m(spec.turn_start_altitude_ft);
  turn.reference = manoeuvre_detail::level_turn_reference_spec(spec, options.heading_integrand);
  p.turn = turn;
  return std::make_unique<AltitudeChange>(p);
}

std::unique_ptr<Manoeuvre> make_dive_climb(const DiveClimbSpec& spec) {
  return std::make_unique<DiveClimb>(spec);
}

}  // namespace f111

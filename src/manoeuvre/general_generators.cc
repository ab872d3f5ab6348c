// The general manoeuvre (report §5, Table 7): references read from a track
// instead of generated, flown by the controllers of the discrete
// manoeuvres. docs/general_manoeuvres.md records the reading of §5.

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>

#include "channels.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/normal_accel_control.h"
#include "f111/manoeuvre/cartesian_reference.h"
#include "f111/manoeuvre/generators.h"

namespace f111 {
namespace {

using manoeuvre_detail::GeneratorBase;
using manoeuvre_detail::Measured;
using manoeuvre_detail::ThrottleChannel;

// Below this start normal acceleration eq. 21's scaling by the start a_n
// would divide by almost nothing; a manoeuvre starting there starts from
// an unloaded state and is scaled as if from 1 g.
constexpr double kMinimumStartNormalAccel_g = 0.1;

std::shared_ptr<const Track> loaded_track(const GeneralSpec& spec) {
  if (spec.track) return spec.track;
  return std::make_shared<const Track>(read_track(spec.track_file, spec.kind));
}

// The track at a step's time and one step either side.
struct TrackWindow {
  TrackPoint previous;
  TrackPoint now;
  TrackPoint next;
  double dt_s = 0.0;

  // The rate of a track column at t, as the discrete manoeuvres supply
  // their references' rates rather than letting the controllers difference
  // them: the backward and forward one-step slopes of the interpolant
  // combined by minmod (the smaller when they agree in sign, else zero). On
  // a smooth track that is the slope to O(dt); at a step, such as a
  // manoeuvre boundary in a recorded run's references (the next manoeuvre's
  // references start at the aircraft's values), it is the smooth side's
  // slope instead of the step over dt, which would kick the derivative
  // terms. At t = 0 the backward slope is zero (the track is clamped), so
  // the start is bumpless.
  template <class Column>
  double rate(Column column) const {
    const double backward = (column(now) - column(previous)) / dt_s;
    const double forward = (column(next) - column(now)) / dt_s;
    if (backward * forward <= 0.0) return 0.0;
    return std::abs(backward) < std::abs(forward) ? backward : forward;
  }
};

TrackWindow track_window(const Track& track, double time_s, double dt_s) {
  return {track_at(track, time_s - dt_s), track_at(track, time_s), track_at(track, time_s + dt_s),
          dt_s};
}

double tas_of(const TrackPoint& p) { return p.tas_mps; }
double bank_of(const TrackPoint& p) { return p.bank_rad; }
double altitude_of(const TrackPoint& p) { return p.altitude_m; }

double start_normal_accel_g(const ManoeuvreStart& start) {
  const double an = start.derivative.outputs.airframe.normal_accel_g;
  return an > kMinimumStartNormalAccel_g ? an : 1.0;
}

// The V and φ references of one step, with their rates where the form has
// them (a track column's); without a rate the controllers difference the
// reference.
struct SpeedBankReferences {
  double tas_mps = 0.0;
  std::optional<double> tas_rate_mps2;
  double bank_rad = 0.0;
  std::optional<double> bank_rate_radps;
};

// A V-φ track's references with their rates (§5.1, §5.2).
SpeedBankReferences speed_bank_references(const TrackWindow& w) {
  return {w.now.tas_mps, w.rate(tas_of), w.now.bank_rad, w.rate(bank_of)};
}

// What all three forms share: the track, the duration and the bank and
// throttle channels.
class GeneralBase : public GeneratorBase {
 public:
  GeneralBase(const GeneralSpec& spec, std::shared_ptr<const Track> track)
      : GeneratorBase("general", spec.duration_s.value_or(track->duration_s())),
        spec_(spec),
        track_(std::move(track)) {}

 protected:
  void start_channels(const ManoeuvreStart& start) {
    record_start(start);
    bank_.emplace(start.gains.bank);
    manoeuvre_detail::start_bumpless(*bank_, start.inputs.stick_lat, start_measured(), 0.0);
    throttle_.emplace(manoeuvre_detail::make_throttle_channel(spec_.throttle, start.gains.velocity,
                                                              start.inputs.throttle_lever));
  }

  // The start controls with the bank and throttle channels' commands for
  // [t, t + dt), and their references.
  ManoeuvreCommand fly_speed_and_bank(const ManoeuvreContext& c, const Measured& m,
                                      const SpeedBankReferences& r) {
    ManoeuvreCommand command{start_inputs(), {}};
    command.inputs.stick_lat =
        bank_->step(manoeuvre_detail::bank_input(r.bank_rad, r.bank_rate_radps, m), c.dt_s);
    command.inputs.throttle_lever =
        throttle_->step(c.time_s, c.dt_s, r.tas_mps, r.tas_rate_mps2, m);
    command.references.tas_mps = r.tas_mps;
    command.references.phi_rad = r.bank_rad;
    return command;
  }

  // The track about the step's time.
  TrackWindow window(const ManoeuvreContext& c) const {
    return track_window(*track_, c.time_s, c.dt_s);
  }

  const GeneralSpec& spec() const { return spec_; }
  const Track& track() const { return *track_; }

 public:
  ManoeuvreAxes flown_axes() const override {
    return manoeuvre_detail::axes_of(bank_.has_value(), throttle_);
  }

 private:
  GeneralSpec spec_;
  std::shared_ptr<const Track> track_;
  std::optional<BankController> bank_;
  std::optional<ThrottleChannel> throttle_;
};

// The forms that fly h (§5.1 and §5.3): the bank and throttle channels and
// the altitude controller, whose 1/cos φ_ref gain takes the bank reference
// flown. The track's h rate is the altitude reference's rate in both.
class AltitudeHoldingBase : public GeneralBase {
 public:
  using GeneralBase::GeneralBase;

 protected:
  void start_altitude_channels(const ManoeuvreStart& start) {
    start_channels(start);
    altitude_.emplace(start.gains.altitude);
  }

  // The altitude reference is the track's h (w.now), with its rate.
  ManoeuvreCommand fly_speed_bank_and_altitude(const ManoeuvreContext& c, const Measured& m,
                                               const SpeedBankReferences& r, const TrackWindow& w,
                                               const StickLonBounds& bounds = {}) {
    ManoeuvreCommand command = fly_speed_and_bank(c, m, r);
    const double altitude_ref_m = w.now.altitude_m;
    command.inputs.stick_lon = altitude_->step(
        manoeuvre_detail::altitude_input(altitude_ref_m, w.rate(altitude_of), r.bank_rad, m),
        c.dt_s, bounds);
    command.references.altitude_m = altitude_ref_m;
    return command;
  }

 private:
  std::optional<AltitudeController> altitude_;
};

// §5.1: "the same controllers, except that the reference trajectories are
// being read from a file": V to the velocity controller, φ to the bank
// controller, h to the altitude controller with its 1/cos φ_ref gain.
class VelocityBankAltitude final : public AltitudeHoldingBase {
 public:
  using AltitudeHoldingBase::AltitudeHoldingBase;

  void start(const ManoeuvreStart& start) override { start_altitude_channels(start); }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const TrackWindow w = window(c);
    return fly_speed_bank_and_altitude(c, manoeuvre_detail::measure(c), speed_bank_references(w),
                                       w);
  }
  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<VelocityBankAltitude>(*this);
  }
};

// §5.2: V and φ as in §5.1; a_n, after the optional time advance and the
// eq. 48–49 lead-lag, by eq. 21's α reference through the α controller or
// by eq. 20's steady-state stick.
class VelocityBankNormalAccel final : public GeneralBase {
 public:
  using GeneralBase::GeneralBase;

  void start(const ManoeuvreStart& start) override {
    start_channels(start);
    start_normal_accel_g_ = start_normal_accel_g(start);
    lead_lag_.emplace(start.dt_s);
    lead_lag_->reset(preliminary_normal_accel_g(0.0));
    alpha_.emplace(start.gains.alpha);
    manoeuvre_detail::start_bumpless(*alpha_, start.inputs.stick_lon, start_measured());
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    double an_ref = preliminary_normal_accel_g(c.time_s);
    if (spec().lead_lag_filter) an_ref = lead_lag_->step(an_ref);
    ManoeuvreCommand command = fly_speed_and_bank(c, m, speed_bank_references(window(c)));
    if (spec().normal_accel_method == NormalAccelMethod::kStickPrediction) {
      command.inputs.stick_lon =
          limit_stick_lon(steady_state_stick_lon(an_ref, m.gamma_rad, m.bank_rad, m.tas_mps));
    } else {
      const double alpha_ref = alpha_reference(an_ref, m.tas_mps);
      command.inputs.stick_lon = alpha_->step(manoeuvre_detail::alpha_input(alpha_ref, m), c.dt_s);
      command.references.alpha_rad = alpha_ref;
    }
    command.references.normal_accel_g = an_ref;
    return command;
  }

  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<VelocityBankNormalAccel>(*this);
  }

 private:
  // ã_n: the file's a_n, advanced in time (§5.2; the advance applies to
  // a_n only, not to V and φ).
  double preliminary_normal_accel_g(double time_s) const {
    return track_at(track(), time_s + spec().time_advance_s).normal_accel_g;
  }

  // Eq. 21 with the manoeuvre's start as the "trim": α_ref - α_zl scales
  // with a_n (V0/V)². From a trim a_n0 = 1 and this is the report's; from a
  // loaded start it keeps the first α reference at the start α.
  double alpha_reference(double an_ref_g, double tas_mps) const {
    const Measured& m0 = start_measured();
    return alpha_reference_for_normal_accel(an_ref_g / start_normal_accel_g_, tas_mps, m0.tas_mps,
                                            m0.alpha_rad, deg_to_rad(spec().zero_lift_alpha_deg));
  }

  double start_normal_accel_g_ = 1.0;
  std::optional<NormalAccelLeadLag> lead_lag_;
  std::optional<AlphaController> alpha_;
};

// §5.3: the Cartesian track converted to V and φ references (eqs. 50–59,
// with the optional augmentation and turn limit, eqs. 60–66), the track's
// h to the altitude controller, whose stick the eq. 67 limit bounds.
class CartesianTrack final : public AltitudeHoldingBase {
 public:
  using AltitudeHoldingBase::AltitudeHoldingBase;

  void start(const ManoeuvreStart& start) override {
    start_altitude_channels(start);
    CartesianReferenceOptions options;
    options.ground_track_augmentation = spec().ground_track_augmentation;
    options.turn_normal_accel_limit_g = spec().turn_normal_accel_limit_g;
    cartesian_.emplace(options, start.dt_s);
    const Measured& m0 = start_measured();
    cartesian_->reset(m0.tas_mps, m0.bank_rad, m0.track_heading_rad, m0.gamma_rad);
  }

  ManoeuvreCommand step(const ManoeuvreContext& c) override {
    require_started();
    const Measured m = manoeuvre_detail::measure(c);
    const AirframeState& x = c.state.airframe;
    const TrackWindow w = window(c);
    const CartesianReferenceOutput ref =
        cartesian_->step(w.now, x.xe_m, x.ye_m, m.track_heading_rad, m.tas_mps);
    StickLonBounds bounds;
    if (spec().normal_accel_limit_g) {
      bounds = normal_accel_upper_limit_bounds(*spec().normal_accel_limit_g, m.gamma_rad,
                                               m.bank_rad, m.tas_mps);  // eq. 67
    }
    // V and φ are the converter's, differenced by the controllers.
    ManoeuvreCommand command = fly_speed_bank_and_altitude(
        c, m, {ref.tas_ref_mps, std::nullopt, ref.bank_ref_rad, std::nullopt}, w, bounds);
    command.references.xe_m = ref.xe_ref_m;
    command.references.ye_m = ref.ye_ref_m;
    return command;
  }

  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<CartesianTrack>(*this);
  }

 private:
  std::optional<CartesianReference> cartesian_;
};

}  // namespace

LeadLagCoefficients normal_accel_lead_lag_coefficients(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError({"normal-acceleration lead-lag (eq. 49)", "dt_s", fmt::format("{}", dt_s),
                      "a finite step > 0 s", ""});
  }
  // Tustin, s = (2/T)(z - 1)/(z + 1), on (s/ω_lead + 1)/(s/ω_lag + 1):
  // numerator (c_lead + 1) - (c_lead - 1) z⁻¹, denominator likewise with
  // c = 2/(ω T); divided through by the denominator's leading term.
  const double c_lead = 2.0 / (kNormalAccelLeadCorner_radps * dt_s);
  const double c_lag = 2.0 / (kNormalAccelLagCorner_radps * dt_s);
  const double a0 = c_lag + 1.0;
  return {(c_lead + 1.0) / a0, -(c_lead - 1.0) / a0, (c_lag - 1.0) / a0};
}

NormalAccelLeadLag::NormalAccelLeadLag(double dt_s)
    : coefficients_(normal_accel_lead_lag_coefficients(dt_s)) {}

void NormalAccelLeadLag::reset(double value) {
  previous_input_ = value;
  previous_output_ = value;
}

double NormalAccelLeadLag::step(double input) {
  const double output = coefficients_.input_now * input +
                        coefficients_.input_previous * previous_input_ +
                        coefficients_.output_previous * previous_output_;  // eq. 49
  previous_input_ = input;
  previous_output_ = output;
  return output;
}

std::unique_ptr<Manoeuvre> make_general(const GeneralSpec& spec) {
  std::shared_ptr<const Track> track = loaded_track(spec);
  GeneralSpec loaded = spec;
  loaded.track = track;
  const std::vector<SpecProblem> problems = check_general_track(loaded);
  if (!problems.empty()) {
    const SpecProblem& first = problems.front();
    throw InputError(InputErrorDetail{"manoeuvre general", first.field, first.value, first.allowed,
                                      first.message});
  }
  switch (spec.kind) {
    case TrackKind::kVelocityBankAltitude:
      return std::make_unique<VelocityBankAltitude>(loaded, track);
    case TrackKind::kVelocityBankNormalAccel:
      return std::make_unique<VelocityBankNormalAccel>(loaded, track);
    case TrackKind::kCartesian:
      break;
  }
  return std::make_unique<CartesianTrack>(loaded, track);
}

}  // namespace f111

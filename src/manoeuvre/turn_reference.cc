#include "f111/manoeuvre/turn_reference.h"

#include <cmath>
#include <numbers>
#include <string>

#include "f111/common/error.h"
#include "f111/manoeuvre/manoeuvre_design.h"

namespace f111 {
namespace {

constexpr const char* kSource = "turn reference";

// The difference a - b wrapped to (-π, π].
double wrapped_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

void require_bank(double bank_ss_rad) {
  if (!(std::isfinite(bank_ss_rad) && bank_ss_rad > 0.0 && bank_ss_rad < 0.5 * std::numbers::pi)) {
    throw InputError({kSource, "bank_ss_rad", std::to_string(bank_ss_rad), "0 < |φ_ss| < 90°", ""});
  }
}

void require_direction(double direction) {
  if (direction != 1.0 && direction != -1.0) {
    throw InputError(
        {kSource, "direction", std::to_string(direction), "+1 (right) or -1 (left)", ""});
  }
}

void validate(const TurnReferenceSpec& spec) {
  require_direction(spec.direction);
  require_bank(spec.bank_ss_rad);
  if (spec.heading_change_rad.has_value() == spec.bank_duration_s.has_value()) {
    throw InputError({kSource, "termination", "heading change and duration",
                      "exactly one of heading_change_rad and bank_duration_s", ""});
  }
  const double size = spec.heading_change_rad.value_or(spec.bank_duration_s.value_or(0.0));
  if (!(std::isfinite(size) && size > 0.0)) {
    throw InputError({kSource, "termination", std::to_string(size), "> 0", ""});
  }
}

}  // namespace

void HeadingTracker::reset(double heading_rad) {
  start_rad_ = heading_rad;
  unwrapped_rad_ = heading_rad;
  last_sample_rad_ = heading_rad;
}

double HeadingTracker::update(double heading_rad) {
  unwrapped_rad_ += wrapped_difference(heading_rad, last_sample_rad_);
  last_sample_rad_ = heading_rad;
  return unwrapped_rad_;
}

TurnReference::TurnReference(const TurnReferenceSpec& spec, double start_bank_rad,
                             double start_heading_rad)
    : spec_(spec),
      roll_out_integral_(0.0),
      bank_filter_(kTurnReferenceNaturalFrequency_radps),
      heading_filter_(kTurnReferenceNaturalFrequency_radps) {
  validate(spec);
  // ψ_rec is proportional to 1/V: evaluate eq. 32 once at 1 m/s.
  roll_out_integral_ = f111::roll_out_heading_change_rad(spec.bank_ss_rad, 1.0,
                                                         kTurnReferenceNaturalFrequency_radps);
  bank_filter_.reset(start_bank_rad);
  heading_filter_.reset(0.0);
  heading_.reset(start_heading_rad);
}

void TurnReference::begin(double time_s) {
  if (!begin_time_s_) begin_time_s_ = time_s;
}

double TurnReference::roll_out_heading_change_rad(double tas_mps) const {
  return roll_out_integral_ / tas_mps;
}

TurnReferenceOutput TurnReference::step(double time_s, double dt_s,
                                        const TurnMeasurement& measured) {
  heading_.update(measured.track_heading_rad);
  const double turned_rad = spec_.direction * heading_.change_rad();
  const bool turning = begin_time_s_ && time_s >= *begin_time_s_ && !rolling_out_;
  if (turning) {
    // Eq. 31's switch: roll out when the heading still to come equals what
    // the roll-out itself will add (eq. 32), or after t_ss.
    if (spec_.heading_change_rad) {
      if (turned_rad >= *spec_.heading_change_rad - roll_out_heading_change_rad(measured.tas_mps)) {
        rolling_out_ = true;
        ideal_heading_change_rad_ = *spec_.heading_change_rad;
      }
    } else if (time_s - *begin_time_s_ >= *spec_.bank_duration_s) {
      rolling_out_ = true;
    }
  }
  const bool banked = begin_time_s_ && time_s >= *begin_time_s_ && !rolling_out_;
  const double preliminary_bank_rad = banked ? spec_.direction * spec_.bank_ss_rad : 0.0;

  TurnReferenceOutput out;
  out.rolling_out = rolling_out_;
  const ReferenceSample bank = bank_filter_.step(preliminary_bank_rad, dt_s);  // eq. 29
  out.filtered_bank_rad = bank.value;
  out.bank_rad = bank.value;
  out.bank_rate_radps = bank.rate;
  if (spec_.heading_change_rad) {
    const ReferenceSample heading =
        heading_filter_.step(ideal_heading_change_rad_, dt_s);  // eq. 33
    const double heading_error_rad = spec_.direction * (heading.value - turned_rad);
    out.bank_rad += heading_bank_augmentation_rad(heading_error_rad);  // eq. 35
    out.bank_rate_radps.reset();
    // ψ_ref on the same branch as the measured heading, so that their
    // difference as output is the error eq. 35 sees.
    out.heading_rad = measured.track_heading_rad + heading_error_rad;
    if (banked) {
      // Eq. 31: the ideal heading, integrated while the turn is held.
      double integrand_bank_rad = spec_.bank_ss_rad;
      if (spec_.integrand == HeadingIntegrand::kFilteredBank) {
        integrand_bank_rad = spec_.direction * bank.value;
      } else if (spec_.integrand == HeadingIntegrand::kAircraftBank) {
        integrand_bank_rad = spec_.direction * measured.bank_rad;
      }
      ideal_heading_change_rad_ +=
          coordinated_turn_rate_radps(integrand_bank_rad, measured.tas_mps) * dt_s;
    }
  }
  return out;
}

HookTurnReference::HookTurnReference(double direction, double bank_ss_rad, double start_bank_rad,
                                     double start_heading_rad, double start_time_s)
    : direction_(direction),
      bank_ss_rad_(bank_ss_rad),
      start_time_s_(start_time_s),
      bank_filter_(kTurnReferenceNaturalFrequency_radps) {
  require_direction(direction);
  require_bank(bank_ss_rad);
  bank_filter_.reset(start_bank_rad);
  heading_.reset(start_heading_rad);
}

ReferenceSample HookTurnReference::step(double time_s, double dt_s, double track_heading_rad) {
  heading_.update(track_heading_rad);
  const double turned_rad = direction_ * heading_.change_rad();
  if (stage_ == 0 && time_s >= start_time_s_) stage_ = 1;
  if (stage_ == 1 && turned_rad >= kHookTurnFirstHeadingChange_rad) stage_ = 2;
  if (stage_ == 2 &&
      turned_rad <= kHookTurnFirstHeadingChange_rad - kHookTurnSecondHeadingChange_rad) {
    stage_ = 3;
  }
  double preliminary_bank_rad = 0.0;
  if (stage_ == 1) preliminary_bank_rad = direction_ * bank_ss_rad_;
  if (stage_ == 2) preliminary_bank_rad = -direction_ * bank_ss_rad_;
  return bank_filter_.step(preliminary_bank_rad, dt_s);  // eq. 29
}

}  // namespace f111

#include "f111/fcs/throttle_profile.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "f111/common/error.h"

namespace f111 {

namespace {

constexpr const char* kSource = "throttle profile";

std::string text(double value) { return std::to_string(value); }

void require_lever_range(double lever, const char* field) {
  if (!(lever >= kThrottleLeverMin && lever <= kThrottleLeverMax)) {
    throw InputError({kSource, field, text(lever), "1 to 15 (throttle lever positions)", ""});
  }
}

// The lower edge u of the gap (u, u + 1) that holds the lever, if any.
std::optional<double> containing_gap(double lever) {
  for (const double lower_edge : kAfterburnerGapLowerEdges) {
    if (lever > lower_edge && lever < lower_edge + 1.0) {
      return lower_edge;
    }
  }
  return std::nullopt;
}

}  // namespace

double resolve_afterburner_gap(double lever) {
  const std::optional<double> gap = containing_gap(lever);
  if (!gap) {
    return lever;
  }
  const double excess = lever - *gap;
  return excess <= kAfterburnerGapResolveDown + kAfterburnerGapTolerance ? *gap : *gap + 1.0;
}

double effective_throttle_upper_limit(double upper_limit) {
  require_lever_range(upper_limit, "upper_limit");
  return containing_gap(upper_limit).value_or(upper_limit);
}

namespace {

void require_step_inputs(double demand, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError({kSource, "dt_s", text(dt_s), "a finite step > 0 s", ""});
  }
  if (!std::isfinite(demand)) {
    throw ComputationError("throttle profile: non-finite throttle demand");
  }
}

// One step under a limit already through effective_throttle_upper_limit
// (which is idempotent: its result lies in no gap).
double step_under_effective_limit(double demand, double previous_output, double dt_s,
                                  double effective_limit) {
  const double target =
      resolve_afterburner_gap(std::clamp(demand, kThrottleLeverMin, effective_limit));
  const double max_change = kThrottleRateLimit_perS * dt_s;
  return previous_output + std::clamp(target - previous_output, -max_change, max_change);
}

}  // namespace

double throttle_profile_step(double demand, double previous_output, double dt_s,
                             double upper_limit) {
  require_step_inputs(demand, dt_s);
  return step_under_effective_limit(demand, previous_output, dt_s,
                                    effective_throttle_upper_limit(upper_limit));
}

ThrottleProfile::ThrottleProfile(double initial_lever, double upper_limit)
    : upper_limit_(effective_throttle_upper_limit(upper_limit)), output_(initial_lever) {
  require_lever_range(initial_lever, "initial_lever");
}

// The limit was made effective at construction: not again every step.
double ThrottleProfile::step(double demand, double dt_s) {
  require_step_inputs(demand, dt_s);
  output_ = step_under_effective_limit(demand, output_, dt_s, upper_limit_);
  return output_;
}

void ThrottleProfile::reset(double lever) {
  require_lever_range(lever, "lever");
  output_ = lever;
}

}  // namespace f111

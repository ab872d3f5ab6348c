#include "f111/control/controller_elements.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "f111/common/error.h"

namespace f111 {

StickLonBounds effective_stick_lon_bounds(const StickLonBounds& bounds) {
  if (!(bounds.lower <= bounds.upper)) {
    throw InputError({"stick limiter", "bounds",
                      std::to_string(bounds.lower) + " .. " + std::to_string(bounds.upper),
                      "lower <= upper", "the normal-acceleration stick band is empty"});
  }
  return {std::clamp(bounds.lower, kStickLonFullAft, kStickLonFullForward),
          std::clamp(bounds.upper, kStickLonFullAft, kStickLonFullForward)};
}

double limit_stick_lon(double demand, const StickLonBounds& bounds) {
  const StickLonBounds band = effective_stick_lon_bounds(bounds);
  return std::clamp(demand, band.lower, band.upper);
}

double limit_stick_lat(double demand) {
  return std::clamp(demand, -kStickLatLimit, kStickLatLimit);
}

IntegratorLimits integrator_limits_for_output(double gain, double output_lower,
                                              double output_upper) {
  if (gain == 0.0) {
    constexpr double kUnbounded = std::numeric_limits<double>::infinity();
    return {-kUnbounded, kUnbounded};
  }
  const double a = output_lower / gain;
  const double b = output_upper / gain;
  return {std::min(a, b), std::max(a, b)};
}

LimitedIntegrator::LimitedIntegrator(IntegratorLimits limits) : limits_(limits) {}

double LimitedIntegrator::update(double rate, double dt_s) {
  value_ = std::clamp(value_ + rate * dt_s, limits_.lower, limits_.upper);
  return value_;
}

void LimitedIntegrator::reset(double value) {
  value_ = std::clamp(value, limits_.lower, limits_.upper);
}

bool integration_would_deepen_saturation(double held_demand, double gain_times_error, double lower,
                                         double upper) {
  return (held_demand > upper && gain_times_error > 0.0) ||
         (held_demand < lower && gain_times_error < 0.0);
}

double ReferenceRate::update(double reference, std::optional<double> supplied_rate, double dt_s) {
  const double differenced = previous_ ? (reference - *previous_) / dt_s : 0.0;
  previous_ = reference;
  return supplied_rate.value_or(differenced);
}

void throw_bad_time_step(double dt_s, const char* source) {
  throw InputError({source, "dt_s", std::to_string(dt_s), "a finite step > 0 s", ""});
}

}  // namespace f111

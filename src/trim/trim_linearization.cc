#include "f111/trim/trim_linearization.h"

#include <algorithm>

#include "f111/common/error.h"

namespace f111 {

TrimLinearization linearize_trim(const AircraftModel& model, const TrimSummary& trim,
                                 StateSet states, FlightPhaseCategory category,
                                 const FlyingQualityLimits& limits) {
  if (!trim.converged()) {
    throw InputError({.source = "linearize",
                      .field = "trim",
                      .value = to_string(trim.status),
                      .allowed = "a converged trim",
                      .problem = trim.message});
  }
  const LinearModel full =
      linearize(model, trim.state, trim.inputs, LinearizeOptions{}, steady_rates(trim));
  TrimLinearization out;
  out.states = states;
  out.model = select_states(full, states);
  out.modes = summarize_modes(identify_modes(out.model));
  // n/α from the whole aircraft's output row: the load factor per α.
  const auto alpha_column = static_cast<Eigen::Index>(
      std::find(full.state_names.begin(), full.state_names.end(), "alpha_rad") -
      full.state_names.begin());
  out.flying_qualities = assess_flying_qualities(identify_modes(bare_airframe(full)),
                                                 full.c(0, alpha_column), category, limits);
  return out;
}

}  // namespace f111

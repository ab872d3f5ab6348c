#pragma once

// The linear model about a trimmed steady motion, its modes and flying
// qualities: what `f111sim linearize` prints and the Python binding's
// linearize() returns, computed once here so the two cannot differ.

#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/aircraft/linearize.h"
#include "f111/trim/trim.h"

namespace f111 {

struct TrimLinearization {
  StateSet states = StateSet::kRigidBody;
  LinearModel model;               // restricted to `states`
  std::vector<ModeSummary> modes;  // of `model`
  // Of the bare airframe whatever `states` is (the levels are the
  // airframe's, controls fixed), n/α from the whole aircraft's an_g row.
  FlyingQualities flying_qualities;
};

// Linearises `model` about the converged `trim` (its steady_rates(), so a
// climb or pull-up is not refused as moving), restricted to `states`.
// Throws InputError for a trim that did not converge.
TrimLinearization linearize_trim(const AircraftModel& model, const TrimSummary& trim,
                                 StateSet states, FlightPhaseCategory category,
                                 const FlyingQualityLimits& limits);

}  // namespace f111

#pragma once

// `f111sim linearize --json` (docs/linearize.md) as one JSON object, for
// the app and the Python binding: states_set, states, inputs, outputs
// (name and unit), A, B, C, D (arrays of rows), modes, flying_qualities
// and trim.

#include <nlohmann/json.hpp>
#include <string>

#include "f111/trim/trim.h"
#include "f111/trim/trim_linearization.h"

namespace f111 {

nlohmann::json to_json(const TrimLinearization& linearization, const TrimSummary& trim);

// The unit a state, input or output name carries in its suffix (the
// "unit" beside each name in the JSON).
std::string linear_unit_of(const std::string& name);

}  // namespace f111

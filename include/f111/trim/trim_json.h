#pragma once

#include <nlohmann/json.hpp>

#include "f111/trim/trim.h"

namespace f111 {

// The trim result as one JSON object (`f111sim trim --json`, and the
// "trim" member of a run's summary.json). Keys carry their units.
nlohmann::json to_json(const TrimSummary& summary);

}  // namespace f111

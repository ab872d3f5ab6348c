#pragma once

#include <filesystem>

namespace f111 {

// Where the shipped data (database, scenarios, tracks) is found when the
// caller names no folder: $F111_DATA_DIR if set, else the source tree's
// data/ folder for a build-tree binary, else the installed share/f111sim.
std::filesystem::path default_data_dir();

}  // namespace f111

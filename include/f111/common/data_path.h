#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace f111 {

// Where the shipped data (database/, scenarios/, tracks) is found when the
// caller names no folder (docs/embedding.md, "Where data is looked up"):
//   1. $F111_DATA_DIR if set (it must be an existing folder);
//   2. share/f111sim relative to the library, found through dladdr (a
//      shared build), then relative to the running executable
//      (/proc/self/exe), so a moved install prefix keeps working. The build
//      tree is laid out the same way (its share/f111sim is the source
//      tree's data/), so nothing searches a compiled-in path.
// A folder of 2 counts if it holds database/. nullopt when none does;
// throws InputError if F111_DATA_DIR names no folder. Every API that loads
// data also takes an explicit folder, which bypasses this search.
std::optional<std::filesystem::path> find_data_dir();

// find_data_dir(), or an InputError listing every path tried (and saying
// how to name a folder, or to use the built-in database) when none is found.
std::filesystem::path default_data_dir();

// The folders of step 2 above, in the order tried (F111_DATA_DIR aside),
// whether or not they exist.
std::vector<std::filesystem::path> data_dir_candidates();

}  // namespace f111

#pragma once

#include <filesystem>
#include <vector>

namespace f111 {

// Where the shipped data (database/, scenarios/, tracks) is found when the
// caller names no folder (docs/embedding.md, "Where data is looked up"):
//   1. $F111_DATA_DIR if set (it must be an existing folder);
//   2. share/f111sim relative to the installed library, found through
//      dladdr (a shared build) or the running executable (/proc/self/exe),
//      so a moved install prefix keeps working;
//   3. the source tree's data/ folder, only for binaries in the build tree.
// A folder of 2 or 3 counts if it holds database/. Throws InputError
// listing every path tried when none is found. Every API that loads data
// also takes an explicit folder, which bypasses this search.
std::filesystem::path default_data_dir();

// The folders of steps 2 and 3 above, in the order tried (F111_DATA_DIR
// aside), whether or not they exist.
std::vector<std::filesystem::path> data_dir_candidates();

}  // namespace f111

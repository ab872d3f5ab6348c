#include "f111/common/data_path.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <system_error>

#include "f111/build_config.h"
#include "f111/common/error.h"

namespace f111 {
namespace {

constexpr const char* kDataDirVariable = "F111_DATA_DIR";

// Any object of the library: dladdr names the file it was loaded from (the
// shared library itself, or the executable a static library is linked into).
const char kLibraryAnchor = 0;

std::filesystem::path canonical_or_empty(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::path resolved = std::filesystem::canonical(path, error);
  return error ? std::filesystem::path{} : resolved;
}

std::filesystem::path executable_file() { return canonical_or_empty("/proc/self/exe"); }

std::filesystem::path library_file() {
  Dl_info info{};
  if (dladdr(&kLibraryAnchor, &info) == 0 || info.dli_fname == nullptr || *info.dli_fname == 0) {
    return {};
  }
  return canonical_or_empty(info.dli_fname);
}

// The files the library runs from: itself (if shared) and the executable.
std::vector<std::filesystem::path> anchor_files() {
  std::vector<std::filesystem::path> anchors;
  for (const std::filesystem::path& file : {library_file(), executable_file()}) {
    if (!file.empty() && std::find(anchors.begin(), anchors.end(), file) == anchors.end()) {
      anchors.push_back(file);
    }
  }
  return anchors;
}

void add_unique(std::vector<std::filesystem::path>& paths, std::filesystem::path path) {
  path = path.lexically_normal();
  if (std::find(paths.begin(), paths.end(), path) == paths.end()) paths.push_back(std::move(path));
}

std::string joined(const std::vector<std::filesystem::path>& paths) {
  std::string text;
  for (const std::filesystem::path& path : paths) {
    text += (text.empty() ? "" : ", ") + path.string();
  }
  return text.empty() ? "(none)" : text;
}

std::filesystem::path data_dir_from_environment(const char* value) {
  const std::filesystem::path dir = value;
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(InputErrorDetail{"environment", kDataDirVariable, dir.string(),
                                      "an existing folder holding the f111sim data (database/ ...)",
                                      "not a folder"});
  }
  return dir;
}

}  // namespace

std::vector<std::filesystem::path> data_dir_candidates() {
  // The build tree is laid out as an install is (bin/, lib/, share/f111sim
  // linked to the source tree's data/), so that no source or build path is
  // compiled into anything that may be installed.
  std::vector<std::filesystem::path> candidates;
  for (const std::filesystem::path& anchor : anchor_files()) {
    add_unique(candidates, anchor.parent_path() / build_config::kDataRelativeToLibDir);
    add_unique(candidates, anchor.parent_path() / build_config::kDataRelativeToBinDir);
  }
  return candidates;
}

std::optional<std::filesystem::path> find_data_dir() {
  if (const char* from_env = std::getenv(kDataDirVariable); from_env != nullptr && *from_env) {
    return data_dir_from_environment(from_env);
  }
  for (const std::filesystem::path& candidate : data_dir_candidates()) {
    if (std::filesystem::is_directory(candidate / "database")) return candidate;
  }
  return std::nullopt;
}

std::filesystem::path default_data_dir() {
  if (std::optional<std::filesystem::path> found = find_data_dir()) return *found;
  throw InputError(InputErrorDetail{
      "f111sim data look-up", kDataDirVariable, "(not set)",
      "set F111_DATA_DIR, or pass a data folder explicitly (e.g. --data-dir, "
      "AircraftDatabase::load(folder / \"database\", variant)), or use the built-in database "
      "(AircraftDatabase::builtin)",
      "no data folder holding database/ was found; tried " + joined(data_dir_candidates())});
}

}  // namespace f111

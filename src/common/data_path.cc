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

bool is_inside(const std::filesystem::path& file, const std::filesystem::path& folder) {
  if (folder.empty()) return false;
  const auto [folder_end, file_it] =
      std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  return folder_end == folder.end();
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
  std::vector<std::filesystem::path> candidates;
  const std::vector<std::filesystem::path> anchors = anchor_files();
  for (const std::filesystem::path& anchor : anchors) {
    add_unique(candidates, anchor.parent_path() / build_config::kDataRelativeToLibDir);
    add_unique(candidates, anchor.parent_path() / build_config::kDataRelativeToBinDir);
  }
  // Compared lexically: an installed binary must not touch the build tree,
  // not even to resolve its path (install_examples.sh checks with strace).
  const std::filesystem::path build_dir = build_config::kBuildDir;
  if (std::any_of(anchors.begin(), anchors.end(),
                  [&](const auto& anchor) { return is_inside(anchor, build_dir); })) {
    add_unique(candidates, build_config::kSourceDataDir);
  }
  return candidates;
}

std::filesystem::path default_data_dir() {
  if (const char* from_env = std::getenv(kDataDirVariable); from_env != nullptr && *from_env) {
    return data_dir_from_environment(from_env);
  }
  const std::vector<std::filesystem::path> candidates = data_dir_candidates();
  for (const std::filesystem::path& candidate : candidates) {
    if (std::filesystem::is_directory(candidate / "database")) return candidate;
  }
  throw InputError(
      InputErrorDetail{"f111sim data look-up", kDataDirVariable, "(not set)",
                       "set F111_DATA_DIR, or pass a data folder explicitly (e.g. --data-dir, "
                       "AircraftDatabase::load(folder / \"database\", variant))",
                       "no data folder holding database/ was found; tried " + joined(candidates)});
}

}  // namespace f111

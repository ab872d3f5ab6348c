#include "f111/common/data_path.h"

#include <cstdlib>

#include "f111/build_config.h"

namespace f111 {

std::filesystem::path default_data_dir() {
  if (const char* from_env = std::getenv("F111_DATA_DIR"); from_env != nullptr && *from_env) {
    return from_env;
  }
  const std::filesystem::path source = build_config::kSourceDataDir;
  if (std::filesystem::is_directory(source / "database")) {
    return source;
  }
  return build_config::kInstalledDataDir;
}

}  // namespace f111

#include "f111/io/run_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "f111/common/error.h"
#include "f111/common/output_file.h"
#include "f111/io/sample.h"

namespace f111 {
namespace {

// The pid a process wrote into the lock file when it took it.
long pid_written_in(const std::filesystem::path& lock_file) {
  std::ifstream in(lock_file);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

// /proc/locks: "1: FLOCK  ADVISORY  WRITE 4242 08:01:1234 0 EOF"; a waiter's
// line has "->" after the number and holds nothing.
long pid_in_proc_locks(const struct stat& lock) {
  std::ifstream in("/proc/locks");
  const std::string inode = fmt::format("{:02x}:{:02x}:{}", major(lock.st_dev), minor(lock.st_dev),
                                        static_cast<unsigned long>(lock.st_ino));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string number, kind, advisory, access, device;
    long pid = 0;
    fields >> number >> kind;
    if (kind != "FLOCK") continue;  // also a waiter's "->"
    fields >> advisory >> access >> pid >> device;
    if (fields && device == inode && pid != getpid()) return pid;
  }
  return 0;
}

// The lock, the manifests and their temporaries all start so.
bool is_lifecycle_file(const std::string& name) { return name.rfind(".f111sim", 0) == 0; }

// A manifest line names a file inside the folder, and not the lifecycle's own.
bool safe_entry(const std::string& entry) {
  if (entry.empty() || entry.front() == '/' || entry.find('\0') != std::string::npos) return false;
  const std::filesystem::path path(entry);
  for (const auto& part : path) {
    if (part == ".." || part == ".") return false;
  }
  return !is_lifecycle_file(path.begin()->string());
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& lock_file, LockMode mode,
                       const std::string& what) {
  descriptor_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0) {
    throw InputError({.source = what,
                      .field = "--out",
                      .value = lock_file.parent_path().string(),
                      .allowed = "a folder this user can write",
                      .problem = fmt::format("cannot create the output file {}: {}",
                                             lock_file.string(), std::strerror(errno))});
  }
  const int operation = (mode == LockMode::kExclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  if (::flock(descriptor_, operation) != 0) {
    const int error = errno;
    struct stat status {};
    long holder = ::fstat(descriptor_, &status) == 0 ? pid_in_proc_locks(status) : 0;
    if (holder == 0) holder = pid_written_in(lock_file);
    ::close(descriptor_);
    descriptor_ = -1;
    if (error != EWOULDBLOCK) {
      throw InputError({.source = what,
                        .field = "lock",
                        .value = lock_file.string(),
                        .allowed = "a file system with flock",
                        .problem = std::strerror(error)});
    }
    throw InputError(
        {.source = what,
         .field = "--out",
         .value = lock_file.parent_path().string(),
         .allowed = "a folder no other f111sim process is writing",
         .problem = holder != 0 ? fmt::format("in use by another f111sim (pid {}; it holds {})",
                                              holder, lock_file.string())
                                : fmt::format("in use by another f111sim (it holds {})",
                                              lock_file.string())});
  }
  // For the message of the next writer refused (a shared holder overwrites
  // another's pid: /proc/locks, read first, names them all truly).
  const std::string pid = fmt::format("{}\n", static_cast<long>(getpid()));
  if (::ftruncate(descriptor_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(descriptor_, pid.data(), pid.size(), 0);
  }
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : descriptor_(std::exchange(other.descriptor_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (descriptor_ >= 0) ::close(descriptor_);
    descriptor_ = std::exchange(other.descriptor_, -1);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (descriptor_ >= 0) ::close(descriptor_);  // closing the last descriptor releases the flock
}

long folder_lock_holder(const std::filesystem::path& lock_file) {
  const int descriptor = ::open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) return 0;
  long holder = 0;
  if (::flock(descriptor, LOCK_SH | LOCK_NB) != 0) {
    struct stat status {};
    holder = ::fstat(descriptor, &status) == 0 ? pid_in_proc_locks(status) : 0;
    if (holder == 0) holder = pid_written_in(lock_file);
    if (holder == 0) holder = -1;  // held, by whom unknown
  }
  ::close(descriptor);
  return holder;
}

std::vector<std::string> read_manifest(const std::filesystem::path& manifest) {
  std::vector<std::string> entries;
  std::ifstream in(manifest);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    if (safe_entry(line)) entries.push_back(line);
  }
  return entries;
}

std::vector<std::string> remove_manifest_outputs(const std::filesystem::path& dir,
                                                 const std::filesystem::path& manifest) {
  std::vector<std::string> entries = read_manifest(manifest);
  std::vector<std::string> removed;
  std::vector<std::string> folders;
  for (const std::string& entry : entries) {
    if (entry.back() == '/') {
      folders.push_back(entry);
      continue;
    }
    std::error_code error;
    const std::filesystem::path file = dir / entry;
    // symlink_status: a symlink put in place of an output is not followed.
    if (std::filesystem::symlink_status(file, error).type() ==
            std::filesystem::file_type::regular &&
        std::filesystem::remove(file, error)) {
      removed.push_back(entry);
    }
  }
  // Deepest first, and only when empty: a folder holding a file f111sim
  // did not write stays, with that file.
  std::sort(folders.begin(), folders.end(), [](const std::string& a, const std::string& b) {
    return std::count(a.begin(), a.end(), '/') > std::count(b.begin(), b.end(), '/');
  });
  for (const std::string& folder : folders) {
    std::error_code error;
    const std::filesystem::path path = dir / folder;
    // A folder it made may hold files another f111sim writer added under
    // its own lifecycle (export acmi into a batch case folder): those are
    // f111sim's too, listed in that folder's manifest.
    if (std::filesystem::is_directory(std::filesystem::symlink_status(path, error))) {
      for (const std::string& inner : remove_manifest_outputs(path, path / kManifestFile)) {
        removed.push_back(folder + inner);
      }
      if (std::filesystem::is_regular_file(
              std::filesystem::symlink_status(path / kFolderLockFile, error))) {
        std::filesystem::remove(path / kFolderLockFile, error);
      }
    }
    if (std::filesystem::symlink_status(path, error).type() ==
            std::filesystem::file_type::directory &&
        std::filesystem::is_empty(path, error) && !error && std::filesystem::remove(path, error)) {
      removed.push_back(folder);
    }
  }
  std::error_code ignored;
  std::filesystem::remove(manifest, ignored);
  return removed;
}

void write_manifest(const std::filesystem::path& manifest,
                    const std::vector<std::string>& entries) {
  std::string text =
      "# The files f111sim wrote in this folder (removed by its next run here; "
      "docs/robustness.md)\n";
  for (const std::string& entry : entries) {
    text += entry;
    text += '\n';
  }
  write_file_atomically(manifest, text);
}

FolderLease take_folder(const std::filesystem::path& dir, const std::string& what,
                        const std::string& manifest, const std::vector<std::string>& outputs,
                        LockMode mode, bool clear_other_manifests) {
  FolderLease lease{FolderLock(dir / kFolderLockFile, mode, what), std::nullopt};
  if (mode == LockMode::kShared) {
    lease.own.emplace(dir / (manifest + ".lock"), LockMode::kExclusive, what);
  }
  std::vector<std::filesystem::path> manifests = {dir / manifest};
  if (mode == LockMode::kExclusive && clear_other_manifests) {
    // No other writer is here: the shards' manifests are ours to clear too.
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(kManifestFile, 0) == 0 && name != manifest &&
          name.find(".lock") == std::string::npos && name.find(".tmp") == std::string::npos) {
        manifests.push_back(entry.path());
      }
    }
  } else if (mode == LockMode::kShared) {
    // The whole run's files that were here before the shards: the first
    // shard to rename its manifest clears them, the others find none.
    for (const std::string& whole :
         {std::string(kManifestFile), kManifestFile + std::string(".merge")}) {
      const std::filesystem::path claimed =
          dir / fmt::format("{}.claimed-{}", whole, static_cast<long>(getpid()));
      std::error_code error;
      std::filesystem::rename(dir / whole, claimed, error);
      if (!error) manifests.push_back(claimed);
    }
  }
  for (const std::filesystem::path& file : manifests) {
    lease.removed += remove_manifest_outputs(dir, file).size();
  }
  write_manifest(dir / manifest, outputs);
  return lease;
}

std::vector<std::string> run_output_files() {
  std::vector<std::string> files = {"all.csv"};
  for (const SubsetFile& subset : subset_files()) files.emplace_back(subset.file_name);
  files.emplace_back("summary.json");
  return files;
}

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) {
    return std::filesystem::equivalent(a, b, error) && !error;
  }
  const std::filesystem::path ca = std::filesystem::weakly_canonical(a, error);
  if (error) return false;
  const std::filesystem::path cb = std::filesystem::weakly_canonical(b, error);
  return !error && ca.lexically_normal() == cb.lexically_normal();
}

}  // namespace f111

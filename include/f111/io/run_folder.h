#pragma once

// A results folder as a unit with a lifecycle (docs/robustness.md, "The
// folder lifecycle"): a writer takes it (an advisory flock held for its
// life, so a second writer is refused at once), removes the files its own
// earlier runs wrote there (listed in a manifest, never another file),
// records what it is about to write, and at its end commits its summary.
// Readers check the summary's status ("running" is not committed) and may
// take the lock shared, so they never read a folder while it is written.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace f111 {

// The lock every writer of a folder takes (exclusive: run, batch, --merge,
// export acmi into the folder; shared: the shards of one sharded batch).
inline constexpr const char* kFolderLockFile = ".f111sim.lock";
// The files an f111sim writer wrote in the folder, one relative path a
// line ("dir/" for a folder it created), written before any of them.
inline constexpr const char* kManifestFile = ".f111sim-manifest";
// A summary's status while its writer is at work; any other status is a
// committed end (ok, failed, interrupted).
inline constexpr const char* kRunningStatus = "running";

enum class LockMode { kExclusive, kShared };

// An advisory lock (flock) on a lock file; released when destroyed (and by
// the kernel when the process ends, also by SIGKILL: a dead writer never
// blocks a rerun).
class FolderLock {
 public:
  // Takes `lock_file` without waiting. Throws InputError (exit 2) naming
  // the folder and the holder's pid when another process holds it, or
  // when the lock file cannot be created.
  FolderLock(const std::filesystem::path& lock_file, LockMode mode, const std::string& what);
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  ~FolderLock();

 private:
  int descriptor_ = -1;
};

// The pid holding a lock on `lock_file` other than this process, or 0 if
// none (read from /proc/locks, else from the pid the holder wrote).
long folder_lock_holder(const std::filesystem::path& lock_file);

// A manifest's entries, in the order written (empty when there is none).
// Entries that could name a file outside the folder (absolute, "..") or
// the lock and manifests themselves are dropped.
std::vector<std::string> read_manifest(const std::filesystem::path& manifest);

// Removes from `dir` the regular files (and then the emptied folders) that
// `manifest` lists, then the manifest; a listed path that is now a folder
// with other files, a symlink or another kind of file is not f111sim's and
// is left. Returns the relative paths removed.
std::vector<std::string> remove_manifest_outputs(const std::filesystem::path& dir,
                                                 const std::filesystem::path& manifest);

// Writes the manifest atomically (temporary + rename).
void write_manifest(const std::filesystem::path& manifest, const std::vector<std::string>& entries);

// A folder taken by a writer: its lock (and a shard's own beside the
// shared one), held while this lives.
struct FolderLease {
  FolderLock folder;
  std::optional<FolderLock> own;
  std::size_t removed = 0;  // files and folders of earlier runs removed
};

// Takes `dir` (which exists) for a writer: the folder lock (exclusive, or
// shared for one shard of a sharded batch, with `manifest`.lock exclusive
// beside it), or InputError naming the holder's pid; removes the files the
// earlier runs listed in `manifest` (with an exclusive lock and
// `clear_other_manifests`, every other manifest's too, the shards'
// included; a shard claims the whole run's and the merge's); then writes
// the manifest of `outputs`. Each step before any output is written.
FolderLease take_folder(const std::filesystem::path& dir, const std::string& what,
                        const std::string& manifest, const std::vector<std::string>& outputs,
                        LockMode mode, bool clear_other_manifests = true);

// The files a run writes in its folder: all.csv, the subset files and
// summary.json (the manifest's entries of `f111sim run`, and the paths no
// other output of the run may alias).
std::vector<std::string> run_output_files();

// True when `a` and `b` name the same file: the same inode when both
// exist, else the same lexically normal absolute path (symlinks resolved
// in the part that exists).
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace f111

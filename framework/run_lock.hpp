// One run at a time in a run folder. Two runs writing one folder interleave their rows into
// corrupt files, so a run holds an exclusive flock(2) on DIR/.lock while it writes, with its
// process id in the file for the message a second run gets. The kernel releases the lock when
// the holder dies however it dies, so a stale lock from a killed run is never an obstacle: the
// next run takes it over and says whose it was.
#pragma once

#include <functional>
#include <string>

namespace tidesurf {

class RunFolderLock {
 public:
  /// Lock `dir` (created if missing). Throws RunError naming the holder's process if another
  /// run holds it. `note` receives a line when a stale lock (a killed run's) was taken over.
  explicit RunFolderLock(const std::string& dir, std::string* note = nullptr);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// Exclusive use of a shared cache entry across processes and hosts (flock on `lock_path`,
/// which NFS emulates with byte-range locks): two MPI ranks that need the same bed take turns,
/// so the second loads the first one's file instead of building it again or writing over it.
/// Blocks until the lock is free; `on_wait` is called once first if another process holds it.
class CacheEntryLock {
 public:
  CacheEntryLock(const std::string& lock_path, const std::function<void()>& on_wait = {});
  ~CacheEntryLock();
  CacheEntryLock(const CacheEntryLock&) = delete;
  CacheEntryLock& operator=(const CacheEntryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tidesurf

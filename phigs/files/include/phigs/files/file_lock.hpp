#pragma once
/// \file The lock an archive file carries while a session has it open, so that two sessions
/// (two processes, or two interpreters in one process) never write the same archive.
///
/// The lock is an exclusive flock(2) on a sidecar file `PATH.lock`, not on the archive itself:
/// every write replaces the archive by renaming a new file over it, and a lock on the old inode
/// would not be seen by anyone opening the new one. flock and not fcntl: fcntl locks belong to
/// the process (a second session in the same process would get the lock) and are dropped when
/// any descriptor of the file is closed.
#include <string>

namespace phigs::files {

class FileLock {
 public:
  /// No lock.
  FileLock() = default;
  /// Locks `path` (a name of the file; links are followed, so every name of it shares the
  /// lock). Returns a lock that is not held() and sets `error` if another session holds it
  /// ("locked by another process/session ...") or flock fails (the OS's reason). Where no lock
  /// file can be created (a read-only or missing directory), the file cannot be replaced there
  /// either, since that needs the same directory: the lock is then held() without a file, and
  /// the writer reports the OS's reason. Special files (/dev/null) get no lock file.
  static FileLock acquire(const std::string& path, std::string& error);
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  /// Releases the lock and removes the lock file if this lock created it (or found it empty,
  /// left by a session that was killed).
  ~FileLock();
  /// Whether this object holds the lock.
  bool held() const noexcept { return held_; }

 private:
  void release() noexcept;
  int fd_ = -1;
  bool held_ = false;
  bool remove_ = false;
  std::string lockPath_;
};

/// Whether `a` and `b` are the same existing file (device and inode, links followed), so that
/// "a.phs", "./a.phs" and a link to it are recognised as one.
bool sameFile(const std::string& a, const std::string& b);

}  // namespace phigs::files

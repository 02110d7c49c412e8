#include <phigs/files/file_lock.hpp>
#include <phigs/files/output_file.hpp>

#include <cerrno>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phigs::files {

FileLock FileLock::acquire(const std::string& path, std::string& error) {
  FileLock lock;
  std::string target = resolveLinks(path, error);
  if (target.empty()) return lock;
  if (struct stat st{}; ::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    lock.held_ = true;  // /dev/null and the like are never replaced: no lock file next to them
    return lock;
  }
  lock.lockPath_ = target + ".lock";
  // A holder removes the lock file before it unlocks; whoever locked that removed inode must
  // notice (the path no longer names it) and start again on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    bool created = true;
    int fd = ::open(lock.lockPath_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0 && errno == EEXIST) {
      created = false;
      fd = ::open(lock.lockPath_.c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
      if (fd < 0 && errno == ENOENT) continue;  // removed in between
    }
    if (fd < 0) {
      // No lock file can be made here (read-only or missing directory, full disk): then no
      // archive can be written here either, and the writer reports why.
      lock.held_ = true;
      return lock;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd);
      error = e == EWOULDBLOCK ? "locked by another process/session (it holds '" + lock.lockPath_ + "')"
                               : "cannot lock '" + lock.lockPath_ + "': " + reason(e);
      return lock;
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || ::stat(lock.lockPath_.c_str(), &named) != 0 || held.st_dev != named.st_dev ||
        held.st_ino != named.st_ino) {
      ::close(fd);
      continue;
    }
    lock.fd_ = fd;
    lock.held_ = true;
    lock.remove_ = created || held.st_size == 0;
    return lock;
  }
  error = "cannot lock '" + lock.lockPath_ + "': it keeps being replaced";
  return lock;
}

FileLock::FileLock(FileLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      held_(std::exchange(other.held_, false)),
      remove_(std::exchange(other.remove_, false)),
      lockPath_(std::move(other.lockPath_)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    held_ = std::exchange(other.held_, false);
    remove_ = std::exchange(other.remove_, false);
    lockPath_ = std::move(other.lockPath_);
  }
  return *this;
}

FileLock::~FileLock() { release(); }

void FileLock::release() noexcept {
  if (fd_ >= 0) {
    if (remove_) ::unlink(lockPath_.c_str());  // still locked: nobody can be relying on this inode
    ::close(fd_);
  }
  fd_ = -1;
  held_ = false;
  remove_ = false;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace phigs::files

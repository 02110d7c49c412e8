#include <phigs/files/output_file.hpp>

#include "size_text.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ostream>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phigs::files {

std::string reason(int error) { return std::strerror(error); }

OutputBuffer::OutputBuffer(int fd, std::uint64_t maxBytes)
    : fd_(fd), maxBytes_(maxBytes), buffer_(std::size_t{1} << 16) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

OutputBuffer::~OutputBuffer() { drain(); }

bool OutputBuffer::writeAll(const char* data, std::size_t n) {
  if (error_ != 0) return false;
  if (n > maxBytes_ - written_) {
    overLimit_ = true;
    error_ = EFBIG;
    return false;
  }
  while (n > 0) {
    const ssize_t k = ::write(fd_, data, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
      return false;
    }
    data += k;
    n -= static_cast<std::size_t>(k);
    written_ += static_cast<std::uint64_t>(k);
  }
  return true;
}

bool OutputBuffer::drain() {
  const auto n = static_cast<std::size_t>(pptr() - pbase());
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return n == 0 ? error_ == 0 : writeAll(buffer_.data(), n);
}

OutputBuffer::int_type OutputBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize OutputBuffer::xsputn(const char* data, std::streamsize n) {
  if (error_ != 0) return 0;
  if (n > epptr() - pptr()) {
    if (!drain()) return 0;
    // A block larger than the buffer goes straight to the file.
    if (n >= epptr() - pptr()) return writeAll(data, static_cast<std::size_t>(n)) ? n : 0;
  }
  std::memcpy(pptr(), data, static_cast<std::size_t>(n));
  pbump(static_cast<int>(n));
  return n;
}

int OutputBuffer::sync() { return drain() ? 0 : -1; }

std::string flush(std::ostream& out) {
  errno = 0;
  out.flush();
  if (out) return {};
  if (const auto* buffer = dynamic_cast<const OutputBuffer*>(out.rdbuf()); buffer && buffer->error() != 0)
    return reason(buffer->error());
  return errno != 0 ? reason(errno) : "write error";
}

std::string resolveLinks(const std::string& path, std::string& error) {
  std::string current = path;
  for (int hops = 0; hops < 40; ++hops) {  // the kernel's own limit on a chain of links
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0) {
      if (errno == ENOENT) return current;  // a new file (or a link to one that is not there yet)
      error = reason(errno);
      return {};
    }
    if (!S_ISLNK(st.st_mode)) return current;
    std::string target(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 4096) + 1, '\0');
    const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
    if (n < 0) {
      error = reason(errno);
      return {};
    }
    target.resize(static_cast<std::size_t>(n));
    const std::size_t slash = current.rfind('/');
    if (target.front() == '/' || slash == std::string::npos)
      current = target;
    else
      current.replace(slash + 1, std::string::npos, target);
  }
  error = reason(ELOOP);
  return {};
}

bool isTemporaryOf(std::string_view name, std::string_view target, long& pid) {
  constexpr std::string_view marker = ".tmp-";
  if (name.size() <= target.size() + marker.size() || name.substr(0, target.size()) != target ||
      name.substr(target.size(), marker.size()) != marker)
    return false;
  const std::string_view rest = name.substr(target.size() + marker.size());  // PID or PID-N
  const std::size_t dash = rest.find('-');
  const std::string_view digits = rest.substr(0, dash);
  const std::string_view counter = dash == std::string_view::npos ? std::string_view("0") : rest.substr(dash + 1);
  const auto allDigits = [](std::string_view s) {
    return !s.empty() && s.size() < 19 && s.find_first_not_of("0123456789") == std::string_view::npos;
  };
  if (!allDigits(digits) || !allDigits(counter)) return false;
  pid = std::stol(std::string(digits));
  return true;
}

namespace {

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string baseName(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// A killed writer cannot remove its temporary file; the next writer of the same target does,
/// when the process that made it is gone (kill(pid, 0) says ESRCH).
void removeStaleTemporaries(const std::string& target) {
  const std::string directory = directoryOf(target);
  const std::string base = baseName(target);
  DIR* dir = ::opendir(directory.c_str());
  if (!dir) return;
  const long self = static_cast<long>(::getpid());
  while (const dirent* entry = ::readdir(dir)) {
    long pid = 0;
    if (!isTemporaryOf(entry->d_name, base, pid) || pid == self || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlinkat(::dirfd(dir), entry->d_name, 0);
  }
  ::closedir(dir);
}

/// Runs `fill` into `fd`; "" or the reason it failed. `fill` may throw: the caller cleans up.
/// `replacing`: the target is untouched on failure (a temporary file is being written).
std::string fillDescriptor(int fd, const std::function<void(std::ostream&)>& fill, std::uint64_t maxBytes,
                           bool replacing) {
  OutputBuffer buffer(fd, maxBytes);
  std::ostream out(&buffer);
  fill(out);
  out.flush();
  if (buffer.overLimit())
    return "it would be larger than the limit of " + sizeText(maxBytes) + " of files phigs reads back" +
           (replacing ? "; nothing was written" : "");
  if (buffer.error() != 0) return reason(buffer.error());
  if (!out) return "write error";
  return {};
}

std::string writeDirectly(const std::string& path, const std::string& target,
                          const std::function<void(std::ostream&)>& fill, std::uint64_t maxBytes) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return "cannot write '" + path + "': " + reason(errno);
  std::string failure;
  try {
    failure = fillDescriptor(fd, fill, maxBytes, false);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0 && failure.empty()) failure = reason(errno);
  return failure.empty() ? failure : "cannot write '" + path + "': " + failure;
}

}  // namespace

namespace {
/// Why `target` (links followed) cannot be replaced through a temporary, or "".
std::string checkReplaceable(const std::string& target, const struct stat& st, bool exists) {
  if (exists && S_ISDIR(st.st_mode)) return reason(EISDIR);
  // Root may write anything, so access() alone would not refuse a read-only file for root.
  if (exists && (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0) return reason(EACCES) + " (the file is read-only)";
  if (exists && ::access(target.c_str(), W_OK) != 0) return reason(errno);
  return {};
}
}  // namespace

Replacement Replacement::begin(const std::string& path, std::string& error) {
  Replacement r;
  r.path_ = path;
  const auto fail = [&](const std::string& why) {
    error = "cannot write '" + path + "': " + why;
    return std::move(r);
  };
  std::string linkError;
  r.target_ = resolveLinks(path, linkError);
  if (r.target_.empty()) return fail(linkError);
  struct stat st {};
  const bool exists = ::stat(r.target_.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) return fail(reason(errno));
  if (exists && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return fail("not a regular file");
  if (const std::string why = checkReplaceable(r.target_, st, exists); !why.empty()) return fail(why);
  removeStaleTemporaries(r.target_);
  static std::atomic<unsigned> counter{0};
  const std::string temporary = r.target_ + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, exists ? 0600 : 0666);
  if (fd < 0) return fail("cannot create a temporary file in '" + directoryOf(r.target_) + "': " + reason(errno));
  r.temporary_ = temporary;
  r.fd_ = fd;
  if (exists) {
    // The new file takes the old one's place: owner first (a chown clears set-id bits), then mode.
    // Only root may give a file away; a user keeps the group where allowed.
    if ((st.st_uid != ::geteuid() || st.st_gid != ::getegid()) && ::fchown(fd, st.st_uid, st.st_gid) != 0)
      (void)::fchown(fd, static_cast<uid_t>(-1), st.st_gid);
    if (::fchmod(fd, st.st_mode & 07777) != 0) {
      const int e = errno;
      r.discard();
      return fail(reason(e));
    }
  }
  error.clear();
  return r;
}

Replacement::Replacement(Replacement&& other) noexcept
    : path_(std::move(other.path_)),
      target_(std::move(other.target_)),
      temporary_(std::move(other.temporary_)),
      fd_(other.fd_) {
  other.fd_ = -1;
}

Replacement::~Replacement() { discard(); }

void Replacement::discard() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temporary_.c_str());
  fd_ = -1;
}

std::string Replacement::commit() {
  if (fd_ < 0) return "cannot write '" + path_ + "': nothing to commit";
  const auto fail = [this](const std::string& why) {
    discard();
    return "cannot write '" + path_ + "': " + why;
  };
  // On disk before the rename, so a power cut cannot leave the new name on empty blocks. The
  // descriptor reaches the data a writer wrote by name: the same file.
  if (::fsync(fd_) != 0) return fail(reason(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(temporary_.c_str());
    return "cannot write '" + path_ + "': " + reason(e);
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int e = errno;
    ::unlink(temporary_.c_str());
    return "cannot write '" + path_ + "': cannot rename '" + temporary_ + "' over it: " + reason(e);
  }
  if (const int dir = ::open(directoryOf(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
    (void)::fsync(dir);  // the rename itself durable; a failure here changes nothing on disk
    ::close(dir);
  }
  return {};
}

std::string writeFile(const std::string& path, const std::function<void(std::ostream&)>& fill, std::uint64_t maxBytes) {
  const auto fail = [&path](const std::string& why) { return "cannot write '" + path + "': " + why; };
  std::string linkError;
  const std::string target = resolveLinks(path, linkError);
  if (target.empty()) return fail(linkError);
  struct stat st {};
  const bool exists = ::stat(target.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) return fail(reason(errno));
  // /dev/null, FIFOs, terminals: nothing to replace, and renaming over them would be wrong.
  if (exists && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return writeDirectly(path, target, fill, maxBytes);
  std::string error;
  Replacement replacement = Replacement::begin(path, error);
  if (!replacement.open()) return error;
  std::string failure;
  failure = fillDescriptor(replacement.fd_, fill, maxBytes, true);  // may throw: the replacement discards
  if (!failure.empty()) {
    replacement.discard();
    return fail(failure);
  }
  return replacement.commit();
}

std::string writeFile(const std::string& path, std::string_view contents, std::uint64_t maxBytes) {
  return writeFile(
      path,
      [contents](std::ostream& out) { out.write(contents.data(), static_cast<std::streamsize>(contents.size())); },
      maxBytes);
}

}  // namespace phigs::files

#pragma once
/// \file Writing files the way every phigs output is written (archives, golden traces, PNGs):
/// a regular file is replaced atomically, so a crash leaves the old file or the new one, never
/// half of one; every failure names the OS's reason and leaves no temporary file behind.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace phigs::files {

/// The OS's text for the errno value `error` ("No space left on device").
std::string reason(int error);

/// A stream buffer that writes to a file descriptor (it does not own it) and remembers the
/// first failure, so the reason is still known when the stream is checked much later.
class OutputBuffer : public std::streambuf {
 public:
  /// Writes to `fd`; more than `maxBytes` in all is a failure (EFBIG) and nothing more is written.
  explicit OutputBuffer(int fd, std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max());
  ~OutputBuffer() override;
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;
  /// errno of the first failed write (EFBIG past the limit), 0 if none.
  int error() const noexcept { return error_; }
  /// Whether the writer went past `maxBytes`.
  bool overLimit() const noexcept { return overLimit_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* data, std::streamsize n) override;
  int sync() override;

 private:
  bool drain();
  bool writeAll(const char* data, std::size_t n);
  int fd_;
  std::uint64_t maxBytes_;
  std::uint64_t written_ = 0;
  int error_ = 0;
  bool overLimit_ = false;
  std::vector<char> buffer_;
};

/// Flushes `out`; returns "" or the OS's reason it failed (the remembered one when `out`
/// writes through an OutputBuffer, else errno's).
std::string flush(std::ostream& out);

/// Writes `path` with what `fill` writes to the stream it is given, at most `maxBytes`:
///  - a regular file (or a new one) is written to `PATH.tmp-PID-N` in the same directory,
///    flushed to disk and renamed over `path`; it keeps the old file's mode (and owner, where the
///    OS lets us), a read-only file (no write bit, even for root) is refused;
///  - a symbolic link is followed: its final target is replaced, the link stays;
///  - anything else that exists (/dev/null, a FIFO, a terminal) is written directly;
///  - before writing, temporary files of `path` left by processes that no longer run (killed
///    writers) are removed.
/// Returns "" or "cannot write 'PATH': REASON"; on failure a regular target is unchanged and the
/// temporary file is gone (a special file may have received part of the output).
std::string writeFile(const std::string& path, const std::function<void(std::ostream&)>& fill,
                      std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max());

/// A regular file being replaced by writeFile's rules, for writers that must open the file by
/// name themselves (VTK's movie writer): `begin` checks the target (links followed, read-only
/// refused, stale temporaries removed) and creates an empty temporary beside it with the old
/// file's owner and mode; the writer writes `temporary()`; `commit` makes it the target
/// atomically. A replacement that is not committed removes its temporary.
class Replacement {
 public:
  /// The replacement of `path`, or one that is not open() with `error` set ("cannot write
  /// 'PATH': REASON"). A special file (/dev/null, a FIFO) cannot be written by name through a
  /// temporary: it is refused.
  static Replacement begin(const std::string& path, std::string& error);
  Replacement(Replacement&& other) noexcept;
  Replacement& operator=(Replacement&&) = delete;
  ~Replacement();
  bool open() const noexcept { return fd_ >= 0; }
  const std::string& temporary() const noexcept { return temporary_; }
  /// Flushes the temporary to disk and renames it over the target; "" or why not (the
  /// temporary is then gone and the target unchanged).
  std::string commit();
  /// Removes the temporary (the target stays as it was).
  void discard() noexcept;

 private:
  friend std::string writeFile(const std::string&, const std::function<void(std::ostream&)>&, std::uint64_t);
  Replacement() = default;
  std::string path_, target_, temporary_;
  int fd_ = -1;
};

/// writeFile with fixed contents.
std::string writeFile(const std::string& path, std::string_view contents,
                      std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max());

/// The file `path` names once symbolic links are followed (also when the last target does not
/// exist yet); "" and `error` set (the OS's reason) if the chain cannot be followed.
std::string resolveLinks(const std::string& path, std::string& error);

/// Whether `name` (a file name without directory) is a temporary file writeFile made for the
/// target named `target` (also without directory); `pid` receives the writer's process id.
bool isTemporaryOf(std::string_view name, std::string_view target, long& pid);

}  // namespace phigs::files

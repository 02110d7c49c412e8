#include <phigs/files/input_file.hpp>
#include <phigs/files/output_file.hpp>

#include "size_text.hpp"

#include <cerrno>
#include <cstdint>
#include <istream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace phigs::files {

namespace {

constexpr std::size_t chunk = std::size_t{1} << 16;

ReadResult tooLarge(const std::string& name, std::size_t maxBytes) {
  ReadResult r;
  r.tooLarge = true;
  r.error = "cannot read '" + name + "': it is larger than the limit of " + sizeText(maxBytes);
  return r;
}

ReadResult failed(const std::string& name, int error) {
  ReadResult r;
  r.error = "cannot read '" + name + "': " + reason(error);
  return r;
}

/// The one read loop: `readSome(buffer, n)` returns the bytes read, 0 at the end, -1 on error.
template <class ReadSome>
ReadResult readBounded(const std::string& name, std::size_t maxBytes, std::size_t expected, ReadSome readSome) {
  ReadResult r;
  r.text.reserve(expected);
  char buffer[chunk];
  for (;;) {
    const long n = readSome(buffer, sizeof buffer);
    if (n < 0) return failed(name, errno != 0 ? errno : EIO);
    if (n == 0) return r;
    if (static_cast<std::size_t>(n) > maxBytes - r.text.size()) return tooLarge(name, maxBytes);
    r.text.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

ReadResult readFile(const std::string& path, std::size_t maxBytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return failed(path, errno);
  struct stat st {};
  ReadResult r;
  if (::fstat(fd, &st) != 0) {
    r = failed(path, errno);
  } else if (S_ISDIR(st.st_mode)) {
    r = failed(path, EISDIR);
  } else if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > maxBytes) {
    r = tooLarge(path, maxBytes);  // refused without reading it
  } else {
    const std::size_t expected = S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0;
    r = readBounded(path, maxBytes, expected, [fd](char* buffer, std::size_t n) -> long {
      for (;;) {
        const ssize_t k = ::read(fd, buffer, n);
        if (k >= 0 || errno != EINTR) return static_cast<long>(k);
      }
    });
  }
  ::close(fd);
  return r;
}

ReadResult readStream(std::istream& in, const std::string& name, std::size_t maxBytes) {
  return readBounded(name, maxBytes, 0, [&in](char* buffer, std::size_t n) -> long {
    if (!in) return in.bad() ? (errno = EIO, -1) : 0;
    errno = 0;
    in.read(buffer, static_cast<std::streamsize>(n));
    if (in.bad()) return -1;
    return static_cast<long>(in.gcount());
  });
}

}  // namespace phigs::files

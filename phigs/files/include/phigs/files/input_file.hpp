#pragma once
/// \file Reading an input file whole, with a size limit: every file phigs reads (programs,
/// archives, golden traces) goes through here, so none can exhaust memory (/dev/zero, a
/// 100 GB file) and every failure names the OS's reason.
#include <cstddef>
#include <iosfwd>
#include <string>

namespace phigs::files {

/// What readFile found.
struct ReadResult {
  std::string text;       ///< the contents (empty on failure)
  std::string error;      ///< "" or "cannot read 'PATH': REASON" (also "... larger than the limit")
  bool tooLarge = false;  ///< the input has more than the limit (error says so too)
  explicit operator bool() const noexcept { return error.empty(); }
};

/// Reads `path` whole. More than `maxBytes` is refused: from the file's size before reading
/// when it has one, else (a pipe, a device) as soon as the limit is passed. A directory is
/// an error (EISDIR).
ReadResult readFile(const std::string& path, std::size_t maxBytes);

/// The same for a stream (standard input); `name` is what messages call it.
ReadResult readStream(std::istream& in, const std::string& name, std::size_t maxBytes);

}  // namespace phigs::files

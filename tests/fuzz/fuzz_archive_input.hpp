#pragma once
// One fuzz input through the archive reader, as OPEN ARCHIVE FILE reads a file: the input is
// the body of an archive that the harness seals itself (header, count, checksum), so that the
// mutations reach the statements instead of dying at the seal: a forged archive. Shared by the
// libFuzzer target and the corpus test. Findings: a crash, a sanitizer report, an error without
// a diagnostic, or any file created in the working directory (reading never writes).
#include <phigs/script/archive.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace phigs::fuzz {

/// `body` sealed as the archive writer seals it, counting its OPEN STRUCTURE lines.
inline std::string sealedArchive(const std::string& body) {
  const std::string text = "// ARCHIVE STRUCTURES: the structure store as a structure program.\n" + body +
                           (body.empty() || body.back() == '\n' ? "" : "\n");
  std::uint64_t hash = 14695981039346656037ull;
  for (char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::size_t count = 0;
  for (std::size_t at = text.find("OPEN STRUCTURE"); at != std::string::npos; at = text.find("OPEN STRUCTURE", at + 1))
    ++count;
  char seal[96];
  std::snprintf(seal, sizeof seal, "// END OF ARCHIVE: %zu structures, fnv1a64 %016llx\n", count,
                static_cast<unsigned long long>(hash));
  return text + seal;
}

/// Reads the sealed input; aborts on a finding. Returns true if the archive was accepted.
inline bool readArchiveInput(const std::uint8_t* data, std::size_t size) {
  const script::SourceFile file{"fuzz-archive.phs",
                                sealedArchive(std::string(reinterpret_cast<const char*>(data), size))};
  bool accepted = true;
  try {
    (void)script::readArchive(file);
  } catch (const script::ScriptError& e) {
    accepted = false;
    if (e.diagnostic().empty()) std::abort();  // every refusal must explain itself
  }
  std::error_code error;
  if (!std::filesystem::is_empty(std::filesystem::current_path(), error) && !error) {
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::current_path()))
      std::fprintf(stderr, "reading an archive created %s in the working directory\n", entry.path().c_str());
    std::abort();
  }
  return accepted;
}

}  // namespace phigs::fuzz

#pragma once
/// \file Archive files as PHIGS opens, writes and reads them: the part of OPEN ARCHIVE FILE,
/// ARCHIVE … and DELETE … FROM ARCHIVE that is about one file, shared by the structure
/// programs' statements and the C binding. (Which archive identifiers are open, and how many,
/// is the session's business.)
#include <phigs/files/file_lock.hpp>
#include <phigs/phigs.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace phigs::script {

/// Archive files a session may have open at once (error 401 beyond).
inline constexpr std::size_t maxOpenArchives = Phigs::maxOpenArchiveFiles;

/// An open archive file: where it is and the structures it holds (read when opened; written
/// back, atomically, by every function that changes it), locked against other sessions for as
/// long as it is open.
struct ArchiveFile {
  std::string path;
  ArchivedStructures structures;
  files::FileLock lock;
};

/// What an archive function did: the ISO error (None on success) and, with it, the reason in
/// words for the user, as the detail lines of a structure program's error message (indented
/// two spaces, or a located diagnostic).
struct ArchiveResult {
  ErrorCode error = ErrorCode::None;
  std::string note;
};

/// OPEN ARCHIVE FILE's file part: locks `path`, then reads it (error 403 NotAnArchive when it
/// is not a sealed archive or is too large), or creates it empty when it does not exist; error
/// 400 ArchiveCannotOpen when it cannot be locked, read or created.
ArchiveResult openArchiveFile(const std::string& path, ArchiveFile& archive);

/// Replaces the archive's structures by `updated`, writing the file first; error 400 (with
/// the reason) and no change if the file cannot be written.
ArchiveResult commitArchive(ArchiveFile& archive, ArchivedStructures updated);

/// ARCHIVE STRUCTURES and its variants: the structures `ids` of `phigs`'s store are written
/// to the archive. Identifiers already in the archive are conflicts, resolved by the archival
/// flag of SET CONFLICT RESOLUTION (ABANDON: error 405, nothing written; MAINTAIN: the
/// archive's copy stays; UPDATE: replaced). Identifiers not in the store are skipped; when one
/// of `requested` is missing, `missingRequested` is set (ISO warning 200, the others archived).
ArchiveResult archiveStructures(const Phigs& phigs, ArchiveFile& archive, const std::vector<StructureId>& ids,
                                const std::vector<StructureId>& requested, bool& missingRequested);

/// The structures ARCHIVE STRUCTURE NETWORKS archives: each root's network, each structure once.
std::vector<StructureId> networksOf(const StructureStore& store, const std::vector<StructureId>& roots);

/// The network the archive's structures form, as a session of its own holding them (and empty
/// structures for the ones they execute that the archive lacks), reporting no errors: what
/// RETRIEVE PATHS TO ANCESTORS / DESCENDANTS, DELETE STRUCTURE NETWORKS FROM ARCHIVE and
/// INQUIRE CONFLICTING STRUCTURES IN NETWORK look at.
std::unique_ptr<Phigs> archivedNetwork(const ArchivedStructures& structures);

}  // namespace phigs::script

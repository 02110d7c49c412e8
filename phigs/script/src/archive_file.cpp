#include <phigs/script/archive_file.hpp>

#include <phigs/files/input_file.hpp>
#include <phigs/script/archive.hpp>
#include <phigs/script/source.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <system_error>
#include <utility>

namespace phigs::script {

ArchiveResult openArchiveFile(const std::string& path, ArchiveFile& archive) {
  // Locked before it is read, so that no other session writes it between our read and our writes.
  std::string lockError;
  ArchiveFile opened{path, {}, files::FileLock::acquire(path, lockError)};
  if (!opened.lock.held()) return {ErrorCode::ArchiveCannotOpen, "  '" + path + "': " + lockError};
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    // ISO: an archive file that does not exist is created, empty.
    const std::string failure = writeArchiveFile(path, opened.structures);
    if (!failure.empty()) return {ErrorCode::ArchiveCannotOpen, "  " + failure};
    archive = std::move(opened);
    return {};
  }
  files::ReadResult read = files::readFile(path, maxSourceBytes);
  if (read.tooLarge)
    return {ErrorCode::NotAnArchive, "  " + path + ": larger than the " + std::to_string(maxSourceBytes >> 20) +
                                         " MiB limit of structure programs"};
  if (!read) return {ErrorCode::ArchiveCannotOpen, "  " + read.error};
  const SourceFile source{path, std::move(read.text)};
  try {
    opened.structures = readArchive(source);
  } catch (const ScriptError& e) {
    return {ErrorCode::NotAnArchive, e.diagnostic()};
  }
  archive = std::move(opened);
  return {};
}

ArchiveResult commitArchive(ArchiveFile& archive, ArchivedStructures updated) {
  const std::string failure = writeArchiveFile(archive.path, updated);
  if (!failure.empty()) return {ErrorCode::ArchiveCannotOpen, "  " + failure};
  archive.structures = std::move(updated);
  return {};
}

ArchiveResult archiveStructures(const Phigs& phigs, ArchiveFile& archive, const std::vector<StructureId>& ids,
                                const std::vector<StructureId>& requested, bool& missingRequested) {
  const StructureStore& store = phigs.store();
  const ConflictResolution resolution = phigs.inquireConflictResolution().first;
  bool conflict = false;
  for (StructureId id : ids) conflict = conflict || (store.exists(id) && archive.structures.contains(id));
  missingRequested = false;
  if (conflict && resolution == ConflictResolution::Abandon) return {ErrorCode::ArchiveConflictAbandon, {}};
  ArchivedStructures updated = archive.structures;
  for (StructureId id : ids) {
    if (!store.exists(id)) continue;
    if (updated.contains(id) && resolution == ConflictResolution::Maintain) continue;
    updated[id] = store.find(id)->elements();
  }
  missingRequested =
      std::any_of(requested.begin(), requested.end(), [&store](StructureId id) { return !store.exists(id); });
  return commitArchive(archive, std::move(updated));
}

std::vector<StructureId> networksOf(const StructureStore& store, const std::vector<StructureId>& roots) {
  std::vector<StructureId> ids;
  std::set<StructureId> seen;
  for (StructureId root : roots)
    for (StructureId id : store.network(root))
      if (seen.insert(id).second) ids.push_back(id);
  return ids;
}

std::unique_ptr<Phigs> archivedNetwork(const ArchivedStructures& structures) {
  auto network = std::make_unique<Phigs>();
  network->setErrorHandler([](ErrorCode, std::string_view) {});
  network->retrieveAllStructures(structures);
  return network;
}

}  // namespace phigs::script

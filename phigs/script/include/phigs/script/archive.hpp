#pragma once
/// \file ARCHIVE STRUCTURES as a structure program: the store (and the workstations' postings
/// and tables) written so that running the text rebuilds them exactly.
#include <phigs/phigs.hpp>
#include <phigs/script/source.hpp>

#include <iosfwd>
#include <string>

namespace phigs::script {

/// The shortest decimal text that reads back as exactly `v` (at most 17 significant digits;
/// -0 stays "-0"). Every number an archive writes goes through here.
std::string exactNumber(double v);

/// A string literal that the lexer reads back as `text` (quotes, backslashes and control
/// characters escaped).
std::string quoted(const std::string& text);

/// The statement that creates `element`, with matrices written inline as [16 numbers] and
/// the matrix name, if any, as a trailing comment ("... // L41"). Used by INQUIRE ... CONTENT.
std::string describeElement(const Element& element);

/// Writes the program: every structure in ascending identifier order (named matrices as
/// MATRIX definitions just before the element that uses them), then every open workstation
/// with its non-default tables and its postings in traversal order.
void writeArchive(std::ostream& out, const Phigs& phigs);

/// writeArchive into a file as phigs::files::writeFile does (atomically for a regular file).
/// An archive larger than maxSourceBytes is refused (nothing is written: no reader could open
/// it). Returns an empty string or the reason it failed, with the OS's words.
std::string writeArchiveFile(const std::string& path, const Phigs& phigs);

/// The same for a set of archived structures alone (no workstations): what OPEN ARCHIVE FILE
/// keeps and ARCHIVE STRUCTURES writes back. A structure that an archived one executes but that
/// is not archived itself is not written (reading the file creates it empty, as EXECUTE
/// STRUCTURE always does, but it is not one of the archive's structures).
std::string writeArchiveFile(const std::string& path, const ArchivedStructures& structures);

/// Reads an archive as OPEN ARCHIVE FILE does. The file must start with the archive header and
/// end with the seal line writeArchive puts last (its structure count and checksum), so a file
/// that was cut short or changed is refused before anything runs; then the program is run, with
/// every PHIGS error fatal, in a scratch session. Throws ScriptError located in `file` (line and
/// column of the damage where it can be found). Returns the structures only, those the file
/// opens (the seal's count must match them); an archive's workstation part is for `phigs run`.
ArchivedStructures readArchive(const SourceFile& file);

}  // namespace phigs::script

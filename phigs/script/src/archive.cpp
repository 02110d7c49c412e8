#include <phigs/script/archive.hpp>

#include <phigs/script/element_statements.hpp>

#include <phigs/number_text.hpp>

#include <phigs/files/output_file.hpp>

#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>

#include <charconv>
#include <cstdint>
#include <streambuf>
#include <string_view>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ostream>
#include <set>
#include <sstream>
#include <system_error>
#include <type_traits>

namespace phigs::script {

std::string exactNumber(double v) { return exactText(v); }

std::string quoted(const std::string& text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out = "\"";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (u < 0x20 || u == 0x7F) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

bool isIdentifier(const std::string& name) {
  if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string literal(const Matrix4& m) {
  const RowMajor4 v = toRowMajor(m);
  std::string out = "[";
  for (std::size_t i = 0; i < 16; ++i) out += (i == 0 ? "" : i % 4 == 0 ? "; " : " ") + exactNumber(v[i]);
  return out + "]";
}

std::string literal(const Matrix3& m) {
  const RowMajor3 v = toRowMajor(m);
  std::string out = "[";
  for (std::size_t i = 0; i < 9; ++i) out += (i == 0 ? "" : i % 3 == 0 ? "; " : " ") + exactNumber(v[i]);
  return out + "]";
}

/// The name and inline literal of a transformation element's matrix, if it is one.
bool transformation(const Element& element, std::string& name, std::string& literalText) {
  return std::visit(
      [&](const auto& e) {
        if constexpr (requires {
                        e.matrix;
                        e.name;
                      }) {
          name = e.name;
          literalText = literal(e.matrix);
          return true;
        } else {
          return false;
        }
      },
      element);
}

/// One element as statement text. `matrixText` is how a transformation's matrix is written
/// (its name, or an inline literal).
std::string statement(const Element& element, const std::string& matrixText) {
  const argument::ArchiveContext context{matrixText};
  return std::visit([&](const auto& e) { return elementStatementText(e, context); }, element);
}

}  // namespace

std::string describeElement(const Element& element) {
  std::string name, literalText;
  const bool isTransformation = transformation(element, name, literalText);
  std::string out = statement(element, literalText);
  if (isTransformation && !name.empty()) out += " // " + name;
  return out;
}

namespace {

/// FNV-1a, 64 bit: detects damage to an archive (not an adversary), in one pass, no dependency.
class Fnv1a {
 public:
  void add(const char* data, std::size_t size) noexcept {
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= static_cast<unsigned char>(data[i]);
      hash_ *= 1099511628211ull;
    }
  }
  std::uint64_t value() const noexcept { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

/// Forwards everything to another buffer, hashing it on the way.
class HashingBuffer : public std::streambuf {
 public:
  explicit HashingBuffer(std::streambuf* target) : target_(target) {}
  std::uint64_t hash() const noexcept { return hash_.value(); }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    hash_.add(&ch, 1);
    return target_->sputc(ch);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    hash_.add(s, static_cast<std::size_t>(n));
    return target_->sputn(s, n);
  }

 private:
  std::streambuf* target_;
  Fnv1a hash_;
};

constexpr std::string_view archiveHeader = "// ARCHIVE STRUCTURES: the structure store as a structure program.\n";
constexpr std::string_view trailerStart = "// END OF ARCHIVE: ";

std::string hex16(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

/// Writes the structures `only` names (all if it is null) and the workstations; returns how
/// many structures it wrote.
std::size_t writeArchiveBody(std::ostream& out, const Phigs& phigs, const ArchivedStructures* only);

/// The archive with its seal: the structure count and the checksum of everything before it.
void writeSealedArchive(std::ostream& out, const Phigs& phigs, const ArchivedStructures* only) {
  HashingBuffer hashing(out.rdbuf());
  std::ostream hashed(&hashing);
  const std::size_t count = writeArchiveBody(hashed, phigs, only);
  if (!hashed) out.setstate(std::ios::badbit);
  // The last line seals the archive: a cut-short or changed file no longer matches it.
  out << trailerStart << count << " structures, fnv1a64 " << hex16(hashing.hash()) << '\n';
}

}  // namespace

void writeArchive(std::ostream& out, const Phigs& phigs) { writeSealedArchive(out, phigs, nullptr); }

namespace {

std::size_t writeArchiveBody(std::ostream& out, const Phigs& phigs, const ArchivedStructures* only) {
  out << archiveHeader
      << "// Rebuild it with `phigs run FILE`. Numbers are exact (shortest round-trip form). The\n"
         "// last line seals the file for OPEN ARCHIVE FILE; edit a copy, not an archive.\n";
  const StructureStore& store = phigs.store();
  std::size_t count = 0;
  for (StructureId id : store.identifiers()) {
    // A structure that is only executed, not archived, is not written: reading the archive
    // creates it empty, as EXECUTE STRUCTURE does, but it is not one of the archive's.
    if (only && !only->contains(id)) continue;
    ++count;
    out << "\nOPEN STRUCTURE (" << toInt(id) << ")\n";
    for (const Element& element : store.find(id)->elements()) {
      std::string name, literalText;
      if (transformation(element, name, literalText)) {
        if (isIdentifier(name)) {
          out << "MATRIX " << name << " = " << literalText << '\n';
          out << statement(element, name) << '\n';
        } else {
          if (!name.empty())
            out << "// the matrix name " << quoted(name) << " is not an identifier and is not archived\n";
          out << statement(element, literalText) << '\n';
        }
      } else {
        out << statement(element, {}) << '\n';
      }
    }
    out << "CLOSE STRUCTURE\n";
  }
  const Workstation defaults(WorkstationId{0}, "");
  for (WorkstationId wsId : phigs.inquireOpenWorkstations()) {
    const Workstation& ws = *phigs.workstation(wsId);
    const int n = toInt(wsId);
    out << "\nOPEN WORKSTATION (" << n << ")\n";
    // Only entries that differ from a fresh workstation's (view 0 is predefined, not settable).
    for (const auto& [index, c] : ws.colourTable())
      if (const auto d = defaults.colourTable().find(index); d == defaults.colourTable().end() || !(d->second == c))
        out << "SET COLOUR REPRESENTATION (" << n << ", " << index << ", (" << exactNumber(c.red) << ", "
            << exactNumber(c.green) << ", " << exactNumber(c.blue) << "))\n";
    // The model last: the entries above are in RGB, what the table holds and a fresh workstation reads.
    if (ws.colourModel() != defaults.colourModel())
      out << "SET COLOUR MODEL (" << n << ", " << toString(ws.colourModel()) << ")\n";
    for (const auto& [index, v] : ws.viewTable()) {
      if (const auto d = defaults.viewTable().find(index); d != defaults.viewTable().end() && d->second == v) continue;
      const Limit3& l = v.clipLimits;
      out << "SET VIEW REPRESENTATION 3 (" << n << ", " << index << ", " << literal(v.orientation) << ", "
          << literal(v.mapping) << ", (" << exactNumber(l.xmin) << ", " << exactNumber(l.xmax) << ", "
          << exactNumber(l.ymin) << ", " << exactNumber(l.ymax) << ", " << exactNumber(l.zmin) << ", "
          << exactNumber(l.zmax) << "), " << (v.xyClip ? "CLIP" : "NOCLIP") << ", " << (v.backClip ? "CLIP" : "NOCLIP")
          << ", " << (v.frontClip ? "CLIP" : "NOCLIP") << ")\n";
    }
    for (const auto& [index, p] : ws.patternTable()) {
      if (const auto d = defaults.patternTable().find(index); d != defaults.patternTable().end() && d->second == p)
        continue;
      out << "SET PATTERN REPRESENTATION (" << n << ", " << index << ", " << p.dx << ", " << p.dy << ", (";
      for (std::size_t k = 0; k < p.colours.size(); ++k) out << (k ? ", " : "") << p.colours[k];
      out << "))\n";
    }
    const BundleTables& bundles = ws.bundleTables();
    const BundleTables& predefined = defaults.bundleTables();
    auto changed = [](const auto& table, const auto& predefinedTable, auto write) {
      for (const auto& [index, b] : table)
        if (const auto d = predefinedTable.find(index); d == predefinedTable.end() || !(d->second == b))
          write(index, b);
    };
    changed(bundles.polyline, predefined.polyline, [&](int index, const PolylineBundle& b) {
      out << "SET POLYLINE REPRESENTATION (" << n << ", " << index << ", " << b.linetype << ", "
          << exactNumber(b.linewidthScaleFactor) << ", " << b.colourIndex << ")\n";
    });
    changed(bundles.polymarker, predefined.polymarker, [&](int index, const PolymarkerBundle& b) {
      out << "SET POLYMARKER REPRESENTATION (" << n << ", " << index << ", " << b.markerType << ", "
          << exactNumber(b.markerSizeScaleFactor) << ", " << b.colourIndex << ")\n";
    });
    changed(bundles.text, predefined.text, [&](int index, const TextBundle& b) {
      out << "SET TEXT REPRESENTATION (" << n << ", " << index << ", " << b.font << ", " << toString(b.precision)
          << ", " << exactNumber(b.characterExpansionFactor) << ", " << exactNumber(b.characterSpacing) << ", "
          << b.colourIndex << ")\n";
    });
    changed(bundles.interior, predefined.interior, [&](int index, const InteriorBundle& b) {
      out << "SET INTERIOR REPRESENTATION (" << n << ", " << index << ", " << toString(b.style) << ", " << b.styleIndex
          << ", " << b.colourIndex << ")\n";
    });
    changed(bundles.edge, predefined.edge, [&](int index, const EdgeBundle& b) {
      out << "SET EDGE REPRESENTATION (" << n << ", " << index << ", " << toString(b.flag) << ", " << b.edgetype << ", "
          << exactNumber(b.edgewidthScaleFactor) << ", " << b.colourIndex << ")\n";
    });
    auto box = [](const Limit3& l) {
      return "(" + exactNumber(l.xmin) + ", " + exactNumber(l.xmax) + ", " + exactNumber(l.ymin) + ", " +
             exactNumber(l.ymax) + ", " + exactNumber(l.zmin) + ", " + exactNumber(l.zmax) + ")";
    };
    if (!(ws.window() == defaults.window()))
      out << "SET WORKSTATION WINDOW 3 (" << n << ", " << box(ws.window()) << ")\n";
    if (!(ws.viewport() == defaults.viewport()))
      out << "SET WORKSTATION VIEWPORT 3 (" << n << ", " << box(ws.viewport()) << ")\n";
    auto names = [](const NameSet& s) {
      const std::vector<int> v = s.names();
      std::string text = "(";
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + std::to_string(v[i]);
      return v.size() == 1 ? std::to_string(v[0]) : text + ")";
    };
    auto filterLine = [&](const char* statementName, const Filter& f) {
      if (!(f == Filter{}))
        out << statementName << " (" << n << ", " << names(f.inclusion) << ", " << names(f.exclusion) << ")\n";
    };
    filterLine("SET INVISIBILITY FILTER", ws.invisibilityFilter());
    filterLine("SET HIGHLIGHTING FILTER", ws.highlightingFilter());
    filterLine("SET PICK FILTER", ws.pickFilter());
    static constexpr const char* deferral[] = {"ASAP", "BNIG", "BNIL", "ASTI", "WAIT"};
    if (ws.deferralMode() != defaults.deferralMode())
      out << "SET DISPLAY UPDATE STATE (" << n << ", " << deferral[static_cast<int>(ws.deferralMode())] << ")\n";
    // The requested mode: it is current once the session that reads this updates.
    if (ws.hlhsrModeState().requested != defaults.hlhsrModeState().requested)
      out << "SET HLHSR MODE (" << n << ", " << ws.hlhsrModeState().requested << ")\n";
    // Posting in traversal order reproduces the order of equal priorities.
    for (const PostedStructure& p : ws.postedStructures())
      out << "POST STRUCTURE (" << n << ", " << toInt(p.structure) << ", " << exactNumber(p.priority) << ")\n";
  }
  return count;
}

}  // namespace

namespace {

/// Atomic (phigs::files::writeFile), and refused past maxSourceBytes: OPEN ARCHIVE FILE and
/// `phigs run` could not read a larger archive back.
std::string writeArchiveFileOf(const std::string& path, const Phigs& phigs, const ArchivedStructures* only) {
  return files::writeFile(
      path, [&](std::ostream& out) { writeSealedArchive(out, phigs, only); }, maxSourceBytes);
}

}  // namespace

std::string writeArchiveFile(const std::string& path, const Phigs& phigs) {
  return writeArchiveFileOf(path, phigs, nullptr);
}

std::string writeArchiveFile(const std::string& path, const ArchivedStructures& structures) {
  Phigs scratch;
  scratch.setErrorHandler([](ErrorCode, std::string_view) {});
  scratch.retrieveAllStructures(structures);  // also creates what they execute, empty
  return writeArchiveFileOf(path, scratch, &structures);
}

namespace {

/// The statements writeArchiveBody writes besides element statements (keep the two in step:
/// the round-trip tests write every element type and every workstation table).
constexpr std::string_view archiveSessionStatements[] = {"OPEN STRUCTURE",
                                                         "CLOSE STRUCTURE",
                                                         "OPEN WORKSTATION",
                                                         "SET COLOUR MODEL",
                                                         "SET COLOUR REPRESENTATION",
                                                         "SET VIEW REPRESENTATION 3",
                                                         "SET PATTERN REPRESENTATION",
                                                         "SET POLYLINE REPRESENTATION",
                                                         "SET POLYMARKER REPRESENTATION",
                                                         "SET TEXT REPRESENTATION",
                                                         "SET INTERIOR REPRESENTATION",
                                                         "SET EDGE REPRESENTATION",
                                                         "SET WORKSTATION WINDOW 3",
                                                         "SET WORKSTATION VIEWPORT 3",
                                                         "SET INVISIBILITY FILTER",
                                                         "SET HIGHLIGHTING FILTER",
                                                         "SET PICK FILTER",
                                                         "SET DISPLAY UPDATE STATE",
                                                         "SET HLHSR MODE",
                                                         "POST STRUCTURE"};

bool isElementStatement(std::string_view name) {
  for (int t = static_cast<int>(ElementType::Nil) + 1; t < elementTypeCount; ++t)
    if (functionName(static_cast<ElementType>(t)) == name) return true;
  return false;
}

bool isArchiveStatement(const Statement& st) {
  switch (st.kind) {
    case Statement::Kind::MatrixDefinition:
      return true;
    case Statement::Kind::For:
      return false;
    case Statement::Kind::Call:
      break;
  }
  for (std::string_view allowed : archiveSessionStatements)
    if (st.name == allowed) return true;
  return isElementStatement(st.name);
}

std::string describeKind(const Statement& st) {
  if (st.kind == Statement::Kind::For) return "a FOR loop";
  const std::string name = st.name.size() > 60 ? st.name.substr(0, 60) + "..." : st.name;
  return "the statement " + name;
}

}  // namespace

ArchivedStructures readArchive(const SourceFile& file) {
  const std::string& text = file.text;
  auto at = [&file](std::size_t offset, const std::string& message) {
    SourceLocation where{&file, offset, 1, 1};
    for (std::size_t i = 0; i < offset && i < file.text.size(); ++i) {
      if (file.text[i] == '\n') {
        ++where.line;
        where.column = 1;
      } else if ((static_cast<unsigned char>(file.text[i]) & 0xC0) != 0x80) {
        ++where.column;
      }
    }
    return ScriptError(where, message);
  };
  const std::string crlfHint = text.find("\r\n") == std::string::npos
                                   ? ""
                                   : "; the file has CRLF line ends, which phigs never writes (was it converted by "
                                     "an editor, or by git's autocrlf?)";
  if (text.compare(0, archiveHeader.size(), archiveHeader) != 0)
    throw at(0, "not a phigs archive: the first line must be '" +
                    std::string(archiveHeader.substr(0, archiveHeader.size() - 1)) + "'" + crlfHint);
  // The seal is the last line; everything before it is what its checksum covers.
  const std::size_t end = !text.empty() && text.back() == '\n' ? text.size() - 1 : text.size();
  const std::size_t lastLine = text.rfind('\n', end == 0 ? 0 : end - 1);
  const std::size_t sealStart = lastLine == std::string::npos ? 0 : lastLine + 1;
  const std::string_view seal(text.data() + sealStart, end - sealStart);
  if (seal.substr(0, trailerStart.size()) != trailerStart || text.back() != '\n')
    throw at(sealStart, "truncated archive: the last line is not the \"" + std::string(trailerStart) +
                            "...\" seal (the file was cut short or is not finished)");
  unsigned long long count = 0;
  char hash[17] = {};
  char extra = 0;
  const std::string sealText(seal.substr(trailerStart.size()));
  // %llu alone would read "-3" as 18446744073709551613: the count must start with a digit.
  if (sealText.empty() || !std::isdigit(static_cast<unsigned char>(sealText[0])) ||
      std::sscanf(sealText.c_str(), "%llu structures, fnv1a64 %16[0-9a-f]%c", &count, hash, &extra) != 2 ||
      std::strlen(hash) != 16)
    throw at(sealStart, "damaged archive: the seal line is malformed" + crlfHint);
  Fnv1a contents;
  contents.add(text.data(), sealStart);
  if (hex16(contents.value()) != hash)
    throw at(sealStart, "damaged archive: the contents do not match the checksum " + std::string(hash) +
                            " of the seal (the file was changed or corrupted after it was written)" + crlfHint);
  const Program program = parse(file);
  // Reading an archive only builds structures: a forged (re-sealed) file must not open, write or
  // delete files, sleep or loop when it is merely opened. Every statement is checked against
  // what writeArchiveBody writes before anything runs.
  for (const Statement& st : program.statements)
    if (!isArchiveStatement(st))
      throw ScriptError(st.where, "not allowed in an archive: " + describeKind(st) +
                                      " (an archive holds only structures, matrices and workstation tables)");
  Phigs scratch;
  // OPEN WORKSTATION lines of the archive open plain workstations: only the structures matter.
  scratch.registerWorkstationType(
      "archive", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "archive"); });
  ScriptOptions options;
  options.strict = true;
  options.defaultWorkstationType = "archive";
  options.allowArchiveFiles = false;  // never reached (checked above); a second guard
  std::ostringstream ignored;
  {
    Interpreter interpreter(scratch, options, {}, ignored, ignored);
    interpreter.run(program);
  }
  // The archive's structures are those it opens; the others in the scratch store were only
  // executed by them (created empty by EXECUTE STRUCTURE) and were not archived.
  std::set<StructureId> opened;
  for (const Statement& st : program.statements)
    if (st.kind == Statement::Kind::Call && st.name == "OPEN STRUCTURE" && st.args.size() == 1 &&
        st.args[0].kind == Expr::Kind::Number)
      opened.insert(StructureId{static_cast<int>(st.args[0].number)});
  if (opened.size() != count)
    throw at(sealStart, "damaged archive: the seal counts " + std::to_string(count) + " structures, the file opens " +
                            std::to_string(opened.size()));
  ArchivedStructures out;
  for (StructureId id : opened)
    if (const Structure* s = scratch.store().find(id)) out.emplace(id, s->elements());
  return out;
}

}  // namespace phigs::script

#include <phigs/script/archive.hpp>

#include <charconv>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <system_error>
#include <type_traits>
#include <unistd.h>

namespace phigs::script {

std::string exactNumber(double v) {
  // std::to_chars without a precision is the shortest text that reads back as exactly v
  // (and 30× faster than trying printf precisions one by one).
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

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

std::string point(const Point3& p) { return "(" + exactNumber(p.x) + ", " + exactNumber(p.y) + ", " + exactNumber(p.z) + ")"; }
std::string point(const Point2& p) { return "(" + exactNumber(p.x) + ", " + exactNumber(p.y) + ")"; }

template <class P>
std::string points(const std::vector<P>& ps) {
  std::string out = "(";
  for (std::size_t i = 0; i < ps.size(); ++i) out += (i ? ", " : "") + point(ps[i]);
  return out + ")";
}

std::string integers(const std::vector<int>& values) {
  std::string out = "(";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + std::to_string(values[i]);
  // A one-element list is written as a number: "(5)" would read back as a grouping anyway.
  return values.size() == 1 ? std::to_string(values[0]) : out + ")";
}

const char* composeWord(ComposeType t) {
  switch (t) {
    case ComposeType::Preconcatenate: return "PRECONCATENATE";
    case ComposeType::Postconcatenate: return "POSTCONCATENATE";
    case ComposeType::Replace: break;
  }
  return "REPLACE";
}

/// One element as statement text. `matrixText` is how a transformation's matrix is written
/// (its name, or an inline literal).
struct ElementWriter {
  std::string matrixText;

  std::string operator()(const SetLocalTransformation3& e) const { return "(" + matrixText + ", " + composeWord(e.compose) + ")"; }
  std::string operator()(const SetLocalTransformation& e) const { return "(" + matrixText + ", " + composeWord(e.compose) + ")"; }
  std::string operator()(const SetGlobalTransformation3&) const { return "(" + matrixText + ")"; }
  std::string operator()(const SetGlobalTransformation&) const { return "(" + matrixText + ")"; }
  std::string operator()(const ExecuteStructure& e) const { return "(" + std::to_string(toInt(e.structure)) + ")"; }
  std::string operator()(const Label& e) const { return "(" + std::to_string(e.label) + ")"; }
  std::string operator()(const ApplicationData& e) const { return "(" + quoted(e.data) + ")"; }
  template <class T>
    requires requires(T t) { t.points; }
  std::string operator()(const T& e) const { return points(e.points); }
  template <class T>
    requires requires(T t) { t.sets; }
  std::string operator()(const T& e) const {
    std::string out = "(";
    for (std::size_t i = 0; i < e.sets.size(); ++i) out += (i ? ", " : "") + points(e.sets[i]);
    return out + ")";
  }
  std::string operator()(const Text3& e) const {
    return "(" + point(e.position) + ", (" + point(e.directions[0]) + ", " + point(e.directions[1]) + "), " + quoted(e.text) + ")";
  }
  std::string operator()(const Text& e) const { return "(" + point(e.position) + ", " + quoted(e.text) + ")"; }
  template <class T>
    requires requires(T t) { t.index; }
  std::string operator()(const T& e) const { return "(" + std::to_string(e.index) + ")"; }
  template <class T>
    requires requires(T t) { t.factor; }
  std::string operator()(const T& e) const { return "(" + exactNumber(e.factor) + ")"; }
  std::string operator()(const SetLinetype& e) const { return "(" + std::to_string(e.linetype) + ")"; }
  std::string operator()(const SetMarkerType& e) const { return "(" + std::to_string(e.markerType) + ")"; }
  std::string operator()(const SetEdgetype& e) const { return "(" + std::to_string(e.edgetype) + ")"; }
  std::string operator()(const SetInteriorStyle& e) const { return "(" + std::string(toString(e.style)) + ")"; }
  std::string operator()(const SetEdgeFlag& e) const { return "(" + std::string(toString(e.flag)) + ")"; }
  std::string operator()(const SetTextPath& e) const { return "(" + std::string(toString(e.path)) + ")"; }
  std::string operator()(const SetCharacterHeight& e) const { return "(" + exactNumber(e.height) + ")"; }
  std::string operator()(const SetCharacterUpVector& e) const { return "(" + point(e.up) + ")"; }
  template <class T>
    requires requires(T t) { t.names; }
  std::string operator()(const T& e) const { return "(" + integers(e.names) + ")"; }
  std::string operator()(const SetPickIdentifier& e) const { return "(" + std::to_string(e.pickIdentifier) + ")"; }
  std::string operator()(const SetViewIndex& e) const { return "(" + std::to_string(e.viewIndex) + ")"; }
};

/// The name and inline literal of a transformation element's matrix, if it is one.
bool transformation(const Element& element, std::string& name, std::string& literalText) {
  return std::visit(
      [&](const auto& e) {
        if constexpr (requires { e.matrix; e.name; }) {
          name = e.name;
          literalText = literal(e.matrix);
          return true;
        } else {
          return false;
        }
      },
      element);
}

std::string statement(const Element& element, const std::string& matrixText) {
  return std::string(functionName(typeOf(element))) + " " + std::visit(ElementWriter{matrixText}, element);
}

} // namespace

std::string describeElement(const Element& element) {
  std::string name, literalText;
  const bool isTransformation = transformation(element, name, literalText);
  std::string out = statement(element, literalText);
  if (isTransformation && !name.empty()) out += " // " + name;
  return out;
}

void writeArchive(std::ostream& out, const Phigs& phigs) {
  out << "// ARCHIVE STRUCTURES: the structure store as a structure program.\n"
         "// Rebuild it with `phigs run FILE`. Numbers are exact (shortest round-trip form).\n";
  const StructureStore& store = phigs.store();
  for (StructureId id : store.identifiers()) {
    out << "\nOPEN STRUCTURE (" << toInt(id) << ")\n";
    for (const Element& element : store.find(id)->elements()) {
      std::string name, literalText;
      if (transformation(element, name, literalText)) {
        if (isIdentifier(name)) {
          out << "MATRIX " << name << " = " << literalText << '\n';
          out << statement(element, name) << '\n';
        } else {
          if (!name.empty()) out << "// the matrix name " << quoted(name) << " is not an identifier and is not archived\n";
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
    for (const auto& [index, v] : ws.viewTable()) {
      if (const auto d = defaults.viewTable().find(index); d != defaults.viewTable().end() && d->second == v) continue;
      const Limit3& l = v.clipLimits;
      out << "SET VIEW REPRESENTATION 3 (" << n << ", " << index << ", " << literal(v.orientation) << ", "
          << literal(v.mapping) << ", (" << exactNumber(l.xmin) << ", " << exactNumber(l.xmax) << ", "
          << exactNumber(l.ymin) << ", " << exactNumber(l.ymax) << ", " << exactNumber(l.zmin) << ", "
          << exactNumber(l.zmax) << "), " << (v.xyClip ? "CLIP" : "NOCLIP") << ", "
          << (v.backClip ? "CLIP" : "NOCLIP") << ", " << (v.frontClip ? "CLIP" : "NOCLIP") << ")\n";
    }
    auto box = [](const Limit3& l) {
      return "(" + exactNumber(l.xmin) + ", " + exactNumber(l.xmax) + ", " + exactNumber(l.ymin) + ", " +
             exactNumber(l.ymax) + ", " + exactNumber(l.zmin) + ", " + exactNumber(l.zmax) + ")";
    };
    if (!(ws.window() == defaults.window())) out << "SET WORKSTATION WINDOW 3 (" << n << ", " << box(ws.window()) << ")\n";
    if (!(ws.viewport() == defaults.viewport())) out << "SET WORKSTATION VIEWPORT 3 (" << n << ", " << box(ws.viewport()) << ")\n";
    auto names = [](const NameSet& s) {
      const std::vector<int> v = s.names();
      std::string text = "(";
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + std::to_string(v[i]);
      return v.size() == 1 ? std::to_string(v[0]) : text + ")";
    };
    auto filterLine = [&](const char* statementName, const Filter& f) {
      if (!(f == Filter{})) out << statementName << " (" << n << ", " << names(f.inclusion) << ", " << names(f.exclusion) << ")\n";
    };
    filterLine("SET INVISIBILITY FILTER", ws.invisibilityFilter());
    filterLine("SET HIGHLIGHTING FILTER", ws.highlightingFilter());
    filterLine("SET PICK FILTER", ws.pickFilter());
    static constexpr const char* deferral[] = {"ASAP", "BNIG", "BNIL", "ASTI", "WAIT"};
    if (ws.deferralMode() != defaults.deferralMode())
      out << "SET DISPLAY UPDATE STATE (" << n << ", " << deferral[static_cast<int>(ws.deferralMode())] << ")\n";
    // Posting in traversal order reproduces the order of equal priorities.
    for (const PostedStructure& p : ws.postedStructures())
      out << "POST STRUCTURE (" << n << ", " << toInt(p.structure) << ", " << exactNumber(p.priority) << ")\n";
  }
}

std::string writeArchiveFile(const std::string& path, const Phigs& phigs) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path temporary = target;
  temporary += ".tmp-" + std::to_string(::getpid());  // unique per process, same directory
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) return "cannot create " + temporary.string();
    writeArchive(file, phigs);
    file.flush();
    if (!file) {
      file.close();
      std::error_code ignored;
      fs::remove(temporary, ignored);
      return "cannot write " + temporary.string();
    }
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return "cannot rename " + temporary.string() + " to " + path + ": " + error.message();
  }
  return {};
}

} // namespace phigs::script

#pragma once
/// \file The statements and archive text of element types, from their descriptions: one
/// parser (argument::read) and one writer (argument::archiveText) per argument kind.
#include <phigs/element.hpp>
#include <phigs/script/archive.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/statements.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace phigs::script {

namespace argument {
using phigs::argument::Alignment;
using phigs::argument::BundleIndex;
using phigs::argument::ColourArray;
using phigs::argument::ColourIndex;
using phigs::argument::Coordinates;
using phigs::argument::Data;
using phigs::argument::Enumeration;
using phigs::argument::HalfSpaces;
using phigs::argument::Integer;
using phigs::argument::Matrix;
using phigs::argument::Names;
using phigs::argument::Number;
using phigs::argument::Numbers;
using phigs::argument::PointList;
using phigs::argument::PointListList;
using phigs::argument::Structure;
using phigs::argument::Text;
using phigs::argument::VectorPair;
using phigs::argument::ViewIndex;
using Args = std::span<const Expr>;

// ---- Parsers: each reads its value from the statement arguments it takes.
inline void read(Integer, const Interpreter& in, Args a, int& out) { out = in.integer(a[0]); }
inline void read(ColourIndex, const Interpreter& in, Args a, int& out) { out = in.integer(a[0]); }
inline void read(ViewIndex, const Interpreter& in, Args a, int& out) { out = in.integer(a[0]); }
inline void read(BundleIndex, const Interpreter& in, Args a, int& out) { out = in.integer(a[0]); }
inline void read(Number, const Interpreter& in, Args a, double& out) { out = in.number(a[0]); }
inline void read(Coordinates, const Interpreter& in, Args a, Point3& out) { out = in.point3(a[0]); }
inline void read(Coordinates, const Interpreter& in, Args a, Point2& out) { out = in.point2(a[0]); }
inline void read(VectorPair k, const Interpreter& in, Args a, std::array<Vector3, 2>& out) {
  if (a[0].kind != Expr::Kind::Tuple || a[0].items.size() != 2)
    throw ScriptError(a[0].where, "expected two " + std::string(k.what) + " " + std::string(k.usage));
  out = {in.point3(a[0].items[0]), in.point3(a[0].items[1])};
}
/// One point per argument (a single list of points is accepted too).
template <class P>
void read(PointList, const Interpreter& in, Args a, std::vector<P>& out) {
  constexpr bool threeD = std::is_same_v<P, Point3>;
  if (a.size() == 1 && a[0].kind == Expr::Kind::Tuple && !a[0].items.empty() &&
      a[0].items[0].kind == Expr::Kind::Tuple) {
    if constexpr (threeD)
      out = in.points3(a[0]);
    else
      out = in.points2(a[0]);
    return;
  }
  out.reserve(a.size());
  for (const Expr& e : a) {
    if constexpr (threeD)
      out.push_back(in.point3(e));
    else
      out.push_back(in.point2(e));
  }
}
template <class P>
void read(PointListList, const Interpreter& in, Args a, std::vector<std::vector<P>>& out) {
  for (const Expr& e : a) {
    if constexpr (std::is_same_v<P, Point3>)
      out.push_back(in.points3(e));
    else
      out.push_back(in.points2(e));
  }
}
/// One half-space per argument: (point, normal).
template <class H>
void read(HalfSpaces, const Interpreter& in, Args a, std::vector<H>& out) {
  for (const Expr& e : a) {
    if (e.kind != Expr::Kind::Tuple || e.items.size() != 2)
      throw ScriptError(e.where, "expected a half-space (point, normal)");
    if constexpr (std::is_same_v<H, HalfSpace3>)
      out.push_back({in.point3(e.items[0]), in.point3(e.items[1])});
    else
      out.push_back({in.point2(e.items[0]), in.point2(e.items[1])});
  }
}
inline void read(Text, const Interpreter& in, Args a, std::string& out) { out = in.string(a[0]); }
inline void read(Data, const Interpreter& in, Args a, std::string& out) { out = in.string(a[0]); }
inline void read(Structure, const Interpreter& in, Args a, StructureId& out) { out = StructureId{in.integer(a[0])}; }
inline void read(Names, const Interpreter& in, Args a, std::vector<int>& out) { out = in.integers(a[0]); }
inline void read(Numbers, const Interpreter& in, Args a, std::vector<double>& out) { out = in.numbers(a[0]); }
/// dx, dy, then the indices row by row (as SET PATTERN REPRESENTATION takes them).
inline void read(ColourArray, const Interpreter& in, Args a, ColourIndexArray& out) {
  out = {in.integer(a[0]), in.integer(a[1]), in.integers(a[2])};
}
/// The keyword table of E as Interpreter::keyword takes it.
template <class E>
const std::vector<std::vector<std::string>>& spellings() {
  static const std::vector<std::vector<std::string>> words = [] {
    std::vector<std::vector<std::string>> out;
    for (const auto& k : keywords(E{})) {
      out.emplace_back();
      for (std::string_view w : k.words)
        if (!w.empty()) out.back().emplace_back(w);
    }
    return out;
  }();
  return words;
}
template <class E>
E keywordValue(const Interpreter& in, const Expr& e, std::string_view what) {
  return keywords(E{})[static_cast<std::size_t>(in.keyword(e, spellings<E>(), std::string(what)))].value;
}
template <class E>
void read(Enumeration<E> k, const Interpreter& in, Args a, E& out) {
  out = keywordValue<E>(in, a[0], k.what);
}
inline void read(Alignment, const Interpreter& in, Args a, TextAlignment& out) {
  out = {keywordValue<HorizontalAlignment>(in, a[0], "horizontal text alignment"),
         keywordValue<VerticalAlignment>(in, a[1], "vertical text alignment")};
}
/// The matrix; its name goes to the kind's name field (see readArguments).
template <class NameField>
void read(Matrix<NameField>, const Interpreter& in, Args a, Matrix4& out) {
  out = in.matrix3D(a[0]);
}
template <class NameField>
void read(Matrix<NameField>, const Interpreter& in, Args a, Matrix3& out) {
  out = in.matrix2D(a[0]);
}

// ---- Writers: each writes its value as archive statements have it.
/// How a transformation element's matrix is written: its name, or an inline literal.
struct ArchiveContext {
  std::string matrixText;
};
inline std::string archivePoint(const Point3& p) {
  return "(" + exactNumber(p.x) + ", " + exactNumber(p.y) + ", " + exactNumber(p.z) + ")";
}
inline std::string archivePoint(const Point2& p) { return "(" + exactNumber(p.x) + ", " + exactNumber(p.y) + ")"; }
template <class P>
std::string archivePoints(const std::vector<P>& points) {
  std::string out;
  for (std::size_t i = 0; i < points.size(); ++i) out += (i ? ", " : "") + archivePoint(points[i]);
  return out;
}
using Context = ArchiveContext;
inline std::string archiveText(Integer, int v, const Context&) { return std::to_string(v); }
inline std::string archiveText(ColourIndex, int v, const Context&) { return std::to_string(v); }
inline std::string archiveText(ViewIndex, int v, const Context&) { return std::to_string(v); }
inline std::string archiveText(BundleIndex, int v, const Context&) { return std::to_string(v); }
inline std::string archiveText(Number, double v, const Context&) { return exactNumber(v); }
template <int N>
std::string archiveText(Coordinates, const glm::vec<N, double>& v, const Context&) {
  return archivePoint(v);
}
inline std::string archiveText(VectorPair, const std::array<Vector3, 2>& v, const Context&) {
  return "(" + archivePoint(v[0]) + ", " + archivePoint(v[1]) + ")";
}
template <class P>
std::string archiveText(PointList, const std::vector<P>& points, const Context&) {
  return archivePoints(points);
}
template <class P>
std::string archiveText(PointListList, const std::vector<std::vector<P>>& sets, const Context&) {
  std::string out;
  for (std::size_t i = 0; i < sets.size(); ++i) out += (i ? ", (" : "(") + archivePoints(sets[i]) + ")";
  return out;
}
template <class H>
std::string archiveText(HalfSpaces, const std::vector<H>& halfSpaces, const Context&) {
  std::string out;
  for (std::size_t i = 0; i < halfSpaces.size(); ++i)
    out += (i ? ", (" : "(") + archivePoint(halfSpaces[i].point) + ", " + archivePoint(halfSpaces[i].normal) + ")";
  return out;
}
inline std::string archiveText(Text, const std::string& s, const Context&) { return quoted(s); }
inline std::string archiveText(Data, const std::string& s, const Context&) { return quoted(s); }
inline std::string archiveText(Structure, StructureId id, const Context&) { return std::to_string(toInt(id)); }
/// A one-element list is written as a number: "(5)" would read back as a grouping anyway.
inline std::string archiveText(Names, const std::vector<int>& names, const Context&) {
  if (names.size() == 1) return std::to_string(names[0]);
  std::string out = "(";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + std::to_string(names[i]);
  return out + ")";
}
/// Always a list, "()" when empty: a GDP's data record stands between other arguments.
inline std::string archiveText(Numbers, const std::vector<double>& v, const Context&) {
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + exactNumber(v[i]);
  return out + ")";
}
inline std::string archiveText(ColourArray, const ColourIndexArray& a, const Context& c) {
  return std::to_string(a.dx) + ", " + std::to_string(a.dy) + ", " + archiveText(Names{}, a.colours, c);
}
template <class E>
std::string archiveText(Enumeration<E>, E value, const Context&) {
  return std::string(toString(value));
}
inline std::string archiveText(Alignment, const TextAlignment& a, const Context&) {
  return std::string(toString(a.horizontal)) + ", " + std::string(toString(a.vertical));
}
template <class NameField, class M>
std::string archiveText(Matrix<NameField>, const M&, const Context& c) {
  return c.matrixText;
}

// ---- Usage texts
template <class E>
std::string keywordUsage() {
  std::string out;
  for (const auto& k : keywords(E{})) out += (out.empty() ? "" : " | ") + std::string(k.words[0]);
  return out;
}
}  // namespace argument

/// The statement that creates e: "SET LINETYPE (2)"; without arguments, just the name
/// ("RESTORE MODELLING CLIPPING VOLUME", as DELETE ALL STRUCTURES is written).
template <ElementDescription T>
std::string elementStatementText(const T& e, const argument::ArchiveContext& context) {
  if constexpr (std::tuple_size_v<decltype(T::arguments())> == 0) return std::string(T::function);
  std::string out = std::string(T::function) + " (";
  bool first = true;
  forEachArgument<T>([&](const auto& a) {
    const std::string text = argument::archiveText(a.kind, e.*(a.field), context);
    // An empty list after other arguments is no argument at all ("(REPLACE)", not "(REPLACE, )").
    if (text.empty() && !first && phigs::argument::isVariadic<std::decay_t<decltype(a.kind)>>) return;
    out += (first ? "" : ", ") + text;
    first = false;
  });
  return out + ")";
}

/// Reads T's arguments from a statement's (the interpreter has checked their number).
template <ElementDescription T>
T readElement(const Interpreter& in, const std::vector<Expr>& args) {
  T e{};
  std::size_t next = 0;
  forEachArgument<T>([&](const auto& a) {
    using Kind = std::decay_t<decltype(a.kind)>;
    const std::span<const Expr> all(args);
    const std::size_t count =
        phigs::argument::isVariadic<Kind> ? args.size() - next : phigs::argument::statementArguments<Kind>;
    argument::read(a.kind, in, all.subspan(next, count), e.*(a.field));
    if constexpr (requires { a.kind.name; }) e.*(a.kind.name) = in.matrixName(args[next]);
    next += count;
  });
  return e;
}

/// The argument counts and usage text of element type T's statement.
template <ElementDescription T>
StatementInfo elementStatementUsage() {
  StatementInfo info;
  bool variadic = false;
  forEachArgument<T>([&](const auto& a) {
    using Kind = std::decay_t<decltype(a.kind)>;
    if constexpr (phigs::argument::isVariadic<Kind>)
      variadic = true;
    else
      info.minArgs += phigs::argument::statementArguments<Kind>;
    std::string text;
    if (!a.usage.empty())
      text = std::string(a.usage);
    else if constexpr (requires { a.kind.usage; })
      text = std::string(a.kind.usage);
    else if constexpr (std::is_same_v<Kind, phigs::argument::Alignment>)
      text = argument::keywordUsage<HorizontalAlignment>() + ", " + argument::keywordUsage<VerticalAlignment>();
    else if constexpr (requires { keywords(std::declval<std::remove_cvref_t<decltype(T{}.*(a.field))>>()); })
      text = argument::keywordUsage<std::remove_cvref_t<decltype(T{}.*(a.field))>>();
    info.parameters += (info.parameters.empty() ? "" : ", ") + text;
  });
  info.maxArgs = variadic ? SIZE_MAX : info.minArgs;
  return info;
}

/// The statement table entry of element type T: its usage, and a handler that reads the
/// element and adds it (Phigs::addElement).
template <ElementDescription T>
StatementInfo elementStatement() {
  StatementInfo info = elementStatementUsage<T>();
  info.run = [](Interpreter& in, const std::vector<Expr>& args) { in.phigs().addElement(readElement<T>(in, args)); };
  return info;
}

}  // namespace phigs::script

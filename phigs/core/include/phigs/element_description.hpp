#pragma once
/// \file The vocabulary element types are described in (see element.hpp): an element's kind
/// and the kinds of its arguments. Every argument kind has one validator here, and one
/// script parser, archive writer and trace printer where those live (phigs::script,
/// phigs::traversal); they are overloads on the kind, without a catch-all, so an argument kind
/// one of them does not know is a compile error.
#include <phigs/enumerations.hpp>
#include <phigs/error.hpp>
#include <phigs/half_space.hpp>
#include <phigs/matrix.hpp>
#include <phigs/types.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <array>
#include <vector>

namespace phigs {

/// What an element does when it is traversed. Values are also TraversalStep::Kind.
enum class ElementKind : std::uint8_t {
  LocalTransformation,   ///< SET LOCAL TRANSFORMATION (3)
  GlobalTransformation,  ///< SET GLOBAL TRANSFORMATION (3)
  Execute,               ///< EXECUTE STRUCTURE
  Primitive,             ///< an output primitive
  Attribute,             ///< sets entries of the traversal state list (its description's `entries`)
  Passive,               ///< LABEL, APPLICATION DATA: no effect on the state list
  /// SET / RESTORE MODELLING CLIPPING VOLUME: the volume depends on C and on the inherited
  /// volume, which only the traverser knows.
  ModellingClipping,
};

/// The colour index array of a CELL ARRAY (the C binding's Ppat_rep): dx columns (from P towards
/// Q) by dy rows (from P towards R), `colours[row * dx + column]`, row 0 and column 0 at P.
struct ColourIndexArray {
  int dx = 0, dy = 0;
  std::vector<int> colours;
  int at(int column, int row) const {
    return colours[static_cast<std::size_t>(row) * static_cast<std::size_t>(dx) + static_cast<std::size_t>(column)];
  }
  bool operator==(const ColourIndexArray&) const = default;
};

/// The kinds of element arguments. The kind decides validation, parsing, archive and trace
/// text; the field it describes decides the C++ type (a Coordinates argument may be a Point2 or
/// a Vector3).
namespace argument {
struct Integer {};      ///< any int
struct ColourIndex {};  ///< an int ≥ 0 (error 113)
struct ViewIndex {};    ///< an int ≥ 0 (error 114)
struct BundleIndex {};  ///< an int ≥ 1 (error 100)
struct Number {};       ///< a finite double (error -102)
struct Coordinates {};  ///< a finite point or vector, 2D or 3D
/// Two finite 3D vectors written as one argument ((dx, dy, dz), (dx, dy, dz)); `what` names
/// them in the message for a wrong count ("text direction vectors"), `usage` shows them.
struct VectorPair {
  std::string_view what;
  std::string_view usage;
};
struct PointList {};      ///< finite points; the statement takes one argument per point
struct PointListList {};  ///< lists of finite points; one argument per list
struct HalfSpaces {};     ///< half-spaces (finite point, finite normal); one argument per half-space
struct Text {};           ///< a string, shown in traces
struct Data {};           ///< a string of bytes, shown in traces by its size
struct Structure {};      ///< a structure identifier
struct Names {};          ///< a list of names (integers)
struct Numbers {};        ///< a list of finite reals (a GDP's data record)
/// A ColourIndexArray: dimensions ≥ 0 holding dx · dy indices (error 117), each ≥ 0 (113).
/// Its statement arguments are dx, dy and the list of indices row by row.
struct ColourArray {};
/// A keyworded enumeration (error 2202 outside it); `what` names it in messages.
template <Keyworded E>
struct Enumeration {
  std::string_view what;
};
/// A TextAlignment: two keyword arguments, horizontal then vertical.
struct Alignment {};
/// A transformation matrix (Matrix4 or Matrix3) with the field that keeps its symbolic name.
template <class NameField>
struct Matrix {
  NameField name;
};

inline bool finite(double v) noexcept { return std::isfinite(v); }
template <int N>
bool finite(const glm::vec<N, double>& v) noexcept {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}
template <int N>
bool finite(const std::vector<glm::vec<N, double>>& points) noexcept {
  for (const auto& p : points)
    if (!finite(p)) return false;
  return true;
}
inline ErrorCode finiteOr(bool isFinite) noexcept { return isFinite ? ErrorCode::None : ErrorCode::ValueNotFinite; }

// The validators: what element creation checks, per argument kind.
inline ErrorCode check(Integer, int) noexcept { return ErrorCode::None; }
inline ErrorCode check(ColourIndex, int i) noexcept { return i < 0 ? ErrorCode::ColourIndexInvalid : ErrorCode::None; }
inline ErrorCode check(ViewIndex, int i) noexcept { return i < 0 ? ErrorCode::ViewIndexInvalid : ErrorCode::None; }
inline ErrorCode check(BundleIndex, int i) noexcept { return i < 1 ? ErrorCode::BundleIndexInvalid : ErrorCode::None; }
inline ErrorCode check(Number, double v) noexcept { return finiteOr(finite(v)); }
template <int N>
ErrorCode check(Coordinates, const glm::vec<N, double>& v) noexcept {
  return finiteOr(finite(v));
}
inline ErrorCode check(VectorPair, const std::array<Vector3, 2>& v) noexcept {
  return finiteOr(finite(v[0]) && finite(v[1]));
}
template <class P>
ErrorCode check(PointList, const std::vector<P>& points) noexcept {
  return finiteOr(finite(points));
}
template <class P>
ErrorCode check(PointListList, const std::vector<std::vector<P>>& sets) noexcept {
  for (const auto& s : sets)
    if (!finite(s)) return ErrorCode::ValueNotFinite;
  return ErrorCode::None;
}
template <class H>
ErrorCode check(HalfSpaces, const std::vector<H>& halfSpaces) noexcept {
  for (const H& h : halfSpaces)
    if (!finite(h.point) || !finite(h.normal)) return ErrorCode::ValueNotFinite;
  return ErrorCode::None;
}
inline ErrorCode check(Text, const std::string&) noexcept { return ErrorCode::None; }
inline ErrorCode check(Data, const std::string&) noexcept { return ErrorCode::None; }
inline ErrorCode check(Structure, StructureId) noexcept { return ErrorCode::None; }  // the store checks cycles
inline ErrorCode check(Names, const std::vector<int>&) noexcept { return ErrorCode::None; }
inline ErrorCode check(Numbers, const std::vector<double>& v) noexcept {
  for (double x : v)
    if (!finite(x)) return ErrorCode::ValueNotFinite;
  return ErrorCode::None;
}
inline ErrorCode check(ColourArray, const ColourIndexArray& a) noexcept {
  // ISO 117 is a dimension below zero; an array that does not hold dx · dy indices has no
  // dimensions either (the C binding cannot build one; a C++ caller can).
  if (a.dx < 0 || a.dy < 0 || a.colours.size() != static_cast<std::size_t>(a.dx) * static_cast<std::size_t>(a.dy))
    return ErrorCode::ColourArrayDimensionsInvalid;
  for (int c : a.colours)
    if (c < 0) return ErrorCode::ColourIndexInvalid;
  return ErrorCode::None;
}
template <class E>
ErrorCode check(Enumeration<E>, E value) noexcept {
  return isValid(value) ? ErrorCode::None : ErrorCode::EnumerationOutOfRange;
}
inline ErrorCode check(Alignment, const TextAlignment& a) noexcept {
  return isValid(a.horizontal) && isValid(a.vertical) ? ErrorCode::None : ErrorCode::EnumerationOutOfRange;
}
template <class NameField, class M>
ErrorCode check(Matrix<NameField>, const M& m) noexcept {
  return finiteOr(isFinite(m));
}

/// True for the kinds that take all of a statement's arguments (one per point or list).
template <class Kind>
inline constexpr bool isVariadic =
    std::is_same_v<Kind, PointList> || std::is_same_v<Kind, PointListList> || std::is_same_v<Kind, HalfSpaces>;
/// How many statement arguments a kind takes when it is not variadic.
template <class Kind>
inline constexpr std::size_t statementArguments = std::is_same_v<Kind, Alignment>     ? 2
                                                  : std::is_same_v<Kind, ColourArray> ? 3
                                                                                      : 1;
}  // namespace argument

/// One argument of an element type: the field, its kind, how usage texts show it ("colour
/// index"; empty for an enumeration: its keywords), and whether trace labels show it.
template <class Field, class Kind>
struct Argument {
  Field field;
  Kind kind;
  std::string_view usage;
  bool traced = true;
};
template <class Field, class Kind>
constexpr Argument<Field, Kind> arg(Field field, Kind kind, std::string_view usage = {}) {
  return {field, kind, usage, true};
}
/// The same argument, left out of trace labels (the position of a text: traces show its string).
template <class Field, class Kind>
constexpr Argument<Field, Kind> untraced(Argument<Field, Kind> a) {
  a.traced = false;
  return a;
}

/// The argument kinds, to write descriptions with: `arg(&SetLinetype::linetype, as::integer, "linetype")`.
namespace as {
inline constexpr argument::Integer integer{};
inline constexpr argument::ColourIndex colourIndex{};
inline constexpr argument::ViewIndex viewIndex{};
inline constexpr argument::BundleIndex bundleIndex{};
inline constexpr argument::Number number{};
inline constexpr argument::Coordinates coordinates{};
inline constexpr argument::PointList pointList{};
inline constexpr argument::PointListList pointListList{};
inline constexpr argument::HalfSpaces halfSpaces{};
inline constexpr argument::Text text{};
inline constexpr argument::Data data{};
inline constexpr argument::Structure structure{};
inline constexpr argument::Names names{};
inline constexpr argument::Numbers numbers{};
inline constexpr argument::Alignment alignment{};
inline constexpr argument::ColourArray colourArray{};
template <Keyworded E>
constexpr argument::Enumeration<E> enumeration(std::string_view what) {
  return {what};
}
constexpr argument::VectorPair vectorPair(std::string_view what, std::string_view usage) { return {what, usage}; }
template <class NameField>
constexpr argument::Matrix<NameField> matrix(NameField name) {
  return {name};
}
}  // namespace as

/// False for every T: `else static_assert(alwaysFalse<T>, ...)` ends an if-constexpr chain that
/// must handle every type it is given (a forgotten element type is then a compile error).
template <class T>
inline constexpr bool alwaysFalse = false;

/// An element type's description: its PHIGS function name, its kind and its arguments.
/// Attributes also name the traversal state entries they set (`entries`).
template <class T>
concept ElementDescription = requires {
  { T::function } -> std::convertible_to<std::string_view>;
  { T::kind } -> std::convertible_to<ElementKind>;
  T::arguments();
};

/// Calls f(argument) for each argument of T, in order.
template <ElementDescription T, class F>
constexpr void forEachArgument(F&& f) {
  std::apply([&](const auto&... a) { (f(a), ...); }, T::arguments());
}

/// Element creation's check of T's arguments: the first range error (100, 113, 114, 2202) of any
/// argument, else -102 if any value is not finite.
template <ElementDescription T>
ErrorCode validateArguments(const T& e) noexcept {
  ErrorCode range = ErrorCode::None;
  bool notFinite = false;
  forEachArgument<T>([&](const auto& a) {
    const ErrorCode c = argument::check(a.kind, e.*(a.field));
    if (c == ErrorCode::ValueNotFinite)
      notFinite = true;
    else if (range == ErrorCode::None)
      range = c;
  });
  return range != ErrorCode::None ? range : notFinite ? ErrorCode::ValueNotFinite : ErrorCode::None;
}

}  // namespace phigs

#pragma once
/// \file The text inside a trace row label's parentheses, from an element's description: one
/// printer per argument kind (argument::traceText), the traced arguments joined by ";".
#include <phigs/element.hpp>
#include <phigs/number_text.hpp>

#include <string>

namespace phigs {

namespace argument {
inline std::string traceNumber(double v) { return significantText(v, 6); }
template <int N>
std::string traceCoordinates(const glm::vec<N, double>& v) {
  std::string out;
  for (int i = 0; i < N; ++i) out += (i ? "," : "") + traceNumber(v[i]);
  return out;
}

inline std::string traceText(Integer, int v) { return std::to_string(v); }
inline std::string traceText(ColourIndex, int v) { return std::to_string(v); }
inline std::string traceText(ViewIndex, int v) { return std::to_string(v); }
inline std::string traceText(BundleIndex, int v) { return std::to_string(v); }
inline std::string traceText(Number, double v) { return traceNumber(v); }
template <int N>
std::string traceText(Coordinates, const glm::vec<N, double>& v) {
  return traceCoordinates(v);
}
inline std::string traceText(VectorPair, const std::array<Vector3, 2>& v) {
  return traceCoordinates(v[0]) + ";" + traceCoordinates(v[1]);
}
template <class P>
std::string traceText(PointList, const std::vector<P>& points) {
  return std::to_string(points.size()) + " points";
}
template <class P>
std::string traceText(PointListList, const std::vector<std::vector<P>>& sets) {
  return std::to_string(sets.size()) + " sets";
}
template <class H>
std::string traceText(HalfSpaces, const std::vector<H>& halfSpaces) {
  return std::to_string(halfSpaces.size()) + " half-spaces";
}
inline std::string traceText(Text, const std::string& s) { return "\"" + s + "\""; }
inline std::string traceText(Data, const std::string& s) { return std::to_string(s.size()) + " bytes"; }
inline std::string traceText(Structure, StructureId id) { return std::to_string(toInt(id)); }
inline std::string traceText(Names, const std::vector<int>& names) {
  std::string out;
  for (int n : names) out += (out.empty() ? "" : ",") + std::to_string(n);
  return out;
}
inline std::string traceText(Numbers, const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ",") + traceNumber(x);
  return "(" + out + ")";
}
inline std::string traceText(ColourArray, const ColourIndexArray& a) {
  return std::to_string(a.dx) + "x" + std::to_string(a.dy) + " cells";
}
template <class E>
std::string traceText(Enumeration<E>, E value) {
  return std::string(toString(value));
}
inline std::string traceText(Alignment, const TextAlignment& a) {
  return std::string(toString(a.horizontal)) + "," + std::string(toString(a.vertical));
}
}  // namespace argument

/// The traced arguments of e, as a trace row label shows them ("3 points", "0.5", "\"A\"").
/// Transformations have rows of their own (TraceRecorder), which name their matrices.
template <ElementDescription T>
std::string traceArguments(const T& e) {
  std::string out;
  bool first = true;
  forEachArgument<T>([&](const auto& a) {
    if (!a.traced) return;
    out += (first ? "" : ";") + argument::traceText(a.kind, e.*(a.field));
    first = false;
  });
  return out;
}

}  // namespace phigs

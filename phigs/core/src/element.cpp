#include <phigs/element.hpp>

#include <cctype>

namespace phigs {

namespace {

/// Per-type tables, indexed by ElementType, read from the descriptions.
template <std::size_t... I>
constexpr std::array<std::string_view, sizeof...(I) + 2> functionNames(std::index_sequence<I...>) {
  return {"ALL", "NIL", std::variant_alternative_t<I, Element>::function...};
}
template <std::size_t... I>
constexpr std::array<ElementKind, sizeof...(I) + 2> kinds(std::index_sequence<I...>) {
  return {ElementKind::Passive, ElementKind::Passive, std::variant_alternative_t<I, Element>::kind...};
}
constexpr auto alternatives = std::make_index_sequence<std::variant_size_v<Element>>{};
constexpr auto names = functionNames(alternatives);
constexpr auto kindTable = kinds(alternatives);

bool known(ElementType type) noexcept {
  return static_cast<int>(type) >= 0 && static_cast<int>(type) < elementTypeCount;
}

}  // namespace

std::string_view functionName(ElementType type) noexcept {
  return known(type) ? names[static_cast<std::size_t>(type)] : "UNKNOWN";
}

ElementKind kindOf(ElementType type) noexcept {
  return known(type) ? kindTable[static_cast<std::size_t>(type)] : ElementKind::Passive;
}

std::string traceName(ElementType type) {
  std::string name(functionName(type));
  if (name.rfind("SET ", 0) == 0) name.erase(0, 4);
  if (name.size() > 2 && name.compare(name.size() - 2, 2, " 3") == 0)
    name.erase(name.size() - 2, 1);  // "POLYLINE 3" → "POLYLINE3"
  for (char& c : name) c = c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

ErrorCode validate(const Element& e) noexcept {
  return std::visit([](const auto& element) { return validateArguments(element); }, e);
}

}  // namespace phigs

#pragma once
/// \file The enumerated values of element arguments, each with one keyword table: the words
/// traces, archives and the structure-program language use for it. toString and the script's
/// parser read the same table.
#include <array>
#include <cstddef>
#include <string_view>

namespace phigs {

/// How SET LOCAL TRANSFORMATION combines T with the current local transformation L.
/// Values are the ISO C binding's (PTYPE_PRECONCAT 0, PTYPE_POSTCONCAT 1, PTYPE_REPLACE 2).
enum class ComposeType : int { Preconcatenate = 0, Postconcatenate = 1, Replace = 2 };
/// Interior style (ISO C binding values).
enum class InteriorStyle : int { Hollow = 0, Solid = 1, Pattern = 2, Hatch = 3, Empty = 4 };
enum class EdgeFlag : int { Off = 0, On = 1 };
enum class TextPath : int { Right = 0, Left = 1, Up = 2, Down = 3 };
/// Text precision (ISO C binding PPREC_STRING 0, PPREC_CHAR 1, PPREC_STROKE 2).
enum class TextPrecision : int { String = 0, Char = 1, Stroke = 2 };
/// Horizontal text alignment (PHOR_NORM 0, PHOR_LEFT 1, PHOR_CTR 2, PHOR_RIGHT 3).
enum class HorizontalAlignment : int { Normal = 0, Left = 1, Centre = 2, Right = 3 };
/// Vertical text alignment (PVERT_NORM 0, PVERT_TOP 1, PVERT_CAP 2, PVERT_HALF 3, PVERT_BASE 4,
/// PVERT_BOTTOM 5).
enum class VerticalAlignment : int { Normal = 0, Top = 1, Cap = 2, Half = 3, Base = 4, Bottom = 5 };

/// How SET MODELLING CLIPPING VOLUME (3) combines its half-spaces with the current volume
/// (ISO C binding PMC_REPLACE 1, PMC_INTERSECT 2).
enum class ModellingClippingOperator : int { Replace = 1, Intersect = 2 };
/// The modelling clipping indicator (ISO C binding PIND_NO_CLIP 0, PIND_CLIP 1).
enum class ClippingIndicator : int { NoClip = 0, Clip = 1 };
/// The aspects of the output primitives a bundle can supply (ISO C binding Paspect values,
/// PASPECT_LINETYPE 0 ... PASPECT_EDGE_COLR_IND 17): SET INDIVIDUAL ASF names one.
enum class Aspect : int {
  Linetype = 0,
  LinewidthScaleFactor = 1,
  PolylineColourIndex = 2,
  MarkerType = 3,
  MarkerSizeScaleFactor = 4,
  PolymarkerColourIndex = 5,
  TextFont = 6,
  TextPrecision = 7,
  CharacterExpansionFactor = 8,
  CharacterSpacing = 9,
  TextColourIndex = 10,
  InteriorStyle = 11,
  InteriorStyleIndex = 12,
  InteriorColourIndex = 13,
  EdgeFlag = 14,
  Edgetype = 15,
  EdgewidthScaleFactor = 16,
  EdgeColourIndex = 17,
};
/// How many aspects there are (the traversal state list holds one flag for each).
inline constexpr std::size_t aspectCount = 18;
/// Where an aspect's value comes from (Pasf: PASF_BUNDLED 0, PASF_INDIV 1): the individual
/// attribute of the traversal state list, or the workstation's bundle selected by the index.
enum class AspectSourceFlag : int { Bundled = 0, Individual = 1 };

/// Where the text position lies on the text extent rectangle.
struct TextAlignment {
  HorizontalAlignment horizontal = HorizontalAlignment::Normal;
  VerticalAlignment vertical = VerticalAlignment::Normal;
  bool operator==(const TextAlignment&) const = default;
};

/// One value of an enumeration and its words: the first is how it is written, the others are
/// accepted spellings ("PRE" for PRECONCATENATE).
template <class E>
struct Keyword {
  E value;
  std::array<std::string_view, 2> words;
};

/// The keyword tables, in the order the language lists them in messages. An enumeration used
/// as an element argument must have one (found by `keywords(E{})`).
constexpr std::array<Keyword<ComposeType>, 3> keywords(ComposeType) {
  return {{{ComposeType::Replace, {"REPLACE", "REP"}},
           {ComposeType::Preconcatenate, {"PRECONCATENATE", "PRE"}},
           {ComposeType::Postconcatenate, {"POSTCONCATENATE", "POST"}}}};
}
constexpr std::array<Keyword<InteriorStyle>, 5> keywords(InteriorStyle) {
  return {{{InteriorStyle::Hollow, {"HOLLOW"}},
           {InteriorStyle::Solid, {"SOLID"}},
           {InteriorStyle::Pattern, {"PATTERN"}},
           {InteriorStyle::Hatch, {"HATCH"}},
           {InteriorStyle::Empty, {"EMPTY"}}}};
}
constexpr std::array<Keyword<EdgeFlag>, 2> keywords(EdgeFlag) {
  return {{{EdgeFlag::Off, {"OFF"}}, {EdgeFlag::On, {"ON"}}}};
}
constexpr std::array<Keyword<TextPath>, 4> keywords(TextPath) {
  return {
      {{TextPath::Right, {"RIGHT"}}, {TextPath::Left, {"LEFT"}}, {TextPath::Up, {"UP"}}, {TextPath::Down, {"DOWN"}}}};
}
constexpr std::array<Keyword<TextPrecision>, 3> keywords(TextPrecision) {
  return {{{TextPrecision::String, {"STRING"}}, {TextPrecision::Char, {"CHAR"}}, {TextPrecision::Stroke, {"STROKE"}}}};
}
constexpr std::array<Keyword<HorizontalAlignment>, 4> keywords(HorizontalAlignment) {
  return {{{HorizontalAlignment::Normal, {"NORMAL"}},
           {HorizontalAlignment::Left, {"LEFT"}},
           {HorizontalAlignment::Centre, {"CENTRE", "CENTER"}},
           {HorizontalAlignment::Right, {"RIGHT"}}}};
}
constexpr std::array<Keyword<VerticalAlignment>, 6> keywords(VerticalAlignment) {
  return {{{VerticalAlignment::Normal, {"NORMAL"}},
           {VerticalAlignment::Top, {"TOP"}},
           {VerticalAlignment::Cap, {"CAP"}},
           {VerticalAlignment::Half, {"HALF"}},
           {VerticalAlignment::Base, {"BASE"}},
           {VerticalAlignment::Bottom, {"BOTTOM"}}}};
}
constexpr std::array<Keyword<ModellingClippingOperator>, 2> keywords(ModellingClippingOperator) {
  return {{{ModellingClippingOperator::Replace, {"REPLACE", "REP"}},
           {ModellingClippingOperator::Intersect, {"INTERSECT"}}}};
}
constexpr std::array<Keyword<ClippingIndicator>, 2> keywords(ClippingIndicator) {
  return {{{ClippingIndicator::Clip, {"CLIP"}}, {ClippingIndicator::NoClip, {"NOCLIP"}}}};
}

constexpr std::array<Keyword<Aspect>, aspectCount> keywords(Aspect) {
  return {{{Aspect::Linetype, {"LINETYPE"}},
           {Aspect::LinewidthScaleFactor, {"LINEWIDTH"}},
           {Aspect::PolylineColourIndex, {"POLYLINE_COLOUR", "LINE_COLR_IND"}},
           {Aspect::MarkerType, {"MARKER_TYPE"}},
           {Aspect::MarkerSizeScaleFactor, {"MARKER_SIZE"}},
           {Aspect::PolymarkerColourIndex, {"POLYMARKER_COLOUR", "MARKER_COLR_IND"}},
           {Aspect::TextFont, {"TEXT_FONT"}},
           {Aspect::TextPrecision, {"TEXT_PRECISION", "TEXT_PREC"}},
           {Aspect::CharacterExpansionFactor, {"CHARACTER_EXPANSION", "CHAR_EXPAN"}},
           {Aspect::CharacterSpacing, {"CHARACTER_SPACING", "CHAR_SPACE"}},
           {Aspect::TextColourIndex, {"TEXT_COLOUR", "TEXT_COLR_IND"}},
           {Aspect::InteriorStyle, {"INTERIOR_STYLE", "INT_STYLE"}},
           {Aspect::InteriorStyleIndex, {"INTERIOR_STYLE_INDEX", "INT_STYLE_IND"}},
           {Aspect::InteriorColourIndex, {"INTERIOR_COLOUR", "INT_COLR_IND"}},
           {Aspect::EdgeFlag, {"EDGE_FLAG"}},
           {Aspect::Edgetype, {"EDGETYPE"}},
           {Aspect::EdgewidthScaleFactor, {"EDGEWIDTH"}},
           {Aspect::EdgeColourIndex, {"EDGE_COLOUR", "EDGE_COLR_IND"}}}};
}
constexpr std::array<Keyword<AspectSourceFlag>, 2> keywords(AspectSourceFlag) {
  return {{{AspectSourceFlag::Bundled, {"BUNDLED"}}, {AspectSourceFlag::Individual, {"INDIVIDUAL", "INDIV"}}}};
}

/// An enumeration that has a keyword table.
template <class E>
concept Keyworded = requires {
  keywords(E{});
};

/// True if `value` is one of the enumeration's values (element validation: error 2202).
template <Keyworded E>
constexpr bool isValid(E value) noexcept {
  for (const auto& k : keywords(E{}))
    if (k.value == value) return true;
  return false;
}

/// The word of `value` ("PRECONCATENATE"); "?" for a value outside the enumeration.
template <Keyworded E>
constexpr std::string_view toString(E value) noexcept {
  for (const auto& k : keywords(E{}))
    if (k.value == value) return k.words[0];
  return "?";
}

}  // namespace phigs

#pragma once
/// \file Structure elements: a closed set of plain aggregates held in one std::variant.
///
/// Each type is named after the PHIGS function that creates it. Elements are values: they
/// compare with ==, copy freely, and hold no pointers (EXECUTE STRUCTURE holds an identifier).
/// Transformation elements additionally carry an optional matrix *name* ("L41"): it is not part
/// of the ISO element content, but lets traces print the textbook's symbolic products.
#include <phigs/matrix.hpp>
#include <phigs/types.hpp>

#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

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
/// Where the text position lies on the text extent rectangle.
struct TextAlignment {
  HorizontalAlignment horizontal = HorizontalAlignment::Normal;
  VerticalAlignment vertical = VerticalAlignment::Normal;
  bool operator==(const TextAlignment&) const = default;
};

// ---- Transformations and structure references
struct SetLocalTransformation3 {
  Matrix4 matrix{1.0};
  ComposeType compose = ComposeType::Replace;
  std::string name;  ///< symbolic name for traces; empty when anonymous
  bool operator==(const SetLocalTransformation3&) const = default;
};
/// SET LOCAL TRANSFORMATION (2D, 3×3; embedded into 4×4 by expand2D during traversal).
struct SetLocalTransformation {
  Matrix3 matrix{1.0};
  ComposeType compose = ComposeType::Replace;
  std::string name;
  bool operator==(const SetLocalTransformation&) const = default;
};
struct SetGlobalTransformation3 {
  Matrix4 matrix{1.0};
  std::string name;
  bool operator==(const SetGlobalTransformation3&) const = default;
};
struct SetGlobalTransformation {
  Matrix3 matrix{1.0};
  std::string name;
  bool operator==(const SetGlobalTransformation&) const = default;
};
struct ExecuteStructure {
  StructureId structure{};
  bool operator==(const ExecuteStructure&) const = default;
};
struct Label {
  int label = 0;
  bool operator==(const Label&) const = default;
};
struct ApplicationData {
  std::string data;
  bool operator==(const ApplicationData&) const = default;
};

// ---- Output primitives
struct Polyline3 {
  std::vector<Point3> points;
  bool operator==(const Polyline3&) const = default;
};
struct Polyline {
  std::vector<Point2> points;
  bool operator==(const Polyline&) const = default;
};
struct Polymarker3 {
  std::vector<Point3> points;
  bool operator==(const Polymarker3&) const = default;
};
struct Polymarker {
  std::vector<Point2> points;
  bool operator==(const Polymarker&) const = default;
};
struct FillArea3 {
  std::vector<Point3> points;
  bool operator==(const FillArea3&) const = default;
};
struct FillArea {
  std::vector<Point2> points;
  bool operator==(const FillArea&) const = default;
};
struct FillAreaSet3 {
  std::vector<std::vector<Point3>> sets;
  bool operator==(const FillAreaSet3&) const = default;
};
struct FillAreaSet {
  std::vector<std::vector<Point2>> sets;
  bool operator==(const FillAreaSet&) const = default;
};
/// TEXT 3: position and two direction vectors spanning the text plane.
struct Text3 {
  Point3 position{0.0};
  std::array<Vector3, 2> directions{Vector3(1, 0, 0), Vector3(0, 1, 0)};
  std::string text;
  bool operator==(const Text3&) const = default;
};
struct Text {
  Point2 position{0.0};
  std::string text;
  bool operator==(const Text&) const = default;
};
/// ANNOTATION TEXT RELATIVE 3: text drawn flat in NPC at the reference point's NPC position plus
/// the offset, with the annotation text attributes (ISO 9592 §4.4.5).
struct AnnotationText3 {
  Point3 referencePoint{0.0};  ///< modelling coordinates
  Vector3 offset{0.0};         ///< annotation offset, NPC
  std::string text;
  bool operator==(const AnnotationText3&) const = default;
};
struct AnnotationText {
  Point2 referencePoint{0.0};
  Vector2 offset{0.0};
  std::string text;
  bool operator==(const AnnotationText&) const = default;
};

// ---- Attributes
struct SetPolylineColourIndex { int index = 1; bool operator==(const SetPolylineColourIndex&) const = default; };
struct SetLinetype { int linetype = 1; bool operator==(const SetLinetype&) const = default; };
struct SetLinewidthScaleFactor { double factor = 1.0; bool operator==(const SetLinewidthScaleFactor&) const = default; };
struct SetPolymarkerColourIndex { int index = 1; bool operator==(const SetPolymarkerColourIndex&) const = default; };
struct SetMarkerType { int markerType = 3; bool operator==(const SetMarkerType&) const = default; };
struct SetMarkerSizeScaleFactor { double factor = 1.0; bool operator==(const SetMarkerSizeScaleFactor&) const = default; };
struct SetInteriorColourIndex { int index = 1; bool operator==(const SetInteriorColourIndex&) const = default; };
struct SetInteriorStyle { InteriorStyle style = InteriorStyle::Hollow; bool operator==(const SetInteriorStyle&) const = default; };
struct SetEdgeColourIndex { int index = 1; bool operator==(const SetEdgeColourIndex&) const = default; };
struct SetEdgeFlag { EdgeFlag flag = EdgeFlag::Off; bool operator==(const SetEdgeFlag&) const = default; };
struct SetEdgetype { int edgetype = 1; bool operator==(const SetEdgetype&) const = default; };
struct SetEdgewidthScaleFactor { double factor = 1.0; bool operator==(const SetEdgewidthScaleFactor&) const = default; };
struct SetTextColourIndex { int index = 1; bool operator==(const SetTextColourIndex&) const = default; };
struct SetCharacterHeight { double height = 0.01; bool operator==(const SetCharacterHeight&) const = default; };
struct SetCharacterUpVector { Vector2 up{0.0, 1.0}; bool operator==(const SetCharacterUpVector&) const = default; };
struct SetTextPath { TextPath path = TextPath::Right; bool operator==(const SetTextPath&) const = default; };
struct AddNamesToSet { std::vector<int> names; bool operator==(const AddNamesToSet&) const = default; };
struct RemoveNamesFromSet { std::vector<int> names; bool operator==(const RemoveNamesFromSet&) const = default; };
struct SetPickIdentifier { int pickIdentifier = 0; bool operator==(const SetPickIdentifier&) const = default; };
struct SetViewIndex { int viewIndex = 0; bool operator==(const SetViewIndex&) const = default; };
/// SET TEXT FONT: a workstation draws an unavailable font as font 1.
struct SetTextFont { int font = 1; bool operator==(const SetTextFont&) const = default; };
struct SetTextPrecision { TextPrecision precision = TextPrecision::String; bool operator==(const SetTextPrecision&) const = default; };
/// SET CHARACTER EXPANSION FACTOR: width / height ratio of the characters relative to the font's.
struct SetCharacterExpansionFactor { double factor = 1.0; bool operator==(const SetCharacterExpansionFactor&) const = default; };
/// SET CHARACTER SPACING: extra space between character bodies, as a fraction of the height.
struct SetCharacterSpacing { double spacing = 0.0; bool operator==(const SetCharacterSpacing&) const = default; };
struct SetTextAlignment { TextAlignment alignment; bool operator==(const SetTextAlignment&) const = default; };
/// SET ANNOTATION TEXT CHARACTER HEIGHT: in NPC (annotation text is not transformed).
struct SetAnnotationTextCharacterHeight { double height = 0.01; bool operator==(const SetAnnotationTextCharacterHeight&) const = default; };
struct SetAnnotationTextCharacterUpVector { Vector2 up{0.0, 1.0}; bool operator==(const SetAnnotationTextCharacterUpVector&) const = default; };
struct SetAnnotationTextPath { TextPath path = TextPath::Right; bool operator==(const SetAnnotationTextPath&) const = default; };
struct SetAnnotationTextAlignment { TextAlignment alignment; bool operator==(const SetAnnotationTextAlignment&) const = default; };
/// SET ANNOTATION STYLE: 1 unconnected, 2 lead line; a workstation draws others as 1.
struct SetAnnotationStyle { int style = 1; bool operator==(const SetAnnotationStyle&) const = default; };
/// SET INTERIOR STYLE INDEX: the hatch style (HATCH) or pattern index (PATTERN). Any value is
/// accepted (hatch indices below 1 are workstation-dependent, ISO); a workstation draws an
/// unavailable hatch as hatch 1 and an undefined pattern as pattern 1.
struct SetInteriorStyleIndex { int index = 1; bool operator==(const SetInteriorStyleIndex&) const = default; };
/// SET PATTERN SIZE: the size of the whole pattern box (all dx × dy cells) along the pattern
/// reference vectors, in modelling coordinates.
struct SetPatternSize { Vector2 size{1.0, 1.0}; bool operator==(const SetPatternSize&) const = default; };
/// SET PATTERN REFERENCE POINT: the point (x, y, 0); it also resets the pattern reference
/// vectors to (1,0,0) and (0,1,0) (ISO).
struct SetPatternReferencePoint { Point2 point{0.0}; bool operator==(const SetPatternReferencePoint&) const = default; };
/// SET PATTERN REFERENCE POINT AND VECTORS: the pattern box's corner and its x and y directions.
struct SetPatternReferencePointAndVectors {
  Point3 point{0.0};
  std::array<Vector3, 2> vectors{Vector3(1, 0, 0), Vector3(0, 1, 0)};
  bool operator==(const SetPatternReferencePointAndVectors&) const = default;
};

/// Every element a structure can hold. The order defines ElementType (index + 2).
using Element = std::variant<
    SetLocalTransformation3, SetLocalTransformation, SetGlobalTransformation3,
    SetGlobalTransformation, ExecuteStructure, Label, ApplicationData,
    Polyline3, Polyline, Polymarker3, Polymarker, FillArea3, FillArea, FillAreaSet3, FillAreaSet,
    Text3, Text,
    SetPolylineColourIndex, SetLinetype, SetLinewidthScaleFactor, SetPolymarkerColourIndex,
    SetMarkerType, SetMarkerSizeScaleFactor, SetInteriorColourIndex, SetInteriorStyle,
    SetEdgeColourIndex, SetEdgeFlag, SetEdgetype, SetEdgewidthScaleFactor, SetTextColourIndex,
    SetCharacterHeight, SetCharacterUpVector, SetTextPath, AddNamesToSet, RemoveNamesFromSet,
    SetPickIdentifier, SetViewIndex,
    // appended after the first release: earlier types keep their numbers
    SetTextFont, SetTextPrecision, SetCharacterExpansionFactor, SetCharacterSpacing,
    SetTextAlignment, AnnotationText3, AnnotationText, SetAnnotationTextCharacterHeight,
    SetAnnotationTextCharacterUpVector, SetAnnotationTextPath, SetAnnotationTextAlignment,
    SetAnnotationStyle,
    SetInteriorStyleIndex, SetPatternSize, SetPatternReferencePoint,
    SetPatternReferencePointAndVectors>;

/// Element types as INQUIRE ELEMENT TYPE AND SIZE reports them. `All` and `Nil` are the
/// pseudo-types of ELEMENT SEARCH (PELEM_ALL 0, PELEM_NIL 1: the empty slot at position 0).
enum class ElementType : int {
  All = 0, Nil = 1,
  SetLocalTransformation3, SetLocalTransformation, SetGlobalTransformation3,
  SetGlobalTransformation, ExecuteStructure, Label, ApplicationData,
  Polyline3, Polyline, Polymarker3, Polymarker, FillArea3, FillArea, FillAreaSet3, FillAreaSet,
  Text3, Text,
  SetPolylineColourIndex, SetLinetype, SetLinewidthScaleFactor, SetPolymarkerColourIndex,
  SetMarkerType, SetMarkerSizeScaleFactor, SetInteriorColourIndex, SetInteriorStyle,
  SetEdgeColourIndex, SetEdgeFlag, SetEdgetype, SetEdgewidthScaleFactor, SetTextColourIndex,
  SetCharacterHeight, SetCharacterUpVector, SetTextPath, AddNamesToSet, RemoveNamesFromSet,
  SetPickIdentifier, SetViewIndex,
  SetTextFont, SetTextPrecision, SetCharacterExpansionFactor, SetCharacterSpacing,
  SetTextAlignment, AnnotationText3, AnnotationText, SetAnnotationTextCharacterHeight,
  SetAnnotationTextCharacterUpVector, SetAnnotationTextPath, SetAnnotationTextAlignment,
  SetAnnotationStyle,
  SetInteriorStyleIndex, SetPatternSize, SetPatternReferencePoint,
  SetPatternReferencePointAndVectors,
};
inline constexpr int elementTypeCount = static_cast<int>(ElementType::SetPatternReferencePointAndVectors) + 1;

/// The type of an element.
inline ElementType typeOf(const Element& e) noexcept {
  return static_cast<ElementType>(static_cast<int>(e.index()) + 2);
}
/// The PHIGS function name that creates elements of this type ("SET LOCAL TRANSFORMATION 3").
std::string_view functionName(ElementType type) noexcept;
/// The short name traces and ELEMENT SEARCH type lists use: "polyline3", "marker_type", "label".
std::string traceName(ElementType type);
/// True for output primitives (POLYLINE 3 ... TEXT, ANNOTATION TEXT RELATIVE 3 and 2D).
bool isOutputPrimitive(ElementType type) noexcept;
/// Checks an element's arguments as element creation does (113 colour index < 0, 114 view
/// index < 0, 2202 enumeration out of range, -102 non-finite numbers).
ErrorCode validate(const Element& e) noexcept;
/// The structure an EXECUTE STRUCTURE element refers to, or nullptr for other elements.
inline const StructureId* executedStructure(const Element& e) noexcept {
  const auto* exec = std::get_if<ExecuteStructure>(&e);
  return exec ? &exec->structure : nullptr;
}

std::string_view toString(ComposeType type) noexcept;
std::string_view toString(InteriorStyle style) noexcept;
std::string_view toString(EdgeFlag flag) noexcept;
std::string_view toString(TextPath path) noexcept;
std::string_view toString(TextPrecision precision) noexcept;
std::string_view toString(HorizontalAlignment alignment) noexcept;
std::string_view toString(VerticalAlignment alignment) noexcept;

} // namespace phigs

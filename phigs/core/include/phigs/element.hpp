#pragma once
/// \file Structure elements: a closed set of plain aggregates held in one std::variant, each
/// described once, here.
///
/// Each type is named after the PHIGS function that creates it. Elements are values: they
/// compare with ==, copy freely, and hold no pointers (EXECUTE STRUCTURE holds an identifier).
/// Transformation elements additionally carry an optional matrix *name* ("L41"): it is not part
/// of the ISO element content, but lets traces print the textbook's symbolic products.
///
/// A type's description (element_description.hpp) is in its static members: `function` (the
/// PHIGS name), `kind`, `arguments()` (each field with its argument kind and usage text) and,
/// for attributes, `entries` (the traversal state entries it sets). Type numbers, names, traversal
/// steps, validation, attribute application and undo, trace and archive text and the script's
/// statements are derived from it (docs/architecture.md, "Adding an element type").
#include <phigs/element_description.hpp>
#include <phigs/matrix.hpp>
#include <phigs/traversal_attributes.hpp>
#include <phigs/types.hpp>

#include <array>
#include <string>
#include <string_view>
#include <tuple>
#include <variant>
#include <vector>

namespace phigs {

/// What ADD NAMES TO SET and REMOVE NAMES FROM SET do to the name set (their `entries`).
enum class NameSetChange : std::uint8_t { Add, Remove };

// ---- Transformations and structure references
struct SetLocalTransformation3 {
  Matrix4 matrix{1.0};
  ComposeType compose = ComposeType::Replace;
  std::string name;  ///< symbolic name for traces; empty when anonymous
  static constexpr std::string_view function = "SET LOCAL TRANSFORMATION 3";
  static constexpr ElementKind kind = ElementKind::LocalTransformation;
  static constexpr auto arguments() {
    return std::tuple{
        arg(&SetLocalTransformation3::matrix, as::matrix(&SetLocalTransformation3::name), "matrix"),
        arg(&SetLocalTransformation3::compose, as::enumeration<ComposeType>("compose type"), "compose type")};
  }
  bool operator==(const SetLocalTransformation3&) const = default;
};

/// SET LOCAL TRANSFORMATION (2D, 3×3; embedded into 4×4 by expand2D during traversal).
struct SetLocalTransformation {
  Matrix3 matrix{1.0};
  ComposeType compose = ComposeType::Replace;
  std::string name;  ///< symbolic name for traces; empty when anonymous
  static constexpr std::string_view function = "SET LOCAL TRANSFORMATION";
  static constexpr ElementKind kind = ElementKind::LocalTransformation;
  static constexpr auto arguments() {
    return std::tuple{
        arg(&SetLocalTransformation::matrix, as::matrix(&SetLocalTransformation::name), "3x3 matrix"),
        arg(&SetLocalTransformation::compose, as::enumeration<ComposeType>("compose type"), "compose type")};
  }
  bool operator==(const SetLocalTransformation&) const = default;
};

struct SetGlobalTransformation3 {
  Matrix4 matrix{1.0};
  std::string name;  ///< symbolic name for traces; empty when anonymous
  static constexpr std::string_view function = "SET GLOBAL TRANSFORMATION 3";
  static constexpr ElementKind kind = ElementKind::GlobalTransformation;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetGlobalTransformation3::matrix, as::matrix(&SetGlobalTransformation3::name), "matrix")};
  }
  bool operator==(const SetGlobalTransformation3&) const = default;
};

struct SetGlobalTransformation {
  Matrix3 matrix{1.0};
  std::string name;  ///< symbolic name for traces; empty when anonymous
  static constexpr std::string_view function = "SET GLOBAL TRANSFORMATION";
  static constexpr ElementKind kind = ElementKind::GlobalTransformation;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetGlobalTransformation::matrix, as::matrix(&SetGlobalTransformation::name), "3x3 matrix")};
  }
  bool operator==(const SetGlobalTransformation&) const = default;
};

struct ExecuteStructure {
  StructureId structure{};
  static constexpr std::string_view function = "EXECUTE STRUCTURE";
  static constexpr ElementKind kind = ElementKind::Execute;
  static constexpr auto arguments() {
    return std::tuple{arg(&ExecuteStructure::structure, as::structure, "structure")};
  }
  bool operator==(const ExecuteStructure&) const = default;
};

struct Label {
  int label = 0;
  static constexpr std::string_view function = "LABEL";
  static constexpr ElementKind kind = ElementKind::Passive;
  static constexpr auto arguments() { return std::tuple{arg(&Label::label, as::integer, "label")}; }
  bool operator==(const Label&) const = default;
};

struct ApplicationData {
  std::string data;
  static constexpr std::string_view function = "APPLICATION DATA";
  static constexpr ElementKind kind = ElementKind::Passive;
  static constexpr auto arguments() { return std::tuple{arg(&ApplicationData::data, as::data, "\"data\"")}; }
  bool operator==(const ApplicationData&) const = default;
};

// ---- Output primitives
struct Polyline3 {
  std::vector<Point3> points;
  static constexpr std::string_view function = "POLYLINE 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() { return std::tuple{arg(&Polyline3::points, as::pointList, "(x, y, z), ...")}; }
  bool operator==(const Polyline3&) const = default;
};

struct Polyline {
  std::vector<Point2> points;
  static constexpr std::string_view function = "POLYLINE";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() { return std::tuple{arg(&Polyline::points, as::pointList, "(x, y), ...")}; }
  bool operator==(const Polyline&) const = default;
};

struct Polymarker3 {
  std::vector<Point3> points;
  static constexpr std::string_view function = "POLYMARKER 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() { return std::tuple{arg(&Polymarker3::points, as::pointList, "(x, y, z), ...")}; }
  bool operator==(const Polymarker3&) const = default;
};

struct Polymarker {
  std::vector<Point2> points;
  static constexpr std::string_view function = "POLYMARKER";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() { return std::tuple{arg(&Polymarker::points, as::pointList, "(x, y), ...")}; }
  bool operator==(const Polymarker&) const = default;
};

struct FillArea3 {
  std::vector<Point3> points;
  static constexpr std::string_view function = "FILL AREA 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() { return std::tuple{arg(&FillArea3::points, as::pointList, "(x, y, z), ...")}; }
  bool operator==(const FillArea3&) const = default;
};

struct FillArea {
  std::vector<Point2> points;
  static constexpr std::string_view function = "FILL AREA";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() { return std::tuple{arg(&FillArea::points, as::pointList, "(x, y), ...")}; }
  bool operator==(const FillArea&) const = default;
};

struct FillAreaSet3 {
  std::vector<std::vector<Point3>> sets;
  static constexpr std::string_view function = "FILL AREA SET 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{arg(&FillAreaSet3::sets, as::pointListList, "((x, y, z), ...), ...")};
  }
  bool operator==(const FillAreaSet3&) const = default;
};

struct FillAreaSet {
  std::vector<std::vector<Point2>> sets;
  static constexpr std::string_view function = "FILL AREA SET";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{arg(&FillAreaSet::sets, as::pointListList, "((x, y), ...), ...")};
  }
  bool operator==(const FillAreaSet&) const = default;
};

/// TEXT 3: position and two direction vectors spanning the text plane. Traces show the string.
struct Text3 {
  Point3 position{0.0};
  std::array<Vector3, 2> directions{Vector3(1, 0, 0), Vector3(0, 1, 0)};
  std::string text;
  static constexpr std::string_view function = "TEXT 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{untraced(arg(&Text3::position, as::coordinates, "(x, y, z)")),
                      untraced(arg(&Text3::directions,
                                   as::vectorPair("text direction vectors", "((dx1, dy1, dz1), (dx2, dy2, dz2))"))),
                      arg(&Text3::text, as::text, "\"text\"")};
  }
  bool operator==(const Text3&) const = default;
};

struct Text {
  Point2 position{0.0};
  std::string text;
  static constexpr std::string_view function = "TEXT";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{untraced(arg(&Text::position, as::coordinates, "(x, y)")),
                      arg(&Text::text, as::text, "\"text\"")};
  }
  bool operator==(const Text&) const = default;
};

/// ANNOTATION TEXT RELATIVE 3: text drawn flat in NPC at the reference point's NPC position plus
/// the offset, with the annotation text attributes (ISO 9592 §4.4.5).
struct AnnotationText3 {
  Point3 referencePoint{0.0};  ///< modelling coordinates
  Vector3 offset{0.0};         ///< annotation offset, NPC
  std::string text;
  static constexpr std::string_view function = "ANNOTATION TEXT RELATIVE 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{untraced(arg(&AnnotationText3::referencePoint, as::coordinates, "(x, y, z)")),
                      untraced(arg(&AnnotationText3::offset, as::coordinates, "(dx, dy, dz)")),
                      arg(&AnnotationText3::text, as::text, "\"text\"")};
  }
  bool operator==(const AnnotationText3&) const = default;
};

struct AnnotationText {
  Point2 referencePoint{0.0};
  Vector2 offset{0.0};
  std::string text;
  static constexpr std::string_view function = "ANNOTATION TEXT RELATIVE";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{untraced(arg(&AnnotationText::referencePoint, as::coordinates, "(x, y)")),
                      untraced(arg(&AnnotationText::offset, as::coordinates, "(dx, dy)")),
                      arg(&AnnotationText::text, as::text, "\"text\"")};
  }
  bool operator==(const AnnotationText&) const = default;
};

// ---- Attributes
struct SetPolylineColourIndex {
  int index = 1;
  static constexpr std::string_view function = "SET POLYLINE COLOUR INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::polylineColourIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPolylineColourIndex::index, as::colourIndex, "colour index")};
  }
  bool operator==(const SetPolylineColourIndex&) const = default;
};

struct SetLinetype {
  int linetype = 1;
  static constexpr std::string_view function = "SET LINETYPE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::linetype;
  static constexpr auto arguments() { return std::tuple{arg(&SetLinetype::linetype, as::integer, "linetype")}; }
  bool operator==(const SetLinetype&) const = default;
};

struct SetLinewidthScaleFactor {
  double factor = 1.0;
  static constexpr std::string_view function = "SET LINEWIDTH SCALE FACTOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::linewidthScaleFactor;
  static constexpr auto arguments() { return std::tuple{arg(&SetLinewidthScaleFactor::factor, as::number, "factor")}; }
  bool operator==(const SetLinewidthScaleFactor&) const = default;
};

struct SetPolymarkerColourIndex {
  int index = 1;
  static constexpr std::string_view function = "SET POLYMARKER COLOUR INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::polymarkerColourIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPolymarkerColourIndex::index, as::colourIndex, "colour index")};
  }
  bool operator==(const SetPolymarkerColourIndex&) const = default;
};

struct SetMarkerType {
  int markerType = 3;
  static constexpr std::string_view function = "SET MARKER TYPE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::markerType;
  static constexpr auto arguments() { return std::tuple{arg(&SetMarkerType::markerType, as::integer, "marker type")}; }
  bool operator==(const SetMarkerType&) const = default;
};

struct SetMarkerSizeScaleFactor {
  double factor = 1.0;
  static constexpr std::string_view function = "SET MARKER SIZE SCALE FACTOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::markerSizeScaleFactor;
  static constexpr auto arguments() { return std::tuple{arg(&SetMarkerSizeScaleFactor::factor, as::number, "factor")}; }
  bool operator==(const SetMarkerSizeScaleFactor&) const = default;
};

struct SetInteriorColourIndex {
  int index = 1;
  static constexpr std::string_view function = "SET INTERIOR COLOUR INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::interiorColourIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetInteriorColourIndex::index, as::colourIndex, "colour index")};
  }
  bool operator==(const SetInteriorColourIndex&) const = default;
};

struct SetInteriorStyle {
  InteriorStyle style = InteriorStyle::Hollow;
  static constexpr std::string_view function = "SET INTERIOR STYLE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::interiorStyle;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetInteriorStyle::style, as::enumeration<InteriorStyle>("interior style"))};
  }
  bool operator==(const SetInteriorStyle&) const = default;
};

struct SetEdgeColourIndex {
  int index = 1;
  static constexpr std::string_view function = "SET EDGE COLOUR INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::edgeColourIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetEdgeColourIndex::index, as::colourIndex, "colour index")};
  }
  bool operator==(const SetEdgeColourIndex&) const = default;
};

struct SetEdgeFlag {
  EdgeFlag flag = EdgeFlag::Off;
  static constexpr std::string_view function = "SET EDGE FLAG";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::edgeFlag;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetEdgeFlag::flag, as::enumeration<EdgeFlag>("edge flag"), "ON | OFF")};
  }
  bool operator==(const SetEdgeFlag&) const = default;
};

struct SetEdgetype {
  int edgetype = 1;
  static constexpr std::string_view function = "SET EDGETYPE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::edgetype;
  static constexpr auto arguments() { return std::tuple{arg(&SetEdgetype::edgetype, as::integer, "edgetype")}; }
  bool operator==(const SetEdgetype&) const = default;
};

struct SetEdgewidthScaleFactor {
  double factor = 1.0;
  static constexpr std::string_view function = "SET EDGEWIDTH SCALE FACTOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::edgewidthScaleFactor;
  static constexpr auto arguments() { return std::tuple{arg(&SetEdgewidthScaleFactor::factor, as::number, "factor")}; }
  bool operator==(const SetEdgewidthScaleFactor&) const = default;
};

struct SetTextColourIndex {
  int index = 1;
  static constexpr std::string_view function = "SET TEXT COLOUR INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::textColourIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetTextColourIndex::index, as::colourIndex, "colour index")};
  }
  bool operator==(const SetTextColourIndex&) const = default;
};

struct SetCharacterHeight {
  double height = 0.01;
  static constexpr std::string_view function = "SET CHARACTER HEIGHT";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::characterHeight;
  static constexpr auto arguments() { return std::tuple{arg(&SetCharacterHeight::height, as::number, "height")}; }
  bool operator==(const SetCharacterHeight&) const = default;
};

struct SetCharacterUpVector {
  Vector2 up{0.0, 1.0};
  static constexpr std::string_view function = "SET CHARACTER UP VECTOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::characterUpVector;
  static constexpr auto arguments() { return std::tuple{arg(&SetCharacterUpVector::up, as::coordinates, "(x, y)")}; }
  bool operator==(const SetCharacterUpVector&) const = default;
};

struct SetTextPath {
  TextPath path = TextPath::Right;
  static constexpr std::string_view function = "SET TEXT PATH";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::textPath;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetTextPath::path, as::enumeration<TextPath>("text path"))};
  }
  bool operator==(const SetTextPath&) const = default;
};

struct AddNamesToSet {
  std::vector<int> names;
  static constexpr std::string_view function = "ADD NAMES TO SET";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::nameSet;
  static constexpr NameSetChange nameSetChange = NameSetChange::Add;
  static constexpr auto arguments() { return std::tuple{arg(&AddNamesToSet::names, as::names, "(name, ...)")}; }
  bool operator==(const AddNamesToSet&) const = default;
};

struct RemoveNamesFromSet {
  std::vector<int> names;
  static constexpr std::string_view function = "REMOVE NAMES FROM SET";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::nameSet;
  static constexpr NameSetChange nameSetChange = NameSetChange::Remove;
  static constexpr auto arguments() { return std::tuple{arg(&RemoveNamesFromSet::names, as::names, "(name, ...)")}; }
  bool operator==(const RemoveNamesFromSet&) const = default;
};

/// SET PICK IDENTIFIER: the traverser also records it in the current path level (pick paths).
struct SetPickIdentifier {
  int pickIdentifier = 0;
  static constexpr std::string_view function = "SET PICK IDENTIFIER";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::pickIdentifier;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPickIdentifier::pickIdentifier, as::integer, "pick identifier")};
  }
  bool operator==(const SetPickIdentifier&) const = default;
};

struct SetViewIndex {
  int viewIndex = 0;
  static constexpr std::string_view function = "SET VIEW INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::viewIndex;
  static constexpr auto arguments() { return std::tuple{arg(&SetViewIndex::viewIndex, as::viewIndex, "view index")}; }
  bool operator==(const SetViewIndex&) const = default;
};

/// SET TEXT FONT: a workstation draws an unavailable font as font 1.
struct SetTextFont {
  int font = 1;
  static constexpr std::string_view function = "SET TEXT FONT";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::textFont;
  static constexpr auto arguments() { return std::tuple{arg(&SetTextFont::font, as::integer, "font")}; }
  bool operator==(const SetTextFont&) const = default;
};

struct SetTextPrecision {
  TextPrecision precision = TextPrecision::String;
  static constexpr std::string_view function = "SET TEXT PRECISION";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::textPrecision;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetTextPrecision::precision, as::enumeration<TextPrecision>("text precision"))};
  }
  bool operator==(const SetTextPrecision&) const = default;
};

/// SET CHARACTER EXPANSION FACTOR: width / height ratio of the characters relative to the font's.
struct SetCharacterExpansionFactor {
  double factor = 1.0;
  static constexpr std::string_view function = "SET CHARACTER EXPANSION FACTOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::characterExpansionFactor;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetCharacterExpansionFactor::factor, as::number, "factor")};
  }
  bool operator==(const SetCharacterExpansionFactor&) const = default;
};

/// SET CHARACTER SPACING: extra space between character bodies, as a fraction of the height.
struct SetCharacterSpacing {
  double spacing = 0.0;
  static constexpr std::string_view function = "SET CHARACTER SPACING";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::characterSpacing;
  static constexpr auto arguments() { return std::tuple{arg(&SetCharacterSpacing::spacing, as::number, "spacing")}; }
  bool operator==(const SetCharacterSpacing&) const = default;
};

struct SetTextAlignment {
  TextAlignment alignment;
  static constexpr std::string_view function = "SET TEXT ALIGNMENT";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::textAlignment;
  static constexpr auto arguments() { return std::tuple{arg(&SetTextAlignment::alignment, as::alignment)}; }
  bool operator==(const SetTextAlignment&) const = default;
};

/// SET ANNOTATION TEXT CHARACTER HEIGHT: in NPC (annotation text is not transformed).
struct SetAnnotationTextCharacterHeight {
  double height = 0.01;
  static constexpr std::string_view function = "SET ANNOTATION TEXT CHARACTER HEIGHT";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::annotationCharacterHeight;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetAnnotationTextCharacterHeight::height, as::number, "height")};
  }
  bool operator==(const SetAnnotationTextCharacterHeight&) const = default;
};

struct SetAnnotationTextCharacterUpVector {
  Vector2 up{0.0, 1.0};
  static constexpr std::string_view function = "SET ANNOTATION TEXT CHARACTER UP VECTOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::annotationCharacterUpVector;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetAnnotationTextCharacterUpVector::up, as::coordinates, "(x, y)")};
  }
  bool operator==(const SetAnnotationTextCharacterUpVector&) const = default;
};

struct SetAnnotationTextPath {
  TextPath path = TextPath::Right;
  static constexpr std::string_view function = "SET ANNOTATION TEXT PATH";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::annotationTextPath;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetAnnotationTextPath::path, as::enumeration<TextPath>("text path"))};
  }
  bool operator==(const SetAnnotationTextPath&) const = default;
};

struct SetAnnotationTextAlignment {
  TextAlignment alignment;
  static constexpr std::string_view function = "SET ANNOTATION TEXT ALIGNMENT";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::annotationTextAlignment;
  static constexpr auto arguments() { return std::tuple{arg(&SetAnnotationTextAlignment::alignment, as::alignment)}; }
  bool operator==(const SetAnnotationTextAlignment&) const = default;
};

/// SET ANNOTATION STYLE: 1 unconnected, 2 lead line; a workstation draws others as 1.
struct SetAnnotationStyle {
  int style = 1;
  static constexpr std::string_view function = "SET ANNOTATION STYLE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::annotationStyle;
  static constexpr auto arguments() { return std::tuple{arg(&SetAnnotationStyle::style, as::integer, "style")}; }
  bool operator==(const SetAnnotationStyle&) const = default;
};

/// SET INTERIOR STYLE INDEX: the hatch style (HATCH) or pattern index (PATTERN). Any value is
/// accepted (hatch indices below 1 are workstation-dependent, ISO); a workstation draws an
/// unavailable hatch as hatch 1 and an undefined pattern as pattern 1.
struct SetInteriorStyleIndex {
  int index = 1;
  static constexpr std::string_view function = "SET INTERIOR STYLE INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::interiorStyleIndex;
  static constexpr auto arguments() { return std::tuple{arg(&SetInteriorStyleIndex::index, as::integer, "index")}; }
  bool operator==(const SetInteriorStyleIndex&) const = default;
};

/// SET PATTERN SIZE: the size of the whole pattern box (all dx × dy cells) along the pattern
/// reference vectors, in modelling coordinates.
struct SetPatternSize {
  Vector2 size{1.0, 1.0};
  static constexpr std::string_view function = "SET PATTERN SIZE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::patternSize;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPatternSize::size, as::coordinates, "(size x, size y)")};
  }
  bool operator==(const SetPatternSize&) const = default;
};

/// SET PATTERN REFERENCE POINT: the point (x, y, 0); it also resets the pattern reference
/// vectors to (1,0,0) and (0,1,0) (ISO).
struct SetPatternReferencePoint {
  Point2 point{0.0};
  static constexpr std::string_view function = "SET PATTERN REFERENCE POINT";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries =
      std::tuple{&TraversalAttributes::patternReferencePoint, &TraversalAttributes::patternReferenceVectors};
  static constexpr auto values(const SetPatternReferencePoint& e) {
    return std::tuple{Point3(e.point, 0.0), std::array<Vector3, 2>{Vector3(1, 0, 0), Vector3(0, 1, 0)}};
  }
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPatternReferencePoint::point, as::coordinates, "(x, y)")};
  }
  bool operator==(const SetPatternReferencePoint&) const = default;
};

/// SET PATTERN REFERENCE POINT AND VECTORS: the pattern box's corner and its x and y directions.
struct SetPatternReferencePointAndVectors {
  Point3 point{0.0};
  std::array<Vector3, 2> vectors{Vector3(1, 0, 0), Vector3(0, 1, 0)};
  static constexpr std::string_view function = "SET PATTERN REFERENCE POINT AND VECTORS";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries =
      std::tuple{&TraversalAttributes::patternReferencePoint, &TraversalAttributes::patternReferenceVectors};
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPatternReferencePointAndVectors::point, as::coordinates, "(x, y, z)"),
                      arg(&SetPatternReferencePointAndVectors::vectors,
                          as::vectorPair("pattern reference vectors", "((dx, dy, dz), (dx, dy, dz))"))};
  }
  bool operator==(const SetPatternReferencePointAndVectors&) const = default;
};

// ---- Cell arrays (appended after the first release)
/// CELL ARRAY 3: the parallelogram P, Q, R, (Q + R − P) in modelling coordinates, divided into
/// dx columns from P towards Q and dy rows from P towards R, each cell drawn in its colour index
/// (ISO 9592 §4.5.1). Traces show the dimensions.
struct CellArray3 {
  Point3 p{0.0}, q{0.0}, r{0.0};
  ColourIndexArray colours;
  static constexpr std::string_view function = "CELL ARRAY 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{untraced(arg(&CellArray3::p, as::coordinates, "(px, py, pz)")),
                      untraced(arg(&CellArray3::q, as::coordinates, "(qx, qy, qz)")),
                      untraced(arg(&CellArray3::r, as::coordinates, "(rx, ry, rz)")),
                      arg(&CellArray3::colours, as::colourArray, "dx, dy, (colour index, ...)")};
  }
  bool operator==(const CellArray3&) const = default;
};

/// CELL ARRAY: the rectangle with the diagonal corners P and Q at z = 0; columns run along x
/// from P, rows along y from P.
struct CellArray {
  Point2 p{0.0}, q{0.0};
  ColourIndexArray colours;
  static constexpr std::string_view function = "CELL ARRAY";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{untraced(arg(&CellArray::p, as::coordinates, "(px, py)")),
                      untraced(arg(&CellArray::q, as::coordinates, "(qx, qy)")),
                      arg(&CellArray::colours, as::colourArray, "dx, dy, (colour index, ...)")};
  }
  bool operator==(const CellArray&) const = default;
};

/// A cell array's parallelogram as P, Q, R (a CELL ARRAY's rectangle: P, (Qx, Py), (Px, Qy) at z = 0).
struct CellParallelogram {
  Point3 p, q, r;
  /// The corner of the cell grid at (column, row) = P + column·(Q − P)/dx + row·(R − P)/dy.
  Point3 corner(const ColourIndexArray& a, int column, int row) const {
    return p + (q - p) * (static_cast<double>(column) / a.dx) + (r - p) * (static_cast<double>(row) / a.dy);
  }
};
inline CellParallelogram cellParallelogram(const CellArray3& e) { return {e.p, e.q, e.r}; }
inline CellParallelogram cellParallelogram(const CellArray& e) {
  return {Point3(e.p, 0.0), Point3(e.q.x, e.p.y, 0.0), Point3(e.p.x, e.q.y, 0.0)};
}
// ---- Modelling clipping (ISO 9592 §4.5.3)
/// SET MODELLING CLIPPING VOLUME 3: half-spaces in modelling coordinates, taken to WC by the
/// composite transformation current when the element is traversed; REPLACE makes them the
/// volume, INTERSECT adds them to the current volume's.
struct SetModellingClippingVolume3 {
  ModellingClippingOperator op = ModellingClippingOperator::Replace;
  std::vector<HalfSpace3> halfSpaces;
  static constexpr std::string_view function = "SET MODELLING CLIPPING VOLUME 3";
  static constexpr ElementKind kind = ElementKind::ModellingClipping;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetModellingClippingVolume3::op,
                          as::enumeration<ModellingClippingOperator>("modelling clipping operator")),
                      arg(&SetModellingClippingVolume3::halfSpaces, as::halfSpaces, "((x, y, z), (nx, ny, nz)), ...")};
  }
  bool operator==(const SetModellingClippingVolume3&) const = default;
};

/// SET MODELLING CLIPPING VOLUME (2D): half-planes, the half-spaces through (x, y, 0) with
/// normals (nx, ny, 0).
struct SetModellingClippingVolume {
  ModellingClippingOperator op = ModellingClippingOperator::Replace;
  std::vector<HalfSpace> halfSpaces;
  static constexpr std::string_view function = "SET MODELLING CLIPPING VOLUME";
  static constexpr ElementKind kind = ElementKind::ModellingClipping;
  static constexpr auto arguments() {
    return std::tuple{
        arg(&SetModellingClippingVolume::op, as::enumeration<ModellingClippingOperator>("modelling clipping operator")),
        arg(&SetModellingClippingVolume::halfSpaces, as::halfSpaces, "((x, y), (nx, ny)), ...")};
  }
  bool operator==(const SetModellingClippingVolume&) const = default;
};

struct SetModellingClippingIndicator {
  ClippingIndicator indicator = ClippingIndicator::NoClip;
  static constexpr std::string_view function = "SET MODELLING CLIPPING INDICATOR";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::modellingClippingIndicator;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetModellingClippingIndicator::indicator,
                          as::enumeration<ClippingIndicator>("modelling clipping indicator"))};
  }
  bool operator==(const SetModellingClippingIndicator&) const = default;
};

/// RESTORE MODELLING CLIPPING VOLUME: back to the volume the structure inherited at its EXECUTE.
struct RestoreModellingClippingVolume {
  static constexpr std::string_view function = "RESTORE MODELLING CLIPPING VOLUME";
  static constexpr ElementKind kind = ElementKind::ModellingClipping;
  static constexpr auto arguments() { return std::tuple{}; }
  bool operator==(const RestoreModellingClippingVolume&) const = default;
};

// ---- Bundles: which workstation bundle each primitive class uses, and which aspects come from it
/// SET POLYLINE INDEX: the polyline bundle the BUNDLED polyline aspects come from (≥ 1, else
/// error 100; an index the workstation has not defined uses bundle 1).
struct SetPolylineIndex {
  int index = 1;
  static constexpr std::string_view function = "SET POLYLINE INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::polylineIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPolylineIndex::index, as::bundleIndex, "polyline index")};
  }
  bool operator==(const SetPolylineIndex&) const = default;
};

struct SetPolymarkerIndex {
  int index = 1;
  static constexpr std::string_view function = "SET POLYMARKER INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::polymarkerIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetPolymarkerIndex::index, as::bundleIndex, "polymarker index")};
  }
  bool operator==(const SetPolymarkerIndex&) const = default;
};

struct SetTextIndex {
  int index = 1;
  static constexpr std::string_view function = "SET TEXT INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::textIndex;
  static constexpr auto arguments() { return std::tuple{arg(&SetTextIndex::index, as::bundleIndex, "text index")}; }
  bool operator==(const SetTextIndex&) const = default;
};

struct SetInteriorIndex {
  int index = 1;
  static constexpr std::string_view function = "SET INTERIOR INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::interiorIndex;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetInteriorIndex::index, as::bundleIndex, "interior index")};
  }
  bool operator==(const SetInteriorIndex&) const = default;
};

struct SetEdgeIndex {
  int index = 1;
  static constexpr std::string_view function = "SET EDGE INDEX";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::edgeIndex;
  static constexpr auto arguments() { return std::tuple{arg(&SetEdgeIndex::index, as::bundleIndex, "edge index")}; }
  bool operator==(const SetEdgeIndex&) const = default;
};

/// SET INDIVIDUAL ASF: one aspect's source flag. It sets one entry of the flag array, the one
/// its aspect names (`flagOf`), not the whole array.
struct SetIndividualAsf {
  Aspect aspect = Aspect::Linetype;
  AspectSourceFlag flag = AspectSourceFlag::Individual;
  static constexpr std::string_view function = "SET INDIVIDUAL ASF";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::aspectSourceFlags;
  static constexpr std::size_t flagOf(const SetIndividualAsf& e) { return static_cast<std::size_t>(e.aspect); }
  static constexpr auto arguments() {
    return std::tuple{arg(&SetIndividualAsf::aspect, as::enumeration<Aspect>("aspect")),
                      arg(&SetIndividualAsf::flag, as::enumeration<AspectSourceFlag>("aspect source flag"))};
  }
  bool operator==(const SetIndividualAsf&) const = default;
};

// ---- Generalized drawing primitives (ISO 9592 §4.5.1; the registered ones in <phigs/gdp.hpp>)
/// GENERALIZED DRAWING PRIMITIVE 3: an identifier, a data record (here a list of reals) and
/// points in modelling coordinates. Stored whatever its identifier (PVT 04.01.08): a workstation
/// draws the GDPs its description lists and nothing for the others.
struct GeneralizedDrawingPrimitive3 {
  int identifier = 0;
  std::vector<double> data;
  std::vector<Point3> points;
  static constexpr std::string_view function = "GENERALIZED DRAWING PRIMITIVE 3";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{arg(&GeneralizedDrawingPrimitive3::identifier, as::integer, "GDP identifier"),
                      arg(&GeneralizedDrawingPrimitive3::data, as::numbers, "(data, ...)"),
                      arg(&GeneralizedDrawingPrimitive3::points, as::pointList, "(x, y, z), ...")};
  }
  bool operator==(const GeneralizedDrawingPrimitive3&) const = default;
};

/// GENERALIZED DRAWING PRIMITIVE: the 2D form, its points at z = 0.
struct GeneralizedDrawingPrimitive {
  int identifier = 0;
  std::vector<double> data;
  std::vector<Point2> points;
  static constexpr std::string_view function = "GENERALIZED DRAWING PRIMITIVE";
  static constexpr ElementKind kind = ElementKind::Primitive;
  static constexpr auto arguments() {
    return std::tuple{arg(&GeneralizedDrawingPrimitive::identifier, as::integer, "GDP identifier"),
                      arg(&GeneralizedDrawingPrimitive::data, as::numbers, "(data, ...)"),
                      arg(&GeneralizedDrawingPrimitive::points, as::pointList, "(x, y), ...")};
  }
  bool operator==(const GeneralizedDrawingPrimitive&) const = default;
};

/// GENERALIZED STRUCTURE ELEMENT: an identifier and a data record (bytes, as APPLICATION DATA's).
/// No GSE is registered (INQUIRE LIST OF AVAILABLE GENERALIZED STRUCTURE ELEMENTS is empty):
/// stored, archived and traced, and passed over by traversal, as ISO 9592 has unsupported GSEs.
struct GeneralizedStructureElement {
  int identifier = 0;
  std::string data;
  static constexpr std::string_view function = "GENERALIZED STRUCTURE ELEMENT";
  static constexpr ElementKind kind = ElementKind::Passive;
  static constexpr auto arguments() {
    return std::tuple{arg(&GeneralizedStructureElement::identifier, as::integer, "GSE identifier"),
                      arg(&GeneralizedStructureElement::data, as::data, "\"data\"")};
  }
  bool operator==(const GeneralizedStructureElement&) const = default;
};

// ---- Hidden line / hidden surface removal
/// SET HLHSR IDENTIFIER: how the primitives after it take part in the workstation's HLHSR mode.
/// The values are the C binding's: 0 PHIGS_HLHSR_ID_OFF (drawn over what was drawn before,
/// whatever its depth), 1 PHIGS_HLHSR_ID_ON (hidden by what is nearer, in mode ZBUFF); ISO
/// leaves them to the workstation, so any integer is an element (others act as OFF).
struct SetHlhsrIdentifier {
  int identifier = 0;
  static constexpr std::string_view function = "SET HLHSR IDENTIFIER";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::hlhsrIdentifier;
  static constexpr auto arguments() {
    return std::tuple{arg(&SetHlhsrIdentifier::identifier, as::integer, "HLHSR identifier")};
  }
  bool operator==(const SetHlhsrIdentifier&) const = default;
};

/// Every element a structure can hold. The order defines ElementType (index + 2).
using Element = std::variant<
    SetLocalTransformation3, SetLocalTransformation, SetGlobalTransformation3, SetGlobalTransformation,
    ExecuteStructure, Label, ApplicationData, Polyline3, Polyline, Polymarker3, Polymarker, FillArea3, FillArea,
    FillAreaSet3, FillAreaSet, Text3, Text, SetPolylineColourIndex, SetLinetype, SetLinewidthScaleFactor,
    SetPolymarkerColourIndex, SetMarkerType, SetMarkerSizeScaleFactor, SetInteriorColourIndex, SetInteriorStyle,
    SetEdgeColourIndex, SetEdgeFlag, SetEdgetype, SetEdgewidthScaleFactor, SetTextColourIndex, SetCharacterHeight,
    SetCharacterUpVector, SetTextPath, AddNamesToSet, RemoveNamesFromSet, SetPickIdentifier, SetViewIndex,
    // appended after the first release: earlier types keep their numbers
    SetTextFont, SetTextPrecision, SetCharacterExpansionFactor, SetCharacterSpacing, SetTextAlignment, AnnotationText3,
    AnnotationText, SetAnnotationTextCharacterHeight, SetAnnotationTextCharacterUpVector, SetAnnotationTextPath,
    SetAnnotationTextAlignment, SetAnnotationStyle, SetInteriorStyleIndex, SetPatternSize, SetPatternReferencePoint,
    SetPatternReferencePointAndVectors, CellArray3, CellArray, SetModellingClippingVolume3, SetModellingClippingVolume,
    SetModellingClippingIndicator, RestoreModellingClippingVolume, SetPolylineIndex, SetPolymarkerIndex, SetTextIndex,
    SetInteriorIndex, SetEdgeIndex, SetIndividualAsf, GeneralizedDrawingPrimitive3, GeneralizedDrawingPrimitive,
    GeneralizedStructureElement, SetHlhsrIdentifier>;

/// Element types as INQUIRE ELEMENT TYPE AND SIZE reports them: `All` and `Nil` are the
/// pseudo-types of ELEMENT SEARCH (PELEM_ALL 0, PELEM_NIL 1: the empty slot at position 0);
/// the type of T is elementType<T>, its variant index + 2 (archives and the C binding keep
/// these numbers: new types are appended to the variant).
enum class ElementType : int { All = 0, Nil = 1 };

namespace element_detail {
template <class T, class Variant>
struct VariantIndex;
template <class T, class... Ts>
struct VariantIndex<T, std::variant<Ts...>> {
  static constexpr std::size_t value = [] {
    constexpr bool same[] = {std::is_same_v<T, Ts>...};
    for (std::size_t i = 0; i < sizeof...(Ts); ++i)
      if (same[i]) return i;
    return sizeof...(Ts);
  }();
  static_assert(value < sizeof...(Ts), "not an element type (add it to phigs::Element)");
};
}  // namespace element_detail

/// The type number of element type T.
template <class T>
inline constexpr ElementType elementType = static_cast<ElementType>(element_detail::VariantIndex<T, Element>::value +
                                                                    2);
/// The number of element types, All and Nil included.
inline constexpr int elementTypeCount = static_cast<int>(std::variant_size_v<Element>) + 2;

/// Every alternative of Element is described.
static_assert([]<std::size_t... I>(std::index_sequence<I...>) {
  return (ElementDescription<std::variant_alternative_t<I, Element>> && ...);
}(std::make_index_sequence<std::variant_size_v<Element>>{}));

/// Every attribute names the state entries it sets, and their number matches its values.
template <class T>
concept AttributeDescription = T::kind != ElementKind::Attribute || requires {
  T::entries;
};
static_assert(
    []<std::size_t... I>(std::index_sequence<I...>) {
      return (AttributeDescription<std::variant_alternative_t<I, Element>> && ...);
    }(std::make_index_sequence<std::variant_size_v<Element>>{}),
    "an attribute without `entries`");

/// The traversal state entries attribute T sets, as a tuple of member pointers.
template <class T>
constexpr auto attributeEntries() {
  if constexpr (requires { std::tuple_size<std::remove_cvref_t<decltype(T::entries)>>::value; })
    return T::entries;
  else
    return std::tuple{T::entries};
}
/// The values attribute e sets them to: its description's `values(e)` if it has one (SET
/// PATTERN REFERENCE POINT also resets the vectors), else its arguments in order.
template <class T>
auto attributeValues(const T& e) {
  if constexpr (requires { T::values(e); })
    return T::values(e);
  else
    return std::apply([&](const auto&... a) { return std::forward_as_tuple(e.*(a.field)...); }, T::arguments());
}

/// Applies attribute e to the state list `s`. `undo.save(entry)` is called with each entry
/// before it changes, and `undo.nameChanged(change, name)` for each name the name set really
/// gained or lost (how the traverser restores a parent's attributes).
template <class T, class Undo>
requires(T::kind == ElementKind::Attribute) void applyAttribute(TraversalAttributes& s, const T& e, Undo& undo) {
  if constexpr (requires { T::nameSetChange; }) {
    for (int name : e.names) {
      const bool changed =
          T::nameSetChange == NameSetChange::Add ? (s.*T::entries).insert(name) : (s.*T::entries).erase(name);
      if (changed) undo.nameChanged(T::nameSetChange, name);
    }
  } else if constexpr (requires { T::flagOf(e); }) {
    auto& flags = s.*T::entries;
    const std::size_t i = T::flagOf(e);
    if (i >= flags.size()) return;  // validation refuses such an element (2202)
    undo.save(flags[i]);
    flags[i] = e.flag;
  } else {
    constexpr auto entries = attributeEntries<T>();
    const auto values = attributeValues(e);
    static_assert(std::tuple_size_v<decltype(entries)> == std::tuple_size_v<decltype(values)>,
                  "an attribute sets one entry per value");
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((undo.save(s.*std::get<I>(entries)), s.*std::get<I>(entries) = std::get<I>(values)), ...);
    }
    (std::make_index_sequence<std::tuple_size_v<decltype(entries)>>{});
  }
}

/// The type of an element.
inline ElementType typeOf(const Element& e) noexcept {
  return static_cast<ElementType>(static_cast<int>(e.index()) + 2);
}
/// The PHIGS function name that creates elements of this type ("SET LOCAL TRANSFORMATION 3").
std::string_view functionName(ElementType type) noexcept;
/// The short name traces and ELEMENT SEARCH type lists use: "polyline3", "marker_type", "label".
std::string traceName(ElementType type);
/// What elements of this type do in traversal (All and Nil: Passive).
ElementKind kindOf(ElementType type) noexcept;
/// True for output primitives (POLYLINE 3 ... TEXT, ANNOTATION TEXT RELATIVE 3 and 2D, CELL ARRAY 3 and 2D,
/// GENERALIZED DRAWING PRIMITIVE 3 and 2D).
inline bool isOutputPrimitive(ElementType type) noexcept { return kindOf(type) == ElementKind::Primitive; }
/// Checks an element's arguments as element creation does (113 colour index < 0, 114 view
/// index < 0, 117 colour index array dimensions, 2202 enumeration out of range, -102
/// non-finite numbers).
ErrorCode validate(const Element& e) noexcept;
/// The structure an EXECUTE STRUCTURE element refers to, or nullptr for other elements.
inline const StructureId* executedStructure(const Element& e) noexcept {
  const auto* exec = std::get_if<ExecuteStructure>(&e);
  return exec ? &exec->structure : nullptr;
}

/// Calls f(p) with the primitive p if `e` is an output primitive (f must take every primitive
/// type: a primitive a drawing forgets is a compile error); does nothing for other elements.
template <class F>
void visitPrimitive(const Element& e, F&& f) {
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (T::kind == ElementKind::Primitive) {
          static_assert(std::is_invocable_v<F&, const T&>, "a drawing must handle every output primitive");
          f(p);
        }
      },
      e);
}

}  // namespace phigs

#include <phigs/element.hpp>

#include <cctype>
#include <cmath>

namespace phigs {

std::string_view functionName(ElementType type) noexcept {
  switch (type) {
    case ElementType::All: return "ALL";
    case ElementType::Nil: return "NIL";
    case ElementType::SetLocalTransformation3: return "SET LOCAL TRANSFORMATION 3";
    case ElementType::SetLocalTransformation: return "SET LOCAL TRANSFORMATION";
    case ElementType::SetGlobalTransformation3: return "SET GLOBAL TRANSFORMATION 3";
    case ElementType::SetGlobalTransformation: return "SET GLOBAL TRANSFORMATION";
    case ElementType::ExecuteStructure: return "EXECUTE STRUCTURE";
    case ElementType::Label: return "LABEL";
    case ElementType::ApplicationData: return "APPLICATION DATA";
    case ElementType::Polyline3: return "POLYLINE 3";
    case ElementType::Polyline: return "POLYLINE";
    case ElementType::Polymarker3: return "POLYMARKER 3";
    case ElementType::Polymarker: return "POLYMARKER";
    case ElementType::FillArea3: return "FILL AREA 3";
    case ElementType::FillArea: return "FILL AREA";
    case ElementType::FillAreaSet3: return "FILL AREA SET 3";
    case ElementType::FillAreaSet: return "FILL AREA SET";
    case ElementType::Text3: return "TEXT 3";
    case ElementType::Text: return "TEXT";
    case ElementType::SetPolylineColourIndex: return "SET POLYLINE COLOUR INDEX";
    case ElementType::SetLinetype: return "SET LINETYPE";
    case ElementType::SetLinewidthScaleFactor: return "SET LINEWIDTH SCALE FACTOR";
    case ElementType::SetPolymarkerColourIndex: return "SET POLYMARKER COLOUR INDEX";
    case ElementType::SetMarkerType: return "SET MARKER TYPE";
    case ElementType::SetMarkerSizeScaleFactor: return "SET MARKER SIZE SCALE FACTOR";
    case ElementType::SetInteriorColourIndex: return "SET INTERIOR COLOUR INDEX";
    case ElementType::SetInteriorStyle: return "SET INTERIOR STYLE";
    case ElementType::SetEdgeColourIndex: return "SET EDGE COLOUR INDEX";
    case ElementType::SetEdgeFlag: return "SET EDGE FLAG";
    case ElementType::SetEdgetype: return "SET EDGETYPE";
    case ElementType::SetEdgewidthScaleFactor: return "SET EDGEWIDTH SCALE FACTOR";
    case ElementType::SetTextColourIndex: return "SET TEXT COLOUR INDEX";
    case ElementType::SetCharacterHeight: return "SET CHARACTER HEIGHT";
    case ElementType::SetCharacterUpVector: return "SET CHARACTER UP VECTOR";
    case ElementType::SetTextPath: return "SET TEXT PATH";
    case ElementType::AddNamesToSet: return "ADD NAMES TO SET";
    case ElementType::RemoveNamesFromSet: return "REMOVE NAMES FROM SET";
    case ElementType::SetPickIdentifier: return "SET PICK IDENTIFIER";
    case ElementType::SetViewIndex: return "SET VIEW INDEX";
    case ElementType::SetTextFont: return "SET TEXT FONT";
    case ElementType::SetTextPrecision: return "SET TEXT PRECISION";
    case ElementType::SetCharacterExpansionFactor: return "SET CHARACTER EXPANSION FACTOR";
    case ElementType::SetCharacterSpacing: return "SET CHARACTER SPACING";
    case ElementType::SetTextAlignment: return "SET TEXT ALIGNMENT";
    case ElementType::AnnotationText3: return "ANNOTATION TEXT RELATIVE 3";
    case ElementType::AnnotationText: return "ANNOTATION TEXT RELATIVE";
    case ElementType::SetAnnotationTextCharacterHeight: return "SET ANNOTATION TEXT CHARACTER HEIGHT";
    case ElementType::SetAnnotationTextCharacterUpVector: return "SET ANNOTATION TEXT CHARACTER UP VECTOR";
    case ElementType::SetAnnotationTextPath: return "SET ANNOTATION TEXT PATH";
    case ElementType::SetAnnotationTextAlignment: return "SET ANNOTATION TEXT ALIGNMENT";
    case ElementType::SetAnnotationStyle: return "SET ANNOTATION STYLE";
    case ElementType::SetInteriorStyleIndex: return "SET INTERIOR STYLE INDEX";
    case ElementType::SetPatternSize: return "SET PATTERN SIZE";
    case ElementType::SetPatternReferencePoint: return "SET PATTERN REFERENCE POINT";
    case ElementType::SetPatternReferencePointAndVectors: return "SET PATTERN REFERENCE POINT AND VECTORS";
  }
  return "UNKNOWN";
}

std::string traceName(ElementType type) {
  std::string name(functionName(type));
  if (name.rfind("SET ", 0) == 0) name.erase(0, 4);
  if (name.size() > 2 && name.compare(name.size() - 2, 2, " 3") == 0)
    name.erase(name.size() - 2, 1);  // "POLYLINE 3" → "POLYLINE3"
  for (char& c : name) c = c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

bool isOutputPrimitive(ElementType type) noexcept {
  return (type >= ElementType::Polyline3 && type <= ElementType::Text) || type == ElementType::AnnotationText3 ||
         type == ElementType::AnnotationText;
}

namespace {

bool finite(double v) { return std::isfinite(v); }
bool finite(const Point2& p) { return finite(p.x) && finite(p.y); }
bool finite(const Point3& p) { return finite(p.x) && finite(p.y) && finite(p.z); }
template <class P>
bool finite(const std::vector<P>& points) {
  for (const auto& p : points)
    if (!finite(p)) return false;
  return true;
}
bool validCompose(ComposeType t) {
  return t == ComposeType::Preconcatenate || t == ComposeType::Postconcatenate ||
         t == ComposeType::Replace;
}
ErrorCode colour(int index) { return index < 0 ? ErrorCode::ColourIndexInvalid : ErrorCode::None; }

struct Validator {
  ErrorCode operator()(const SetLocalTransformation3& e) const {
    if (!validCompose(e.compose)) return ErrorCode::EnumerationOutOfRange;
    return isFinite(e.matrix) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetLocalTransformation& e) const {
    if (!validCompose(e.compose)) return ErrorCode::EnumerationOutOfRange;
    return isFinite(e.matrix) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetGlobalTransformation3& e) const {
    return isFinite(e.matrix) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetGlobalTransformation& e) const {
    return isFinite(e.matrix) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const Polyline3& e) const { return pts(e.points); }
  ErrorCode operator()(const Polyline& e) const { return pts(e.points); }
  ErrorCode operator()(const Polymarker3& e) const { return pts(e.points); }
  ErrorCode operator()(const Polymarker& e) const { return pts(e.points); }
  ErrorCode operator()(const FillArea3& e) const { return pts(e.points); }
  ErrorCode operator()(const FillArea& e) const { return pts(e.points); }
  ErrorCode operator()(const FillAreaSet3& e) const {
    for (const auto& s : e.sets)
      if (!finite(s)) return ErrorCode::ValueNotFinite;
    return ErrorCode::None;
  }
  ErrorCode operator()(const FillAreaSet& e) const {
    for (const auto& s : e.sets)
      if (!finite(s)) return ErrorCode::ValueNotFinite;
    return ErrorCode::None;
  }
  ErrorCode operator()(const Text3& e) const {
    return finite(e.position) && finite(e.directions[0]) && finite(e.directions[1])
               ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const Text& e) const {
    return finite(e.position) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetPolylineColourIndex& e) const { return colour(e.index); }
  ErrorCode operator()(const SetPolymarkerColourIndex& e) const { return colour(e.index); }
  ErrorCode operator()(const SetInteriorColourIndex& e) const { return colour(e.index); }
  ErrorCode operator()(const SetEdgeColourIndex& e) const { return colour(e.index); }
  ErrorCode operator()(const SetTextColourIndex& e) const { return colour(e.index); }
  ErrorCode operator()(const SetLinewidthScaleFactor& e) const { return num(e.factor); }
  ErrorCode operator()(const SetMarkerSizeScaleFactor& e) const { return num(e.factor); }
  ErrorCode operator()(const SetEdgewidthScaleFactor& e) const { return num(e.factor); }
  ErrorCode operator()(const SetCharacterHeight& e) const { return num(e.height); }
  ErrorCode operator()(const SetCharacterUpVector& e) const {
    return finite(e.up) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetInteriorStyle& e) const {
    const int v = static_cast<int>(e.style);
    return v < 0 || v > 4 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const SetEdgeFlag& e) const {
    const int v = static_cast<int>(e.flag);
    return v < 0 || v > 1 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const SetTextPath& e) const {
    const int v = static_cast<int>(e.path);
    return v < 0 || v > 3 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const SetTextPrecision& e) const {
    const int v = static_cast<int>(e.precision);
    return v < 0 || v > 2 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const SetCharacterExpansionFactor& e) const { return num(e.factor); }
  ErrorCode operator()(const SetCharacterSpacing& e) const { return num(e.spacing); }
  ErrorCode operator()(const SetTextAlignment& e) const {
    const int h = static_cast<int>(e.alignment.horizontal), v = static_cast<int>(e.alignment.vertical);
    return h < 0 || h > 3 || v < 0 || v > 5 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const AnnotationText3& e) const {
    return finite(e.referencePoint) && finite(e.offset) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const AnnotationText& e) const {
    return finite(e.referencePoint) && finite(e.offset) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetAnnotationTextCharacterHeight& e) const { return num(e.height); }
  ErrorCode operator()(const SetAnnotationTextCharacterUpVector& e) const {
    return finite(e.up) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetAnnotationTextPath& e) const {
    const int v = static_cast<int>(e.path);
    return v < 0 || v > 3 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const SetAnnotationTextAlignment& e) const {
    const int h = static_cast<int>(e.alignment.horizontal), v = static_cast<int>(e.alignment.vertical);
    return h < 0 || h > 3 || v < 0 || v > 5 ? ErrorCode::EnumerationOutOfRange : ErrorCode::None;
  }
  ErrorCode operator()(const SetPatternSize& e) const {
    return finite(e.size) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetPatternReferencePoint& e) const {
    return finite(e.point) ? ErrorCode::None : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetPatternReferencePointAndVectors& e) const {
    return finite(e.point) && finite(e.vectors[0]) && finite(e.vectors[1]) ? ErrorCode::None
                                                                           : ErrorCode::ValueNotFinite;
  }
  ErrorCode operator()(const SetViewIndex& e) const {
    return e.viewIndex < 0 ? ErrorCode::ViewIndexInvalid : ErrorCode::None;
  }
  template <class T>
  ErrorCode operator()(const T&) const { return ErrorCode::None; }

  template <class P>
  static ErrorCode pts(const std::vector<P>& p) { return finite(p) ? ErrorCode::None : ErrorCode::ValueNotFinite; }
  static ErrorCode num(double v) { return finite(v) ? ErrorCode::None : ErrorCode::ValueNotFinite; }
};

} // namespace

ErrorCode validate(const Element& e) noexcept { return std::visit(Validator{}, e); }

std::string_view toString(ComposeType type) noexcept {
  switch (type) {
    case ComposeType::Preconcatenate: return "PRECONCATENATE";
    case ComposeType::Postconcatenate: return "POSTCONCATENATE";
    case ComposeType::Replace: return "REPLACE";
  }
  return "?";
}
std::string_view toString(InteriorStyle s) noexcept {
  switch (s) {
    case InteriorStyle::Hollow: return "HOLLOW";
    case InteriorStyle::Solid: return "SOLID";
    case InteriorStyle::Pattern: return "PATTERN";
    case InteriorStyle::Hatch: return "HATCH";
    case InteriorStyle::Empty: return "EMPTY";
  }
  return "?";
}
std::string_view toString(EdgeFlag f) noexcept { return f == EdgeFlag::On ? "ON" : "OFF"; }
std::string_view toString(TextPath p) noexcept {
  switch (p) {
    case TextPath::Right: return "RIGHT";
    case TextPath::Left: return "LEFT";
    case TextPath::Up: return "UP";
    case TextPath::Down: return "DOWN";
  }
  return "?";
}

std::string_view toString(TextPrecision p) noexcept {
  switch (p) {
    case TextPrecision::String: return "STRING";
    case TextPrecision::Char: return "CHAR";
    case TextPrecision::Stroke: return "STROKE";
  }
  return "?";
}
std::string_view toString(HorizontalAlignment a) noexcept {
  switch (a) {
    case HorizontalAlignment::Normal: return "NORMAL";
    case HorizontalAlignment::Left: return "LEFT";
    case HorizontalAlignment::Centre: return "CENTRE";
    case HorizontalAlignment::Right: return "RIGHT";
  }
  return "?";
}
std::string_view toString(VerticalAlignment a) noexcept {
  switch (a) {
    case VerticalAlignment::Normal: return "NORMAL";
    case VerticalAlignment::Top: return "TOP";
    case VerticalAlignment::Cap: return "CAP";
    case VerticalAlignment::Half: return "HALF";
    case VerticalAlignment::Base: return "BASE";
    case VerticalAlignment::Bottom: return "BOTTOM";
  }
  return "?";
}

} // namespace phigs

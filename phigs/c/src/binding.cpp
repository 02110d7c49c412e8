// The ISO C binding (ISO/IEC 9593-4) over phigs::Phigs. Every entry point catches every
// exception: std::bad_alloc becomes error 900, anything else PHIGS_ERR_INTERNAL. Errors the
// C++ session reports during a call are collected and handed to the C error handler after the
// call returns, with the binding's function identifier, so a handler may call inquiries.
#include <phigs/phigs.h>

#include "session.hpp"

#include <phigs/gdp.hpp>
#include <phigs/matrix.hpp>
#include <phigs/phigs.hpp>
#include <phigs/files/file_lock.hpp>
#include <phigs/script/archive_file.hpp>
#include <phigs/spatial_search.hpp>
#include <phigs/trace.hpp>
#ifdef PHIGS_C_WITH_VTK
#include <phigs/vtk/workstation.hpp>
#endif

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <iterator>
#include <new>
#include <optional>
#include <set>
#include <string>
#include <vector>

extern "C" {
Pint phigs_ws_type_x_tool = PHIGS_WS_TYPE_WINDOW;
Pint phigs_ws_type_x_drawable = PHIGS_WS_TYPE_WINDOW;
}

namespace phigs::c {
namespace {

constexpr const char* traceTypeName = "c-trace";

/// The trace workstation of the binding: the numeric table, to a file or stdout, at each update.
class TraceFileWorkstation : public TraceWorkstation {
 public:
  TraceFileWorkstation(WorkstationId id, std::string path) : TraceWorkstation(id), path_(std::move(path)) {}
  void update(const Phigs& phigs) override {
    TraceWorkstation::update(phigs);
    if (path_.empty()) {
      writeTable(std::cout, lastTrace(), MatrixMode::Numeric);
      std::cout.flush();
      return;
    }
    std::ofstream out(path_, std::ios::trunc);
    writeTable(out, lastTrace(), MatrixMode::Numeric);
  }

 private:
  std::string path_;
};

struct State {
  std::unique_ptr<Phigs> phigs;
  bool hasErrorFile = false;
  std::string errorFile;
  Perr_hand_func handler = perr_hand;
  Perr_mode errorMode = PERR_ON;
  std::vector<int> pending;
  /// Stores by handle: a Pstore is a number, never reused, so a deleted store is always known.
  std::map<std::uintptr_t, std::unique_ptr<Store>> stores;
  std::uintptr_t nextStore = 1;
  /// Open archive files by archive identifier.
  std::map<int, script::ArchiveFile> archives;
  /// What popen_ws was given, by workstation (for INQUIRE WORKSTATION CONNECTION AND TYPE).
  struct Connection {
    Pint type = 0;
    std::string path;           ///< the connection identifier of the path types
    const void* raw = nullptr;  ///< the window's, as given
  };
  std::map<int, Connection> connections;
};

State& state() {
  static State s;
  return s;
}

const char* errorFileArgument() {
  const State& s = state();
  return s.hasErrorFile ? s.errorFile.c_str() : nullptr;
}

/// Hands the errors of the call just made to the C handler.
void dispatch(Pint function) {
  State& s = state();
  if (s.pending.empty()) return;
  std::vector<int> errors;
  errors.swap(s.pending);
  for (int e : errors) {
    if (s.errorMode == PERR_OFF) continue;
    s.handler(e, function, errorFileArgument());
  }
}

/// An error the binding itself detects (state, lists, exceptions), reported as PHIGS does.
void raise(int error, Pint function) {
  state().pending.push_back(error);
  dispatch(function);
}

/// Runs one non-inquiry function: PHIGS must be open; exceptions become errors.
template <class F>
void call(Pint function, F&& body) {
  State& s = state();
  if (!s.phigs) {
    raise(static_cast<int>(ErrorCode::RequiresPhigsOpen), function);
    return;
  }
  try {
    body(*s.phigs);
  } catch (const std::bad_alloc&) {
    s.pending.push_back(static_cast<int>(ErrorCode::StorageOverflow));
  } catch (...) {
    s.pending.push_back(PHIGS_ERR_INTERNAL);
  }
  dispatch(function);
}

/// Runs one inquiry: the error goes to *error_ind only.
template <class F>
void inquire(Pint* errorInd, F&& body) {
  Pint ignored = 0;
  Pint& error = errorInd ? *errorInd : ignored;
  error = 0;
  State& s = state();
  if (!s.phigs) {
    error = static_cast<int>(ErrorCode::RequiresPhigsOpen);
    return;
  }
  try {
    error = static_cast<Pint>(body(static_cast<const Phigs&>(*s.phigs)));
  } catch (const std::bad_alloc&) {
    error = static_cast<int>(ErrorCode::StorageOverflow);
  } catch (...) {
    error = PHIGS_ERR_INTERNAL;
  }
}

/// Thrown by the conversions when a list or pointer argument is malformed; edit() and utility()
/// turn it into PHIGS_ERR_BAD_LIST.
struct BadList {};

/// The pointer arguments a function needs, or BadList.
template <class... T>
void need(const T*... pointers) {
  if (!(pointers && ...)) throw BadList{};
}

/// Runs one utility (no PHIGS state needed).
template <class F>
void utility(Pint* errorInd, F&& body) {
  Pint ignored = 0;
  Pint& error = errorInd ? *errorInd : ignored;
  try {
    error = static_cast<Pint>(body());
  } catch (const BadList&) {
    error = PHIGS_ERR_BAD_LIST;
  } catch (const std::bad_alloc&) {
    error = static_cast<int>(ErrorCode::StorageOverflow);
  } catch (...) {
    error = PHIGS_ERR_INTERNAL;
  }
}

void report(ErrorCode code) {
  if (code != ErrorCode::None) state().pending.push_back(static_cast<int>(code));
}

// ---- Conversions: the one place Pmatrix3 [row][col] meets GLM's [col][row]

Matrix4 toMatrix4(const Pfloat m[4][4]) {
  RowMajor4 values{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) values[static_cast<std::size_t>(r * 4 + c)] = m[r][c];
  return fromRowMajor(values);
}
Matrix3 toMatrix3(const Pfloat m[3][3]) {
  RowMajor3 values{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) values[static_cast<std::size_t>(r * 3 + c)] = m[r][c];
  return fromRowMajor(values);
}
void fromMatrix4(const Matrix4& m, Pfloat out[4][4]) {
  const RowMajor4 values = toRowMajor(m);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[r][c] = static_cast<Pfloat>(values[static_cast<std::size_t>(r * 4 + c)]);
}
void fromMatrix3(const Matrix3& m, Pfloat out[3][3]) {
  const RowMajor3 values = toRowMajor(m);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r][c] = static_cast<Pfloat>(values[static_cast<std::size_t>(r * 3 + c)]);
}

Point3 toPoint(const Ppoint3& p) { return {p.x, p.y, p.z}; }
Point2 toPoint(const Ppoint& p) { return {p.x, p.y}; }
Vector3 toVector(const Pvec3& v) { return {v.delta_x, v.delta_y, v.delta_z}; }
Vector2 toVector(const Pvec& v) { return {v.delta_x, v.delta_y}; }
Ppoint3 toC(const Point3& p) { return {static_cast<Pfloat>(p.x), static_cast<Pfloat>(p.y), static_cast<Pfloat>(p.z)}; }
Ppoint toC(const Point2& p) { return {static_cast<Pfloat>(p.x), static_cast<Pfloat>(p.y)}; }
Pvec3 toCVector(const Vector3& v) {
  return {static_cast<Pfloat>(v.x), static_cast<Pfloat>(v.y), static_cast<Pfloat>(v.z)};
}
Pvec toCVector(const Vector2& v) { return {static_cast<Pfloat>(v.x), static_cast<Pfloat>(v.y)}; }
Limit3 toLimit(const Plimit3& l) { return {l.x_min, l.x_max, l.y_min, l.y_max, l.z_min, l.z_max}; }
Limit2 toLimit(const Plimit& l) { return {l.x_min, l.x_max, l.y_min, l.y_max}; }
Plimit toC2D(const Limit3& l) {
  auto f = [](double v) { return static_cast<Pfloat>(v); };
  return {f(l.xmin), f(l.xmax), f(l.ymin), f(l.ymax)};
}
Plimit3 toC(const Limit3& l) {
  auto f = [](double v) { return static_cast<Pfloat>(v); };
  return {f(l.xmin), f(l.xmax), f(l.ymin), f(l.ymax), f(l.zmin), f(l.zmax)};
}

template <class T>
void checkList(int count, const T* items) {
  if (count < 0 || (count > 0 && !items)) throw BadList{};
}
std::vector<Point3> toPoints(const Ppoint_list3* list) {
  if (!list) throw BadList{};
  checkList(list->num_points, list->points);
  std::vector<Point3> out;
  out.reserve(static_cast<std::size_t>(list->num_points));
  for (int i = 0; i < list->num_points; ++i) out.push_back(toPoint(list->points[i]));
  return out;
}
std::vector<Point2> toPoints(const Ppoint_list* list) {
  if (!list) throw BadList{};
  checkList(list->num_points, list->points);
  std::vector<Point2> out;
  out.reserve(static_cast<std::size_t>(list->num_points));
  for (int i = 0; i < list->num_points; ++i) out.push_back(toPoint(list->points[i]));
  return out;
}
template <class List, class Point>
std::vector<std::vector<Point>> toSets(const List* lists) {
  if (!lists) throw BadList{};
  checkList(lists->num_point_lists, lists->point_lists);
  std::vector<std::vector<Point>> out;
  out.reserve(static_cast<std::size_t>(lists->num_point_lists));
  for (int i = 0; i < lists->num_point_lists; ++i) out.push_back(toPoints(&lists->point_lists[i]));
  return out;
}
/// A Phalf_space_list3 / Phalf_space_list as the library's half-spaces.
template <class H, class List>
std::vector<H> toHalfSpaces(const List* list) {
  if (!list) throw BadList{};
  checkList(list->num_half_spaces, list->half_spaces);
  std::vector<H> out;
  for (int i = 0; i < list->num_half_spaces; ++i)
    out.push_back({toPoint(list->half_spaces[i].point), toVector(list->half_spaces[i].norm)});
  return out;
}
std::vector<int> toInts(const Pint_list* list) {
  if (!list) throw BadList{};
  checkList(list->num_ints, list->ints);
  return {list->ints, list->ints + list->num_ints};
}
std::string toText(const char* s) {
  if (!s) throw BadList{};
  return s;
}
Filter toFilter(const Pfilter* f) {
  if (!f) throw BadList{};
  return Filter{NameSet::of(toInts(&f->incl_set)), NameSet::of(toInts(&f->excl_set))};
}

/// The same as call(), with BadList turned into PHIGS_ERR_BAD_LIST.
template <class F>
void edit(Pint function, F&& body) {
  call(function, [&](Phigs& ph) {
    try {
      body(ph);
    } catch (const BadList&) {
      state().pending.push_back(PHIGS_ERR_BAD_LIST);
    }
  });
}

/// An element-creating function: the state (a structure open, error 5) is checked before the
/// arguments, as PHIGS orders its errors.
template <class F>
void element(Pint function, F&& body) {
  edit(function, [&](Phigs& ph) {
    if (!ph.inquireOpenStructure()) return report(ErrorCode::RequiresStructureOpen);
    body(ph);
  });
}

// ---- Element types: the binding's Pelem_type ↔ ElementType

struct TypePair {
  ElementType cpp;
  Pelem_type c;
};
constexpr TypePair typePairs[] = {
    {ElementType::All, PELEM_ALL},
    {ElementType::Nil, PELEM_NIL},
    {elementType<SetLocalTransformation3>, PELEM_LOCAL_MODEL_TRAN3},
    {elementType<SetLocalTransformation>, PELEM_LOCAL_MODEL_TRAN},
    {elementType<SetGlobalTransformation3>, PELEM_GLOBAL_MODEL_TRAN3},
    {elementType<SetGlobalTransformation>, PELEM_GLOBAL_MODEL_TRAN},
    {elementType<ExecuteStructure>, PELEM_EXEC_STRUCT},
    {elementType<Label>, PELEM_LABEL},
    {elementType<ApplicationData>, PELEM_APPL_DATA},
    {elementType<Polyline3>, PELEM_POLYLINE3},
    {elementType<Polyline>, PELEM_POLYLINE},
    {elementType<Polymarker3>, PELEM_POLYMARKER3},
    {elementType<Polymarker>, PELEM_POLYMARKER},
    {elementType<FillArea3>, PELEM_FILL_AREA3},
    {elementType<FillArea>, PELEM_FILL_AREA},
    {elementType<FillAreaSet3>, PELEM_FILL_AREA_SET3},
    {elementType<FillAreaSet>, PELEM_FILL_AREA_SET},
    {elementType<Text3>, PELEM_TEXT3},
    {elementType<Text>, PELEM_TEXT},
    {elementType<SetPolylineColourIndex>, PELEM_LINE_COLR_IND},
    {elementType<SetLinetype>, PELEM_LINETYPE},
    {elementType<SetLinewidthScaleFactor>, PELEM_LINEWIDTH},
    {elementType<SetPolymarkerColourIndex>, PELEM_MARKER_COLR_IND},
    {elementType<SetMarkerType>, PELEM_MARKER_TYPE},
    {elementType<SetMarkerSizeScaleFactor>, PELEM_MARKER_SIZE},
    {elementType<SetInteriorColourIndex>, PELEM_INT_COLR_IND},
    {elementType<SetInteriorStyle>, PELEM_INT_STYLE},
    {elementType<SetEdgeColourIndex>, PELEM_EDGE_COLR_IND},
    {elementType<SetEdgeFlag>, PELEM_EDGE_FLAG},
    {elementType<SetEdgetype>, PELEM_EDGETYPE},
    {elementType<SetEdgewidthScaleFactor>, PELEM_EDGEWIDTH},
    {elementType<SetTextColourIndex>, PELEM_TEXT_COLR_IND},
    {elementType<SetCharacterHeight>, PELEM_CHAR_HT},
    {elementType<SetCharacterUpVector>, PELEM_CHAR_UP_VEC},
    {elementType<SetTextPath>, PELEM_TEXT_PATH},
    {elementType<AddNamesToSet>, PELEM_ADD_NAMES_SET},
    {elementType<RemoveNamesFromSet>, PELEM_REMOVE_NAMES_SET},
    {elementType<SetPickIdentifier>, PELEM_PICK_ID},
    {elementType<SetViewIndex>, PELEM_VIEW_IND},
    {elementType<SetTextFont>, PELEM_TEXT_FONT},
    {elementType<SetTextPrecision>, PELEM_TEXT_PREC},
    {elementType<SetCharacterExpansionFactor>, PELEM_CHAR_EXPAN},
    {elementType<SetCharacterSpacing>, PELEM_CHAR_SPACE},
    {elementType<SetTextAlignment>, PELEM_TEXT_ALIGN},
    {elementType<AnnotationText3>, PELEM_ANNO_TEXT_REL3},
    {elementType<AnnotationText>, PELEM_ANNO_TEXT_REL},
    {elementType<SetAnnotationTextCharacterHeight>, PELEM_ANNO_CHAR_HT},
    {elementType<SetAnnotationTextCharacterUpVector>, PELEM_ANNO_CHAR_UP_VEC},
    {elementType<SetAnnotationTextPath>, PELEM_ANNO_PATH},
    {elementType<SetAnnotationTextAlignment>, PELEM_ANNO_ALIGN},
    {elementType<SetAnnotationStyle>, PELEM_ANNO_STYLE},
    {elementType<SetInteriorStyleIndex>, PELEM_INT_STYLE_IND},
    {elementType<SetPatternSize>, PELEM_PAT_SIZE},
    {elementType<SetPatternReferencePoint>, PELEM_PAT_REF_POINT},
    {elementType<SetPatternReferencePointAndVectors>, PELEM_PAT_REF_POINT_VECS},
    {elementType<CellArray3>, PELEM_CELL_ARRAY3},
    {elementType<CellArray>, PELEM_CELL_ARRAY},
    {elementType<SetModellingClippingVolume3>, PELEM_MODEL_CLIP_VOL3},
    {elementType<SetModellingClippingVolume>, PELEM_MODEL_CLIP_VOL},
    {elementType<SetModellingClippingIndicator>, PELEM_MODEL_CLIP_IND},
    {elementType<RestoreModellingClippingVolume>, PELEM_RESTORE_MODEL_CLIP_VOL},
    {elementType<SetPolylineIndex>, PELEM_LINE_IND},
    {elementType<SetPolymarkerIndex>, PELEM_MARKER_IND},
    {elementType<SetTextIndex>, PELEM_TEXT_IND},
    {elementType<SetInteriorIndex>, PELEM_INT_IND},
    {elementType<SetEdgeIndex>, PELEM_EDGE_IND},
    {elementType<SetIndividualAsf>, PELEM_INDIV_ASF},
    {elementType<GeneralizedDrawingPrimitive3>, PELEM_GDP3},
    {elementType<GeneralizedDrawingPrimitive>, PELEM_GDP},
    {elementType<GeneralizedStructureElement>, PELEM_GSE},
    {elementType<SetHlhsrIdentifier>, PELEM_HLHSR_ID},
};
static_assert(std::size(typePairs) == static_cast<std::size_t>(elementTypeCount),
              "every element type has its binding value");
static_assert(
    [] {
      for (int t = 0; t < elementTypeCount; ++t) {
        int found = 0;
        for (const TypePair& p : typePairs) found += static_cast<int>(p.cpp) == t;
        if (found != 1) return false;
      }
      return true;
    }(),
    "each element type has exactly one binding value");

Pelem_type toC(ElementType type) {
  for (const TypePair& p : typePairs)
    if (p.cpp == type) return p.c;
  return PELEM_NIL;
}
/// The C++ type of a binding value; nullopt for types the library never creates.
std::optional<ElementType> toCpp(int type) {
  for (const TypePair& p : typePairs)
    if (static_cast<int>(p.c) == type) return p.cpp;
  return std::nullopt;
}

// ---- Element content into a store

char* copyText(Store& store, const std::string& text) {
  char* out = store.array<char>(text.size() + 1);
  std::memcpy(out, text.c_str(), text.size() + 1);
  return out;
}
Ppoint_list3 copyPoints(Store& store, const std::vector<Point3>& points) {
  Ppoint_list3 list{static_cast<Pint>(points.size()), store.array<Ppoint3>(points.size())};
  for (std::size_t i = 0; i < points.size(); ++i) list.points[i] = toC(points[i]);
  return list;
}
Ppoint_list copyPoints(Store& store, const std::vector<Point2>& points) {
  Ppoint_list list{static_cast<Pint>(points.size()), store.array<Ppoint>(points.size())};
  for (std::size_t i = 0; i < points.size(); ++i) list.points[i] = toC(points[i]);
  return list;
}
Pint_list copyInts(Store& store, const std::vector<int>& ints) {
  Pint_list list{static_cast<Pint>(ints.size()), store.array<Pint>(ints.size())};
  std::copy(ints.begin(), ints.end(), list.ints);
  return list;
}
Ppat_rep copyColourArray(Store& store, const ColourIndexArray& a) {
  Ppat_rep rep{{a.dx, a.dy}, store.array<Pint>(a.colours.size())};
  std::copy(a.colours.begin(), a.colours.end(), rep.colr_array);
  return rep;
}
Ptext_align toC(const TextAlignment& a) {
  return {static_cast<Phor_text_align>(a.horizontal), static_cast<Pvert_text_align>(a.vertical)};
}

/// A GDP's data record in C: the registered GDP's member when the record has its length, else
/// the reals as unsupp.
Pgdp_data3 copyGdpData(Store& store, int identifier, const std::vector<double>& v) {
  Pgdp_data3 d;
  std::memset(&d, 0, sizeof d);
  const RegisteredGdp* g = registeredGdp(identifier);
  const auto f = [&](std::size_t i) { return static_cast<Pfloat>(v[i]); };
  const auto i = [&](std::size_t k) { return static_cast<Pint>(v[k]); };
  if (g && v.size() == g->data) {
    switch (identifier) {
      case PGDP_CIRCLE:
        d.circle.radius = f(0);
        return d;
      case PGDP_CIRC_ARC:
        d.circ_arc = {f(0), f(1), f(2)};
        return d;
      case PGDP_CIRC_ARC_CLOSE:
        d.circ_arc_close = {f(0), f(1), f(2), i(3)};
        return d;
      case PGDP_ELLIPSE:
        return d;
      case PGDP_ELL_ARC:
        d.ell_arc = {f(0), f(1)};
        return d;
      case PGDP_ELL_ARC_CLOSE:
        d.ell_arc_close = {f(0), f(1), i(2)};
        return d;
      default:
        break;
    }
  }
  d.unsupp = {static_cast<Pint>(v.size()), store.array<Pfloat>(v.size())};
  for (std::size_t k = 0; k < v.size(); ++k) d.unsupp.floats[k] = f(k);
  return d;
}

/// Lays `element` out in `store` (which is reset first); returns the record.
Pelem_data* writeContent(Store& store, const Element& element) {
  store.reset();
  auto* data = static_cast<Pelem_data*>(store.allocate(sizeof(Pelem_data)));
  std::memset(data, 0, sizeof(Pelem_data));
  Pelem_data& d = *data;
  auto f = [](double v) { return static_cast<Pfloat>(v); };
  std::visit(
      [&](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, SetLocalTransformation3>) {
          d.local_tran3.compose_type = static_cast<Pcompose_type>(e.compose);
          fromMatrix4(e.matrix, d.local_tran3.matrix);
        } else if constexpr (std::is_same_v<T, SetLocalTransformation>) {
          d.local_tran.compose_type = static_cast<Pcompose_type>(e.compose);
          fromMatrix3(e.matrix, d.local_tran.matrix);
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation3>) {
          fromMatrix4(e.matrix, d.global_tran3);
        } else if constexpr (std::is_same_v<T, SetGlobalTransformation>) {
          fromMatrix3(e.matrix, d.global_tran);
        } else if constexpr (std::is_same_v<T, ExecuteStructure>) {
          d.int_data = toInt(e.structure);
        } else if constexpr (std::is_same_v<T, Label>) {
          d.int_data = e.label;
        } else if constexpr (std::is_same_v<T, ApplicationData>) {
          d.appl_data.size = e.data.size();
          void* bytes = store.allocate(e.data.size());
          if (!e.data.empty()) std::memcpy(bytes, e.data.data(), e.data.size());
          d.appl_data.data = bytes;
        } else if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polymarker3> ||
                             std::is_same_v<T, FillArea3>) {
          d.point_list3 = copyPoints(store, e.points);
        } else if constexpr (std::is_same_v<T, Polyline> || std::is_same_v<T, Polymarker> ||
                             std::is_same_v<T, FillArea>) {
          d.point_list = copyPoints(store, e.points);
        } else if constexpr (std::is_same_v<T, FillAreaSet3>) {
          d.point_list_list3.num_point_lists = static_cast<Pint>(e.sets.size());
          d.point_list_list3.point_lists = store.array<Ppoint_list3>(e.sets.size());
          for (std::size_t i = 0; i < e.sets.size(); ++i)
            d.point_list_list3.point_lists[i] = copyPoints(store, e.sets[i]);
        } else if constexpr (std::is_same_v<T, FillAreaSet>) {
          d.point_list_list.num_point_lists = static_cast<Pint>(e.sets.size());
          d.point_list_list.point_lists = store.array<Ppoint_list>(e.sets.size());
          for (std::size_t i = 0; i < e.sets.size(); ++i)
            d.point_list_list.point_lists[i] = copyPoints(store, e.sets[i]);
        } else if constexpr (std::is_same_v<T, Text3>) {
          d.text3.pos = toC(e.position);
          d.text3.dir[0] = toCVector(e.directions[0]);
          d.text3.dir[1] = toCVector(e.directions[1]);
          d.text3.char_string = copyText(store, e.text);
        } else if constexpr (std::is_same_v<T, Text>) {
          d.text.pos = toC(e.position);
          d.text.char_string = copyText(store, e.text);
        } else if constexpr (std::is_same_v<T, AnnotationText3>) {
          d.anno_text_rel3.ref_point = toC(e.referencePoint);
          d.anno_text_rel3.offset = toCVector(e.offset);
          d.anno_text_rel3.char_string = copyText(store, e.text);
        } else if constexpr (std::is_same_v<T, AnnotationText>) {
          d.anno_text_rel.ref_point = toC(e.referencePoint);
          d.anno_text_rel.offset = toCVector(e.offset);
          d.anno_text_rel.char_string = copyText(store, e.text);
        } else if constexpr (std::is_same_v<T, CellArray3>) {
          d.cell_array3.paral = {toC(e.p), toC(e.q), toC(e.r)};
          d.cell_array3.colr_array = copyColourArray(store, e.colours);
        } else if constexpr (std::is_same_v<T, CellArray>) {
          d.cell_array.rect = {toC(e.p), toC(e.q)};
          d.cell_array.colr_array = copyColourArray(store, e.colours);
        } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive3>) {
          d.gdp3.id = e.identifier;
          d.gdp3.point_list = copyPoints(store, e.points);
          d.gdp3.data = copyGdpData(store, e.identifier, e.data);
        } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive>) {
          d.gdp.id = e.identifier;
          d.gdp.point_list = copyPoints(store, e.points);
          d.gdp.data = copyGdpData(store, e.identifier, e.data);
        } else if constexpr (std::is_same_v<T, GeneralizedStructureElement>) {
          d.gse.id = e.identifier;
          d.gse.data.unsupp.size = e.data.size();
          void* bytes = store.allocate(e.data.size());
          if (!e.data.empty()) std::memcpy(bytes, e.data.data(), e.data.size());
          d.gse.data.unsupp.data = bytes;
        } else if constexpr (std::is_same_v<T, SetPolylineColourIndex> || std::is_same_v<T, SetPolymarkerColourIndex> ||
                             std::is_same_v<T, SetInteriorColourIndex> || std::is_same_v<T, SetEdgeColourIndex> ||
                             std::is_same_v<T, SetTextColourIndex> || std::is_same_v<T, SetInteriorStyleIndex> ||
                             std::is_same_v<T, SetPolylineIndex> || std::is_same_v<T, SetPolymarkerIndex> ||
                             std::is_same_v<T, SetTextIndex> || std::is_same_v<T, SetInteriorIndex> ||
                             std::is_same_v<T, SetEdgeIndex>) {
          d.int_data = e.index;
        } else if constexpr (std::is_same_v<T, SetIndividualAsf>) {
          d.asf.id = static_cast<Paspect>(e.aspect);
          d.asf.source = static_cast<Pasf>(e.flag);
        } else if constexpr (std::is_same_v<T, SetLinetype>) {
          d.int_data = e.linetype;
        } else if constexpr (std::is_same_v<T, SetMarkerType>) {
          d.int_data = e.markerType;
        } else if constexpr (std::is_same_v<T, SetEdgetype>) {
          d.int_data = e.edgetype;
        } else if constexpr (std::is_same_v<T, SetLinewidthScaleFactor> ||
                             std::is_same_v<T, SetMarkerSizeScaleFactor> ||
                             std::is_same_v<T, SetEdgewidthScaleFactor> ||
                             std::is_same_v<T, SetCharacterExpansionFactor>) {
          d.float_data = f(e.factor);
        } else if constexpr (std::is_same_v<T, SetCharacterHeight> ||
                             std::is_same_v<T, SetAnnotationTextCharacterHeight>) {
          d.float_data = f(e.height);
        } else if constexpr (std::is_same_v<T, SetCharacterSpacing>) {
          d.float_data = f(e.spacing);
        } else if constexpr (std::is_same_v<T, SetInteriorStyle>) {
          d.int_style = static_cast<Pint_style>(e.style);
        } else if constexpr (std::is_same_v<T, SetEdgeFlag>) {
          d.edge_flag = static_cast<Pedge_flag>(e.flag);
        } else if constexpr (std::is_same_v<T, SetCharacterUpVector> ||
                             std::is_same_v<T, SetAnnotationTextCharacterUpVector>) {
          d.char_up_vec = toCVector(e.up);
        } else if constexpr (std::is_same_v<T, SetTextPath> || std::is_same_v<T, SetAnnotationTextPath>) {
          d.text_path = static_cast<Ptext_path>(e.path);
        } else if constexpr (std::is_same_v<T, AddNamesToSet> || std::is_same_v<T, RemoveNamesFromSet>) {
          d.names = copyInts(store, e.names);
        } else if constexpr (std::is_same_v<T, SetPickIdentifier>) {
          d.int_data = e.pickIdentifier;
        } else if constexpr (std::is_same_v<T, SetViewIndex>) {
          d.int_data = e.viewIndex;
        } else if constexpr (std::is_same_v<T, SetHlhsrIdentifier>) {
          d.int_data = e.identifier;
        } else if constexpr (std::is_same_v<T, SetTextFont>) {
          d.int_data = e.font;
        } else if constexpr (std::is_same_v<T, SetTextPrecision>) {
          d.text_prec = static_cast<Ptext_prec>(e.precision);
        } else if constexpr (std::is_same_v<T, SetTextAlignment> || std::is_same_v<T, SetAnnotationTextAlignment>) {
          d.text_align = toC(e.alignment);
        } else if constexpr (std::is_same_v<T, SetAnnotationStyle>) {
          d.int_data = e.style;
        } else if constexpr (std::is_same_v<T, SetPatternSize>) {
          d.pat_size = {f(e.size.x), f(e.size.y)};
        } else if constexpr (std::is_same_v<T, SetPatternReferencePoint>) {
          d.pat_ref_point = toC(e.point);
        } else if constexpr (std::is_same_v<T, SetPatternReferencePointAndVectors>) {
          d.pat_ref_point_vecs.ref_point = toC(e.point);
          d.pat_ref_point_vecs.ref_vec[0] = toCVector(e.vectors[0]);
          d.pat_ref_point_vecs.ref_vec[1] = toCVector(e.vectors[1]);
        } else if constexpr (std::is_same_v<T, SetModellingClippingVolume3>) {
          d.model_clip3.op = static_cast<Pint>(e.op);
          d.model_clip3.half_spaces = {static_cast<Pint>(e.halfSpaces.size()),
                                       store.array<Phalf_space3>(e.halfSpaces.size())};
          for (std::size_t i = 0; i < e.halfSpaces.size(); ++i)
            d.model_clip3.half_spaces.half_spaces[i] = {toC(e.halfSpaces[i].point), toCVector(e.halfSpaces[i].normal)};
        } else if constexpr (std::is_same_v<T, SetModellingClippingVolume>) {
          d.model_clip.op = static_cast<Pint>(e.op);
          d.model_clip.half_spaces = {static_cast<Pint>(e.halfSpaces.size()),
                                      store.array<Phalf_space>(e.halfSpaces.size())};
          for (std::size_t i = 0; i < e.halfSpaces.size(); ++i)
            d.model_clip.half_spaces.half_spaces[i] = {toC(e.halfSpaces[i].point), toCVector(e.halfSpaces[i].normal)};
        } else if constexpr (std::is_same_v<T, SetModellingClippingIndicator>) {
          d.clip_ind = static_cast<Pclip_ind>(e.indicator);
        } else if constexpr (std::is_same_v<T, RestoreModellingClippingVolume>) {
          // no content
        } else {
          static_assert(sizeof(T) == 0, "every element type has its content");
        }
      },
      element);
  return data;
}

/// The bytes writeContent needs for `element`.
std::size_t contentSize(const Element& element) {
  Store scratch;
  writeContent(scratch, element);
  return scratch.bytes;
}

}  // namespace

Store* liveStore(Pstore store) {
  const auto it = state().stores.find(reinterpret_cast<std::uintptr_t>(store));
  return it != state().stores.end() ? it->second.get() : nullptr;
}

Pfilter* copyFilter(Store& store, const Filter& filter) {
  auto* out = store.array<Pfilter>(1);
  out->incl_set = copyInts(store, filter.inclusion.names());
  out->excl_set = copyInts(store, filter.exclusion.names());
  return out;
}

namespace {

/// Copies paths into `store` as a Pelem_ref_list_list.
Pelem_ref_list_list* writePaths(Store& store, const std::vector<Path>& paths) {
  store.reset();
  auto* out = store.array<Pelem_ref_list_list>(1);
  out->num_elem_ref_lists = static_cast<Pint>(paths.size());
  out->elem_ref_lists = store.array<Pelem_ref_list>(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    Pelem_ref_list& list = out->elem_ref_lists[i];
    list.num_elem_refs = static_cast<Pint>(paths[i].size());
    list.elem_refs = store.array<Pelem_ref>(paths[i].size());
    for (std::size_t j = 0; j < paths[i].size(); ++j)
      list.elem_refs[j] = {toInt(paths[i][j].structure), paths[i][j].element};
  }
  return out;
}

/// copyRange into the application's Pint_list, whose num_ints then says how many were copied.
template <class T, class Convert>
ErrorCode copyIntList(const std::vector<T>& all, Pint capacity, Pint start, Pint_list* list, Pint* total,
                      Convert convert) {
  Pint* out = list ? list->ints : nullptr;
  const ErrorCode e = copyRange(all, capacity, start, out, total, convert);
  if (list) {
    const long long left = static_cast<long long>(all.size()) - start;
    list->num_ints = e == ErrorCode::None && out && capacity > 0 && left > 0
                         ? static_cast<Pint>(std::min<long long>(capacity, left))
                         : 0;
  }
  return e;
}
ErrorCode copyIntList(const std::vector<int>& all, Pint capacity, Pint start, Pint_list* list, Pint* total) {
  return copyIntList(all, capacity, start, list, total, [](int i) { return i; });
}
ErrorCode copyIntList(const std::vector<StructureId>& all, Pint capacity, Pint start, Pint_list* list, Pint* total) {
  return copyIntList(all, capacity, start, list, total, [](StructureId id) { return toInt(id); });
}

const char* functionName(Pint fn) {
  switch (fn) {
    case Pfn_open_phigs:
      return "OPEN PHIGS";
    case Pfn_close_phigs:
      return "CLOSE PHIGS";
    case Pfn_open_ws:
      return "OPEN WORKSTATION";
    case Pfn_close_ws:
      return "CLOSE WORKSTATION";
    case Pfn_redraw_all_structs:
      return "REDRAW ALL STRUCTURES";
    case Pfn_upd_ws:
      return "UPDATE WORKSTATION";
    case Pfn_set_disp_upd_st:
      return "SET DISPLAY UPDATE STATE";
    case Pfn_message:
      return "MESSAGE";
    case Pfn_polyline3:
      return "POLYLINE 3";
    case Pfn_polyline:
      return "POLYLINE";
    case Pfn_polymarker3:
      return "POLYMARKER 3";
    case Pfn_polymarker:
      return "POLYMARKER";
    case Pfn_text3:
      return "TEXT 3";
    case Pfn_text:
      return "TEXT";
    case Pfn_anno_text_rel3:
      return "ANNOTATION TEXT RELATIVE 3";
    case Pfn_anno_text_rel:
      return "ANNOTATION TEXT RELATIVE";
    case Pfn_fill_area3:
      return "FILL AREA 3";
    case Pfn_fill_area:
      return "FILL AREA";
    case Pfn_fill_area_set3:
      return "FILL AREA SET 3";
    case Pfn_fill_area_set:
      return "FILL AREA SET";
    case Pfn_set_linetype:
      return "SET LINETYPE";
    case Pfn_set_linewidth:
      return "SET LINEWIDTH SCALE FACTOR";
    case Pfn_set_line_colr_ind:
      return "SET POLYLINE COLOUR INDEX";
    case Pfn_set_marker_type:
      return "SET MARKER TYPE";
    case Pfn_set_marker_size:
      return "SET MARKER SIZE SCALE FACTOR";
    case Pfn_set_marker_colr_ind:
      return "SET POLYMARKER COLOUR INDEX";
    case Pfn_set_text_font:
      return "SET TEXT FONT";
    case Pfn_set_text_prec:
      return "SET TEXT PRECISION";
    case Pfn_set_char_expan:
      return "SET CHARACTER EXPANSION FACTOR";
    case Pfn_set_char_space:
      return "SET CHARACTER SPACING";
    case Pfn_set_text_colr_ind:
      return "SET TEXT COLOUR INDEX";
    case Pfn_set_char_ht:
      return "SET CHARACTER HEIGHT";
    case Pfn_set_char_up_vec:
      return "SET CHARACTER UP VECTOR";
    case Pfn_set_text_path:
      return "SET TEXT PATH";
    case Pfn_set_text_align:
      return "SET TEXT ALIGNMENT";
    case Pfn_set_anno_char_ht:
      return "SET ANNOTATION TEXT CHARACTER HEIGHT";
    case Pfn_set_anno_char_up_vec:
      return "SET ANNOTATION TEXT CHARACTER UP VECTOR";
    case Pfn_set_anno_path:
      return "SET ANNOTATION TEXT PATH";
    case Pfn_set_anno_align:
      return "SET ANNOTATION TEXT ALIGNMENT";
    case Pfn_set_anno_style:
      return "SET ANNOTATION STYLE";
    case Pfn_set_int_style:
      return "SET INTERIOR STYLE";
    case Pfn_set_int_style_ind:
      return "SET INTERIOR STYLE INDEX";
    case Pfn_set_int_colr_ind:
      return "SET INTERIOR COLOUR INDEX";
    case Pfn_set_edge_flag:
      return "SET EDGE FLAG";
    case Pfn_set_edgetype:
      return "SET EDGETYPE";
    case Pfn_set_edgewidth:
      return "SET EDGEWIDTH SCALE FACTOR";
    case Pfn_set_edge_colr_ind:
      return "SET EDGE COLOUR INDEX";
    case Pfn_set_pat_size:
      return "SET PATTERN SIZE";
    case Pfn_set_pat_ref_point_vecs:
      return "SET PATTERN REFERENCE POINT AND VECTORS";
    case Pfn_set_pat_ref_point:
      return "SET PATTERN REFERENCE POINT";
    case Pfn_add_names_set:
      return "ADD NAMES TO SET";
    case Pfn_remove_names_set:
      return "REMOVE NAMES FROM SET";
    case Pfn_set_pat_rep:
      return "SET PATTERN REPRESENTATION";
    case Pfn_set_colr_rep:
      return "SET COLOUR REPRESENTATION";
    case Pfn_set_colr_model:
      return "SET COLOUR MODEL";
    case Pfn_set_highl_filter:
      return "SET HIGHLIGHTING FILTER";
    case Pfn_set_invis_filter:
      return "SET INVISIBILITY FILTER";
    case Pfn_set_local_tran3:
      return "SET LOCAL TRANSFORMATION 3";
    case Pfn_set_local_tran:
      return "SET LOCAL TRANSFORMATION";
    case Pfn_set_global_tran3:
      return "SET GLOBAL TRANSFORMATION 3";
    case Pfn_set_global_tran:
      return "SET GLOBAL TRANSFORMATION";
    case Pfn_set_view_ind:
      return "SET VIEW INDEX";
    case Pfn_set_model_clip_vol3:
      return "SET MODELLING CLIPPING VOLUME 3";
    case Pfn_set_model_clip_vol:
      return "SET MODELLING CLIPPING VOLUME";
    case Pfn_set_model_clip_ind:
      return "SET MODELLING CLIPPING INDICATOR";
    case Pfn_restore_model_clip_vol:
      return "RESTORE MODELLING CLIPPING VOLUME";
    case Pfn_set_view_rep3:
      return "SET VIEW REPRESENTATION 3";
    case Pfn_set_view_rep:
      return "SET VIEW REPRESENTATION";
    case Pfn_set_ws_win3:
      return "SET WORKSTATION WINDOW 3";
    case Pfn_set_ws_vp3:
      return "SET WORKSTATION VIEWPORT 3";
    case Pfn_set_ws_win:
      return "SET WORKSTATION WINDOW";
    case Pfn_set_ws_vp:
      return "SET WORKSTATION VIEWPORT";
    case Pfn_open_struct:
      return "OPEN STRUCTURE";
    case Pfn_close_struct:
      return "CLOSE STRUCTURE";
    case Pfn_exec_struct:
      return "EXECUTE STRUCTURE";
    case Pfn_label:
      return "LABEL";
    case Pfn_appl_data:
      return "APPLICATION DATA";
    case Pfn_gse:
      return "GENERALIZED STRUCTURE ELEMENT";
    case Pfn_gdp3:
      return "GENERALIZED DRAWING PRIMITIVE 3";
    case Pfn_gdp:
      return "GENERALIZED DRAWING PRIMITIVE";
    case Pfn_set_edit_mode:
      return "SET EDIT MODE";
    case Pfn_copy_all_elems_struct:
      return "COPY ALL ELEMENTS FROM STRUCTURE";
    case Pfn_set_elem_ptr:
      return "SET ELEMENT POINTER";
    case Pfn_offset_elem_ptr:
      return "OFFSET ELEMENT POINTER";
    case Pfn_set_elem_ptr_label:
      return "SET ELEMENT POINTER AT LABEL";
    case Pfn_del_elem:
      return "DELETE ELEMENT";
    case Pfn_del_elem_range:
      return "DELETE ELEMENT RANGE";
    case Pfn_del_elems_labels:
      return "DELETE ELEMENTS BETWEEN LABELS";
    case Pfn_empty_struct:
      return "EMPTY STRUCTURE";
    case Pfn_del_struct:
      return "DELETE STRUCTURE";
    case Pfn_del_struct_net:
      return "DELETE STRUCTURE NETWORK";
    case Pfn_del_all_structs:
      return "DELETE ALL STRUCTURES";
    case Pfn_change_struct_id:
      return "CHANGE STRUCTURE IDENTIFIER";
    case Pfn_change_struct_refs:
      return "CHANGE STRUCTURE REFERENCES";
    case Pfn_change_struct_id_refs:
      return "CHANGE STRUCTURE IDENTIFIER AND REFERENCES";
    case Pfn_post_struct:
      return "POST STRUCTURE";
    case Pfn_unpost_struct:
      return "UNPOST STRUCTURE";
    case Pfn_unpost_all_structs:
      return "UNPOST ALL STRUCTURES";
    case Pfn_set_pick_id:
      return "SET PICK IDENTIFIER";
    case Pfn_open_ar_file:
      return "OPEN ARCHIVE FILE";
    case Pfn_close_ar_file:
      return "CLOSE ARCHIVE FILE";
    case Pfn_ar_structs:
      return "ARCHIVE STRUCTURES";
    case Pfn_ar_struct_nets:
      return "ARCHIVE STRUCTURE NETWORKS";
    case Pfn_ar_all_structs:
      return "ARCHIVE ALL STRUCTURES";
    case Pfn_set_conf_res:
      return "SET CONFLICT RESOLUTION";
    case Pfn_ret_struct_ids:
      return "RETRIEVE STRUCTURE IDENTIFIERS";
    case Pfn_ret_structs:
      return "RETRIEVE STRUCTURES";
    case Pfn_ret_struct_nets:
      return "RETRIEVE STRUCTURE NETWORKS";
    case Pfn_ret_all_structs:
      return "RETRIEVE ALL STRUCTURES";
    case Pfn_ret_paths_ances:
      return "RETRIEVE PATHS TO ANCESTORS";
    case Pfn_ret_paths_descs:
      return "RETRIEVE PATHS TO DESCENDANTS";
    case Pfn_del_structs_ar:
      return "DELETE STRUCTURES FROM ARCHIVE";
    case Pfn_del_struct_nets_ar:
      return "DELETE STRUCTURE NETWORKS FROM ARCHIVE";
    case Pfn_del_all_structs_ar:
      return "DELETE ALL STRUCTURES FROM ARCHIVE";
    case Pfn_set_pick_filter:
      return "SET PICK FILTER";
    case Pfn_set_err_hand_mode:
      return "SET ERROR HANDLING MODE";
    default:
      return "UNKNOWN FUNCTION";
  }
}

std::string errorMessage(Pint error) {
  switch (error) {
    case PHIGS_ERR_BAD_LIST:
      return "Ignoring function, a list has a negative count or no array";
    case PHIGS_ERR_INTERNAL:
      return "Ignoring function, the library failed unexpectedly";
    case 2203:
      return "Error while allocating a Store";
    default: {
      const std::string_view text = errorText(static_cast<ErrorCode>(error));
      return text.empty() ? std::string("Unknown error") : std::string(text);
    }
  }
}

}  // namespace

Phigs* session() noexcept { return state().phigs.get(); }

const char* workstationTypeName(int wsType) noexcept {
  switch (wsType) {
#ifdef PHIGS_C_WITH_VTK
    case PHIGS_WS_TYPE_WINDOW:
      return vtk::windowType;
    case PHIGS_WS_TYPE_OFFSCREEN:
      return vtk::offscreenType;
#endif
    case PHIGS_WS_TYPE_TRACE:
      return traceTypeName;
    default:
      return "";
  }
}

Pview_rep3 toCView(const ViewRepresentation3& view) {
  Pview_rep3 out{};
  fromMatrix4(view.orientation, out.ori_matrix);
  fromMatrix4(view.mapping, out.map_matrix);
  out.clip_limit = toC(view.clipLimits);
  out.xy_clip = view.xyClip ? PIND_CLIP : PIND_NO_CLIP;
  out.back_clip = view.backClip ? PIND_CLIP : PIND_NO_CLIP;
  out.front_clip = view.frontClip ? PIND_CLIP : PIND_NO_CLIP;
  return out;
}

Ppat_rep* copyPattern(Store& store, const PatternRepresentation& pattern) {
  store.reset();
  auto* rep = store.array<Ppat_rep>(1);
  rep->dims = {pattern.dx, pattern.dy};
  rep->colr_array = store.array<Pint>(pattern.colours.size());
  std::copy(pattern.colours.begin(), pattern.colours.end(), rep->colr_array);
  return rep;
}

std::vector<Pint> workstationTypeValues() {
  std::vector<Pint> values;
  for (Pint type : {PHIGS_WS_TYPE_WINDOW, PHIGS_WS_TYPE_OFFSCREEN, PHIGS_WS_TYPE_TRACE})
    if (*workstationTypeName(type)) values.push_back(type);
  return values;
}

ErrorCode copyIntegerList(const std::vector<int>& all, Pint capacity, Pint start, Pint_list* list, Pint* total) {
  return copyIntList(all, capacity, start, list, total);
}

Pline_bundle toCBundle(const PolylineBundle& b) {
  return {b.linetype, static_cast<Pfloat>(b.linewidthScaleFactor), b.colourIndex};
}
Pmarker_bundle toCBundle(const PolymarkerBundle& b) {
  return {b.markerType, static_cast<Pfloat>(b.markerSizeScaleFactor), b.colourIndex};
}
Ptext_bundle toCBundle(const TextBundle& b) {
  return {b.font, static_cast<Ptext_prec>(b.precision), static_cast<Pfloat>(b.characterExpansionFactor),
          static_cast<Pfloat>(b.characterSpacing), b.colourIndex};
}
Pint_bundle toCBundle(const InteriorBundle& b) {
  return {static_cast<Pint_style>(b.style), b.styleIndex, b.colourIndex};
}
Pedge_bundle toCBundle(const EdgeBundle& b) {
  return {static_cast<Pedge_flag>(b.flag), b.edgetype, static_cast<Pfloat>(b.edgewidthScaleFactor), b.colourIndex};
}

void runFunction(int function, const std::function<void(Phigs&)>& body) { edit(function, body); }

void runInquiry(int* errorInd, const std::function<ErrorCode(Phigs&)>& body) {
  // inquire() checks that PHIGS is open before the body runs.
  inquire(errorInd, [&](const Phigs&) { return body(*state().phigs); });
}

void reportError(ErrorCode code) { report(code); }

void throwBadList() { throw BadList{}; }

}  // namespace phigs::c

using namespace phigs;
using namespace phigs::c;

namespace {
StructureId sid(Pint id) { return StructureId{id}; }
WorkstationId wid(Pint id) { return WorkstationId{id}; }
}  // namespace

extern "C" {

// ---- Control and errors

void popen_phigs(const char* error_file, size_t /*memory*/) {
  State& s = state();
  if (s.phigs) {
    raise(static_cast<int>(ErrorCode::RequiresPhigsClosed), Pfn_open_phigs);
    return;
  }
  try {
    auto ph = std::make_unique<Phigs>();
    ph->setErrorHandler([](ErrorCode code, std::string_view) { report(code); });
    ph->registerWorkstationType(traceTypeName, [](WorkstationId id, const std::string& connection) {
      return std::make_unique<TraceFileWorkstation>(id, connection);
    });
#ifdef PHIGS_C_WITH_VTK
    vtk::Options options;
    options.supersampling = vtk::defaultSupersampling;  // the pixels `phigs render` draws
    vtk::registerWorkstationTypes(*ph, options);
#endif
    s.hasErrorFile = error_file != nullptr;
    s.errorFile = error_file ? error_file : "";
    s.errorMode = PERR_ON;
    s.phigs = std::move(ph);
  } catch (const std::bad_alloc&) {
    raise(static_cast<int>(ErrorCode::StorageOverflow), Pfn_open_phigs);
  } catch (...) {
    raise(PHIGS_ERR_INTERNAL, Pfn_open_phigs);
  }
}

void pclose_phigs(void) {
  State& s = state();
  if (!s.phigs) {
    raise(static_cast<int>(ErrorCode::RequiresPhigsOpen), Pfn_close_phigs);
    return;
  }
  if (s.phigs->inquireOpenStructure() || !s.phigs->inquireOpenWorkstations().empty() || !s.archives.empty()) {
    raise(static_cast<int>(ErrorCode::RequiresAllClosed), Pfn_close_phigs);
    return;
  }
  try {
    s.phigs.reset();
  } catch (...) {
    s.phigs.release();  // a destructor that threw: the session is gone either way
  }
  s.stores.clear();
  s.pending.clear();
  s.connections.clear();
}

void pemergency_close_phigs(void) {
  State& s = state();
  if (!s.phigs) return;
  try {
    s.phigs->setErrorHandler({});
    s.phigs->setSilencedErrorHandler({});
    if (s.phigs->inquireOpenStructure()) s.phigs->closeStructure();
    s.archives.clear();
    for (WorkstationId ws : s.phigs->inquireOpenWorkstations()) s.phigs->closeWorkstation(ws);
  } catch (...) {
    // an emergency close reports nothing and goes on
  }
  try {
    s.phigs.reset();
  } catch (...) {
    s.phigs.release();
  }
  s.stores.clear();
  s.pending.clear();
  s.connections.clear();
}

void perr_log(Pint error_num, Pint funct_num, const char* error_file) {
  const std::string line = errorLogLine(error_num, functionName(funct_num), errorMessage(error_num));
  FILE* out = error_file ? std::fopen(error_file, "a") : nullptr;
  std::fputs(line.c_str(), out ? out : stderr);
  if (out) std::fclose(out);
}

void perr_hand(Pint error_num, Pint funct_num, const char* error_file) { perr_log(error_num, funct_num, error_file); }

void pset_err_hand(Perr_hand_func new_err_hand, Perr_hand_func* old_err_hand) {
  State& s = state();
  if (old_err_hand) *old_err_hand = s.handler;
  s.handler = new_err_hand ? new_err_hand : perr_hand;
}

void pset_err_hand_mode(Perr_mode mode) {
  call(Pfn_set_err_hand_mode, [&](Phigs& ph) {
    if (mode != PERR_OFF && mode != PERR_ON) return report(ErrorCode::EnumerationOutOfRange);
    state().errorMode = mode;
    ph.setErrorHandlingMode(mode == PERR_ON ? ErrorHandlingMode::On : ErrorHandlingMode::Off);
  });
}

void pinq_err_hand_mode(Pint* error_ind, Perr_mode* mode) {
  inquire(error_ind, [&](const Phigs&) {
    if (mode) *mode = state().errorMode;
    return ErrorCode::None;
  });
}

void pinq_sys_st(Psys_st* sys_st) {
  if (sys_st) *sys_st = state().phigs ? PSYS_ST_PHOP : PSYS_ST_PHCL;
}

void pinq_ws_st(Pws_st* ws_st) {
  if (ws_st) *ws_st = state().phigs && !state().phigs->inquireOpenWorkstations().empty() ? PWS_ST_WSOP : PWS_ST_WSCL;
}

void pinq_struct_st(Pstruct_st* struct_st) {
  if (struct_st)
    *struct_st = state().phigs && state().phigs->inquireOpenStructure() ? PSTRUCT_ST_STOP : PSTRUCT_ST_STCL;
}

// ---- Workstations

void popen_ws(Pint ws_id, const void* conn_id, Pint ws_type) {
  call(Pfn_open_ws, [&](Phigs& ph) {
    const char* type = workstationTypeName(ws_type);
    // The window's connection identifier is not read: an X11 program passes an X connection
    // (a display name, a Pconnid_x_drawable) that means nothing here. The others are paths.
    const bool window = ws_type == PHIGS_WS_TYPE_WINDOW;
    const std::string connection = conn_id && !window ? static_cast<const char*>(conn_id) : "";
    // An unknown type number reaches OPEN WORKSTATION as a name it does not know: error 52.
    if (ph.openWorkstation(wid(ws_id), *type ? type : "unknown type " + std::to_string(ws_type), connection) ==
        ErrorCode::None)
      state().connections[ws_id] = {ws_type, connection, window ? conn_id : nullptr};
  });
}

void pclose_ws(Pint ws_id) {
  call(Pfn_close_ws, [&](Phigs& ph) {
    if (ph.closeWorkstation(wid(ws_id)) == ErrorCode::None) state().connections.erase(ws_id);
  });
}

void predraw_all_structs(Pint ws_id, Pctrl_flag control_flag) {
  call(Pfn_redraw_all_structs, [&](Phigs& ph) {
    if (control_flag != PFLAG_COND && control_flag != PFLAG_ALWAYS) return report(ErrorCode::EnumerationOutOfRange);
    ph.redrawAllStructures(wid(ws_id));
  });
}

void pupd_ws(Pint ws_id, Pregen_flag regen_flag) {
  call(Pfn_upd_ws, [&](Phigs& ph) {
    if (regen_flag != PFLAG_POSTPONE && regen_flag != PFLAG_PERFORM) return report(ErrorCode::EnumerationOutOfRange);
    // POSTPONE still checks the workstation; there is nothing deferred to postpone.
    if (regen_flag == PFLAG_POSTPONE) {
      report(ph.workstationStateError(wid(ws_id)));
      return;
    }
    ph.updateWorkstation(wid(ws_id));
  });
}

void pset_disp_upd_st(Pint ws_id, Pdefer_mode def_mode, Pmod_mode mod_mode) {
  call(Pfn_set_disp_upd_st, [&](Phigs& ph) {
    ph.setDisplayUpdateState(wid(ws_id), static_cast<DeferralMode>(def_mode), static_cast<ModificationMode>(mod_mode));
  });
}

void pmessage(Pint ws_id, const char* msg) {
  call(Pfn_message, [&](Phigs& ph) { ph.message(wid(ws_id), msg ? msg : ""); });
}

void ppost_struct(Pint ws_id, Pint struct_id, Pfloat priority) {
  call(Pfn_post_struct, [&](Phigs& ph) { ph.postStructure(wid(ws_id), sid(struct_id), priority); });
}

void punpost_struct(Pint ws_id, Pint struct_id) {
  call(Pfn_unpost_struct, [&](Phigs& ph) { ph.unpostStructure(wid(ws_id), sid(struct_id)); });
}

void punpost_all_structs(Pint ws_id) {
  call(Pfn_unpost_all_structs, [&](Phigs& ph) { ph.unpostAllStructures(wid(ws_id)); });
}

void pset_colr_rep(Pint ws_id, Pint colr_ind, const Pcolr_rep* colr_rep) {
  edit(Pfn_set_colr_rep, [&](Phigs& ph) {
    if (!colr_rep) throw BadList{};
    ph.setColourRepresentation(wid(ws_id), colr_ind,
                               Colour{colr_rep->rgb.red, colr_rep->rgb.green, colr_rep->rgb.blue});
  });
}

void pset_colr_model(Pint ws_id, Pint colr_model) {
  call(Pfn_set_colr_model, [&](Phigs& ph) { ph.setColourModel(wid(ws_id), static_cast<ColourModel>(colr_model)); });
}

void pset_hlhsr_mode(Pint ws_id, Pint hlhsr_mode) {
  call(Pfn_set_hlhsr_mode, [&](Phigs& ph) { ph.setHlhsrMode(wid(ws_id), hlhsr_mode); });
}

void pset_pat_rep(Pint ws_id, Pint pat_ind, const Ppat_rep* pat_rep) {
  edit(Pfn_set_pat_rep, [&](Phigs& ph) {
    if (!pat_rep) throw BadList{};
    PatternRepresentation pattern;
    pattern.dx = pat_rep->dims.size_x;
    pattern.dy = pat_rep->dims.size_y;
    pattern.colours.clear();
    if (pattern.dx > 0 && pattern.dy > 0) {
      const long long n = static_cast<long long>(pattern.dx) * pattern.dy;
      checkList(n > 0x7fffffff ? -1 : static_cast<int>(n), pat_rep->colr_array);
      pattern.colours.assign(pat_rep->colr_array, pat_rep->colr_array + n);
    }
    ph.setPatternRepresentation(wid(ws_id), pat_ind, pattern);
  });
}

void pset_view_rep3(Pint ws_id, Pint view_ind, const Pview_rep3* view_rep) {
  edit(Pfn_set_view_rep3, [&](Phigs& ph) {
    if (!view_rep) throw BadList{};
    ViewRepresentation3 view;
    view.orientation = toMatrix4(view_rep->ori_matrix);
    view.mapping = toMatrix4(view_rep->map_matrix);
    view.clipLimits = toLimit(view_rep->clip_limit);
    view.xyClip = view_rep->xy_clip == PIND_CLIP;
    view.backClip = view_rep->back_clip == PIND_CLIP;
    view.frontClip = view_rep->front_clip == PIND_CLIP;
    ph.setViewRepresentation3(wid(ws_id), view_ind, view);
  });
}

void pset_ws_win3(Pint ws_id, const Plimit3* window) {
  edit(Pfn_set_ws_win3, [&](Phigs& ph) {
    if (!window) throw BadList{};
    ph.setWorkstationWindow3(wid(ws_id), toLimit(*window));
  });
}

void pset_ws_vp3(Pint ws_id, const Plimit3* viewport) {
  edit(Pfn_set_ws_vp3, [&](Phigs& ph) {
    if (!viewport) throw BadList{};
    ph.setWorkstationViewport3(wid(ws_id), toLimit(*viewport));
  });
}

void pset_view_rep(Pint ws_id, Pint view_ind, const Pview_rep* view_rep) {
  edit(Pfn_set_view_rep, [&](Phigs& ph) {
    if (!view_rep) throw BadList{};
    ViewRepresentation view;
    view.orientation = toMatrix3(view_rep->ori_matrix);
    view.mapping = toMatrix3(view_rep->map_matrix);
    view.clipLimits = toLimit(view_rep->clip_limit);
    view.xyClip = view_rep->xy_clip == PIND_CLIP;
    ph.setViewRepresentation(wid(ws_id), view_ind, view);
  });
}

void pset_ws_win(Pint ws_id, const Plimit* window) {
  edit(Pfn_set_ws_win, [&](Phigs& ph) {
    if (!window) throw BadList{};
    ph.setWorkstationWindow(wid(ws_id), toLimit(*window));
  });
}

void pset_ws_vp(Pint ws_id, const Plimit* viewport) {
  edit(Pfn_set_ws_vp, [&](Phigs& ph) {
    if (!viewport) throw BadList{};
    ph.setWorkstationViewport(wid(ws_id), toLimit(*viewport));
  });
}

void pset_invis_filter(Pint ws_id, const Pfilter* filter) {
  edit(Pfn_set_invis_filter, [&](Phigs& ph) { ph.setInvisibilityFilter(wid(ws_id), toFilter(filter)); });
}

void pset_highl_filter(Pint ws_id, const Pfilter* filter) {
  edit(Pfn_set_highl_filter, [&](Phigs& ph) { ph.setHighlightingFilter(wid(ws_id), toFilter(filter)); });
}

void pset_pick_filter(Pint ws_id, Pint /*pick_num*/, const Pfilter* filter) {
  edit(Pfn_set_pick_filter, [&](Phigs& ph) { ph.setPickFilter(wid(ws_id), toFilter(filter)); });
}

// ---- Structures

void popen_struct(Pint struct_id) {
  call(Pfn_open_struct, [&](Phigs& ph) { ph.openStructure(sid(struct_id)); });
}
void pclose_struct(void) {
  call(Pfn_close_struct, [&](Phigs& ph) { ph.closeStructure(); });
}
void pset_edit_mode(Pedit_mode edit_mode) {
  call(Pfn_set_edit_mode, [&](Phigs& ph) { ph.setEditMode(static_cast<EditMode>(edit_mode)); });
}
void pset_elem_ptr(Pint v) {
  call(Pfn_set_elem_ptr, [&](Phigs& ph) { ph.setElementPointer(v); });
}
void poffset_elem_ptr(Pint v) {
  call(Pfn_offset_elem_ptr, [&](Phigs& ph) { ph.offsetElementPointer(v); });
}
void pset_elem_ptr_label(Pint v) {
  call(Pfn_set_elem_ptr_label, [&](Phigs& ph) { ph.setElementPointerAtLabel(v); });
}
void pdel_elem(void) {
  call(Pfn_del_elem, [&](Phigs& ph) { ph.deleteElement(); });
}
void pdel_elem_range(Pint a, Pint b) {
  call(Pfn_del_elem_range, [&](Phigs& ph) { ph.deleteElementRange(a, b); });
}
void pdel_elems_labels(Pint a, Pint b) {
  call(Pfn_del_elems_labels, [&](Phigs& ph) { ph.deleteElementsBetweenLabels(a, b); });
}
void pempty_struct(Pint id) {
  call(Pfn_empty_struct, [&](Phigs& ph) { ph.emptyStructure(sid(id)); });
}
void pdel_struct(Pint id) {
  call(Pfn_del_struct, [&](Phigs& ph) { ph.deleteStructure(sid(id)); });
}
void pdel_struct_net(Pint id, Pref_flag ref_flag) {
  call(Pfn_del_struct_net,
       [&](Phigs& ph) { ph.deleteStructureNetwork(sid(id), static_cast<ReferenceFlag>(ref_flag)); });
}
void pdel_all_structs(void) {
  call(Pfn_del_all_structs, [&](Phigs& ph) { ph.deleteAllStructures(); });
}
void pcopy_all_elems_struct(Pint id) {
  call(Pfn_copy_all_elems_struct, [&](Phigs& ph) { ph.copyAllElementsFromStructure(sid(id)); });
}
void pchange_struct_id(Pint a, Pint b) {
  call(Pfn_change_struct_id, [&](Phigs& ph) { ph.changeStructureIdentifier(sid(a), sid(b)); });
}
void pchange_struct_refs(Pint a, Pint b) {
  call(Pfn_change_struct_refs, [&](Phigs& ph) { ph.changeStructureReferences(sid(a), sid(b)); });
}
void pchange_struct_id_refs(Pint a, Pint b) {
  call(Pfn_change_struct_id_refs, [&](Phigs& ph) { ph.changeStructureIdentifierAndReferences(sid(a), sid(b)); });
}

// ---- Elements

void pset_local_tran3(Pmatrix3 m, Pcompose_type type) {
  element(Pfn_set_local_tran3, [&](Phigs& ph) {
    if (!m) throw BadList{};
    ph.setLocalTransformation3(toMatrix4(m), static_cast<ComposeType>(type));
  });
}
void pset_local_tran(Pmatrix m, Pcompose_type type) {
  element(Pfn_set_local_tran, [&](Phigs& ph) {
    if (!m) throw BadList{};
    ph.setLocalTransformation(toMatrix3(m), static_cast<ComposeType>(type));
  });
}
void pset_global_tran3(Pmatrix3 m) {
  element(Pfn_set_global_tran3, [&](Phigs& ph) {
    if (!m) throw BadList{};
    ph.setGlobalTransformation3(toMatrix4(m));
  });
}
void pset_global_tran(Pmatrix m) {
  element(Pfn_set_global_tran, [&](Phigs& ph) {
    if (!m) throw BadList{};
    ph.setGlobalTransformation(toMatrix3(m));
  });
}
void pexec_struct(Pint id) {
  call(Pfn_exec_struct, [&](Phigs& ph) { ph.executeStructure(sid(id)); });
}
void plabel(Pint label) {
  call(Pfn_label, [&](Phigs& ph) { ph.label(label); });
}
void pappl_data(const Pdata* data) {
  element(Pfn_appl_data, [&](Phigs& ph) {
    if (!data || (data->size > 0 && !data->data)) throw BadList{};
    const char* bytes = static_cast<const char*>(data->data);
    ph.applicationData(data->size ? std::string(bytes, data->size) : std::string());
  });
}

void pgse(Pint id, const Pgse_data* gse_data) {
  element(Pfn_gse, [&](Phigs& ph) {
    if (!gse_data || (gse_data->unsupp.size > 0 && !gse_data->unsupp.data)) throw BadList{};
    const char* bytes = static_cast<const char*>(gse_data->unsupp.data);
    ph.generalizedStructureElement(id,
                                   gse_data->unsupp.size ? std::string(bytes, gse_data->unsupp.size) : std::string());
  });
}

void ppolyline3(const Ppoint_list3* l) {
  element(Pfn_polyline3, [&](Phigs& ph) { ph.polyline3(toPoints(l)); });
}
void ppolyline(const Ppoint_list* l) {
  element(Pfn_polyline, [&](Phigs& ph) { ph.polyline(toPoints(l)); });
}
void ppolymarker3(const Ppoint_list3* l) {
  element(Pfn_polymarker3, [&](Phigs& ph) { ph.polymarker3(toPoints(l)); });
}
void ppolymarker(const Ppoint_list* l) {
  element(Pfn_polymarker, [&](Phigs& ph) { ph.polymarker(toPoints(l)); });
}
void pfill_area3(const Ppoint_list3* l) {
  element(Pfn_fill_area3, [&](Phigs& ph) { ph.fillArea3(toPoints(l)); });
}
void pfill_area(const Ppoint_list* l) {
  element(Pfn_fill_area, [&](Phigs& ph) { ph.fillArea(toPoints(l)); });
}
void pfill_area_set3(const Ppoint_list_list3* l) {
  element(Pfn_fill_area_set3, [&](Phigs& ph) { ph.fillAreaSet3(toSets<Ppoint_list_list3, Point3>(l)); });
}
void pfill_area_set(const Ppoint_list_list* l) {
  element(Pfn_fill_area_set, [&](Phigs& ph) { ph.fillAreaSet(toSets<Ppoint_list_list, Point2>(l)); });
}
}  // extern "C": the helper below returns a C++ type

namespace {
/// A Ppat_rep as a colour index array: a negative dimension passes through (the library
/// reports 117), else dx · dy indices are read.
ColourIndexArray toColourArray(const Ppat_rep* rep) {
  if (!rep) throw BadList{};
  ColourIndexArray a{rep->dims.size_x, rep->dims.size_y, {}};
  if (a.dx > 0 && a.dy > 0) {
    const long long n = static_cast<long long>(a.dx) * a.dy;
    checkList(n > 0x7fffffff ? -1 : static_cast<int>(n), rep->colr_array);
    a.colours.assign(rep->colr_array, rep->colr_array + n);
  }
  return a;
}
/// A GDP data record from C (see copyGdpData); NULL only for an ellipse, which takes none.
std::vector<double> toGdpData(Pint identifier, const Pgdp_data3* d) {
  if (identifier == PGDP_ELLIPSE) return {};
  if (!d) throw BadList{};
  switch (identifier) {
    case PGDP_CIRCLE:
      return {d->circle.radius};
    case PGDP_CIRC_ARC:
      return {d->circ_arc.radius, d->circ_arc.start_ang, d->circ_arc.end_ang};
    case PGDP_CIRC_ARC_CLOSE:
      return {d->circ_arc_close.radius, d->circ_arc_close.start_ang, d->circ_arc_close.end_ang,
              static_cast<double>(d->circ_arc_close.close)};
    case PGDP_ELL_ARC:
      return {d->ell_arc.start_ang, d->ell_arc.end_ang};
    case PGDP_ELL_ARC_CLOSE:
      return {d->ell_arc_close.start_ang, d->ell_arc_close.end_ang, static_cast<double>(d->ell_arc_close.close)};
    default:
      checkList(d->unsupp.num_floats, d->unsupp.floats);
      return {d->unsupp.floats, d->unsupp.floats + d->unsupp.num_floats};
  }
}
}  // namespace

extern "C" {

void pgdp3(const Ppoint_list3* point_list, Pint gdp3_id, const Pgdp_data3* gdp_data) {
  element(Pfn_gdp3, [&](Phigs& ph) {
    ph.generalizedDrawingPrimitive3(toPoints(point_list), gdp3_id, toGdpData(gdp3_id, gdp_data));
  });
}
void pgdp(const Ppoint_list* point_list, Pint gdp_id, const Pgdp_data* gdp_data) {
  element(Pfn_gdp, [&](Phigs& ph) {
    ph.generalizedDrawingPrimitive(toPoints(point_list), gdp_id, toGdpData(gdp_id, gdp_data));
  });
}
void pcell_array3(const Pparal* paral, const Ppat_rep* colr_array) {
  element(Pfn_cell_array3, [&](Phigs& ph) {
    if (!paral) throw BadList{};
    ph.cellArray3(toPoint(paral->p), toPoint(paral->q), toPoint(paral->r), toColourArray(colr_array));
  });
}
void pcell_array(const Prect* rect, const Ppat_rep* colr_array) {
  element(Pfn_cell_array, [&](Phigs& ph) {
    if (!rect) throw BadList{};
    ph.cellArray(toPoint(rect->p), toPoint(rect->q), toColourArray(colr_array));
  });
}
void ptext3(const Ppoint3* pos, const Pvec3 dir[2], const char* s) {
  element(Pfn_text3, [&](Phigs& ph) {
    if (!pos || !dir) throw BadList{};
    ph.text3(toPoint(*pos), {toVector(dir[0]), toVector(dir[1])}, toText(s));
  });
}
void ptext(const Ppoint* pos, const char* s) {
  element(Pfn_text, [&](Phigs& ph) {
    if (!pos) throw BadList{};
    ph.text(toPoint(*pos), toText(s));
  });
}
void panno_text_rel3(const Ppoint3* ref, const Pvec3* offset, const char* s) {
  element(Pfn_anno_text_rel3, [&](Phigs& ph) {
    if (!ref || !offset) throw BadList{};
    ph.annotationTextRelative3(toPoint(*ref), toVector(*offset), toText(s));
  });
}
void panno_text_rel(const Ppoint* ref, const Pvec* offset, const char* s) {
  element(Pfn_anno_text_rel, [&](Phigs& ph) {
    if (!ref || !offset) throw BadList{};
    ph.annotationTextRelative(toPoint(*ref), toVector(*offset), toText(s));
  });
}

void pset_line_colr_ind(Pint v) {
  call(Pfn_set_line_colr_ind, [&](Phigs& ph) { ph.setPolylineColourIndex(v); });
}
void pset_linetype(Pint v) {
  call(Pfn_set_linetype, [&](Phigs& ph) { ph.setLinetype(v); });
}
void pset_linewidth(Pfloat v) {
  call(Pfn_set_linewidth, [&](Phigs& ph) { ph.setLinewidthScaleFactor(v); });
}
void pset_marker_colr_ind(Pint v) {
  call(Pfn_set_marker_colr_ind, [&](Phigs& ph) { ph.setPolymarkerColourIndex(v); });
}
void pset_marker_type(Pint v) {
  call(Pfn_set_marker_type, [&](Phigs& ph) { ph.setMarkerType(v); });
}
void pset_marker_size(Pfloat v) {
  call(Pfn_set_marker_size, [&](Phigs& ph) { ph.setMarkerSizeScaleFactor(v); });
}
void pset_int_colr_ind(Pint v) {
  call(Pfn_set_int_colr_ind, [&](Phigs& ph) { ph.setInteriorColourIndex(v); });
}
void pset_int_style(Pint_style v) {
  call(Pfn_set_int_style, [&](Phigs& ph) { ph.setInteriorStyle(static_cast<InteriorStyle>(v)); });
}
void pset_int_style_ind(Pint v) {
  call(Pfn_set_int_style_ind, [&](Phigs& ph) { ph.setInteriorStyleIndex(v); });
}
void pset_pat_size(const Pfloat_size* size) {
  element(Pfn_set_pat_size, [&](Phigs& ph) {
    if (!size) throw BadList{};
    ph.setPatternSize({size->size_x, size->size_y});
  });
}
void pset_pat_ref_point(const Ppoint* p) {
  element(Pfn_set_pat_ref_point, [&](Phigs& ph) {
    if (!p) throw BadList{};
    ph.setPatternReferencePoint(toPoint(*p));
  });
}
void pset_pat_ref_point_vecs(const Ppoint3* p, const Pvec3 v[2]) {
  element(Pfn_set_pat_ref_point_vecs, [&](Phigs& ph) {
    if (!p || !v) throw BadList{};
    ph.setPatternReferencePointAndVectors(toPoint(*p), {toVector(v[0]), toVector(v[1])});
  });
}
void pset_edge_colr_ind(Pint v) {
  call(Pfn_set_edge_colr_ind, [&](Phigs& ph) { ph.setEdgeColourIndex(v); });
}
void pset_edge_flag(Pedge_flag v) {
  call(Pfn_set_edge_flag, [&](Phigs& ph) { ph.setEdgeFlag(static_cast<EdgeFlag>(v)); });
}
void pset_edgetype(Pint v) {
  call(Pfn_set_edgetype, [&](Phigs& ph) { ph.setEdgetype(v); });
}
void pset_edgewidth(Pfloat v) {
  call(Pfn_set_edgewidth, [&](Phigs& ph) { ph.setEdgewidthScaleFactor(v); });
}
void pset_text_colr_ind(Pint v) {
  call(Pfn_set_text_colr_ind, [&](Phigs& ph) { ph.setTextColourIndex(v); });
}
void pset_char_ht(Pfloat v) {
  call(Pfn_set_char_ht, [&](Phigs& ph) { ph.setCharacterHeight(v); });
}
void pset_char_up_vec(const Pvec* v) {
  element(Pfn_set_char_up_vec, [&](Phigs& ph) {
    if (!v) throw BadList{};
    ph.setCharacterUpVector(toVector(*v));
  });
}
void pset_text_path(Ptext_path v) {
  call(Pfn_set_text_path, [&](Phigs& ph) { ph.setTextPath(static_cast<TextPath>(v)); });
}
void pset_text_font(Pint v) {
  call(Pfn_set_text_font, [&](Phigs& ph) { ph.setTextFont(v); });
}
void pset_text_prec(Ptext_prec v) {
  call(Pfn_set_text_prec, [&](Phigs& ph) { ph.setTextPrecision(static_cast<TextPrecision>(v)); });
}
void pset_char_expan(Pfloat v) {
  call(Pfn_set_char_expan, [&](Phigs& ph) { ph.setCharacterExpansionFactor(v); });
}
void pset_char_space(Pfloat v) {
  call(Pfn_set_char_space, [&](Phigs& ph) { ph.setCharacterSpacing(v); });
}
void pset_text_align(const Ptext_align* a) {
  element(Pfn_set_text_align, [&](Phigs& ph) {
    if (!a) throw BadList{};
    ph.setTextAlignment({static_cast<HorizontalAlignment>(a->hor), static_cast<VerticalAlignment>(a->vert)});
  });
}
void pset_anno_char_ht(Pfloat v) {
  call(Pfn_set_anno_char_ht, [&](Phigs& ph) { ph.setAnnotationTextCharacterHeight(v); });
}
void pset_anno_char_up_vec(const Pvec* v) {
  element(Pfn_set_anno_char_up_vec, [&](Phigs& ph) {
    if (!v) throw BadList{};
    ph.setAnnotationTextCharacterUpVector(toVector(*v));
  });
}
void pset_anno_path(Ptext_path v) {
  call(Pfn_set_anno_path, [&](Phigs& ph) { ph.setAnnotationTextPath(static_cast<TextPath>(v)); });
}
void pset_anno_align(const Ptext_align* a) {
  element(Pfn_set_anno_align, [&](Phigs& ph) {
    if (!a) throw BadList{};
    ph.setAnnotationTextAlignment({static_cast<HorizontalAlignment>(a->hor), static_cast<VerticalAlignment>(a->vert)});
  });
}
void pset_anno_style(Pint v) {
  call(Pfn_set_anno_style, [&](Phigs& ph) { ph.setAnnotationStyle(v); });
}
void padd_names_set(const Pint_list* set) {
  element(Pfn_add_names_set, [&](Phigs& ph) { ph.addNamesToSet(toInts(set)); });
}
void premove_names_set(const Pint_list* set) {
  element(Pfn_remove_names_set, [&](Phigs& ph) { ph.removeNamesFromSet(toInts(set)); });
}
void pset_pick_id(Pint v) {
  call(Pfn_set_pick_id, [&](Phigs& ph) { ph.setPickIdentifier(v); });
}
void pset_view_ind(Pint v) {
  call(Pfn_set_view_ind, [&](Phigs& ph) { ph.setViewIndex(v); });
}
void pset_hlhsr_id(Pint v) {
  call(Pfn_set_hlhsr_id, [&](Phigs& ph) { ph.setHlhsrIdentifier(v); });
}
void pset_model_clip_vol3(Pint op, const Phalf_space_list3* list) {
  element(Pfn_set_model_clip_vol3, [&](Phigs& ph) {
    ph.setModellingClippingVolume3(static_cast<ModellingClippingOperator>(op), toHalfSpaces<HalfSpace3>(list));
  });
}
void pset_model_clip_vol(Pint op, const Phalf_space_list* list) {
  element(Pfn_set_model_clip_vol, [&](Phigs& ph) {
    ph.setModellingClippingVolume(static_cast<ModellingClippingOperator>(op), toHalfSpaces<HalfSpace>(list));
  });
}
void pset_model_clip_ind(Pclip_ind v) {
  call(Pfn_set_model_clip_ind, [&](Phigs& ph) { ph.setModellingClippingIndicator(static_cast<ClippingIndicator>(v)); });
}
void prestore_model_clip_vol(void) {
  call(Pfn_restore_model_clip_vol, [&](Phigs& ph) { ph.restoreModellingClippingVolume(); });
}
void pset_line_ind(Pint v) {
  call(Pfn_set_line_ind, [&](Phigs& ph) { ph.setPolylineIndex(v); });
}
void pset_marker_ind(Pint v) {
  call(Pfn_set_marker_ind, [&](Phigs& ph) { ph.setPolymarkerIndex(v); });
}
void pset_text_ind(Pint v) {
  call(Pfn_set_text_ind, [&](Phigs& ph) { ph.setTextIndex(v); });
}
void pset_int_ind(Pint v) {
  call(Pfn_set_int_ind, [&](Phigs& ph) { ph.setInteriorIndex(v); });
}
void pset_edge_ind(Pint v) {
  call(Pfn_set_edge_ind, [&](Phigs& ph) { ph.setEdgeIndex(v); });
}
void pset_indiv_asf(Paspect id, Pasf source) {
  call(Pfn_set_indiv_asf,
       [&](Phigs& ph) { ph.setIndividualAsf(static_cast<Aspect>(id), static_cast<AspectSourceFlag>(source)); });
}

// ---- Utilities

void ptranslate3(const Pvec3* v, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(v, out);
    fromMatrix4(translate3(toVector(*v)), out);
    return ErrorCode::None;
  });
}
void ptranslate(const Pvec* v, Pint* error_ind, Pmatrix out) {
  utility(error_ind, [&] {
    need(v, out);
    fromMatrix3(translate(toVector(*v)), out);
    return ErrorCode::None;
  });
}
void pscale3(const Pvec3* v, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(v, out);
    fromMatrix4(scale3(toVector(*v)), out);
    return ErrorCode::None;
  });
}
void pscale(const Pvec* v, Pint* error_ind, Pmatrix out) {
  utility(error_ind, [&] {
    need(v, out);
    fromMatrix3(scale(toVector(*v)), out);
    return ErrorCode::None;
  });
}
void protate_x(Pfloat a, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(out);
    fromMatrix4(rotateX(a), out);
    return ErrorCode::None;
  });
}
void protate_y(Pfloat a, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(out);
    fromMatrix4(rotateY(a), out);
    return ErrorCode::None;
  });
}
void protate_z(Pfloat a, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(out);
    fromMatrix4(rotateZ(a), out);
    return ErrorCode::None;
  });
}
void protate(Pfloat a, Pint* error_ind, Pmatrix out) {
  utility(error_ind, [&] {
    need(out);
    fromMatrix3(rotate(a), out);
    return ErrorCode::None;
  });
}
void pcompose_matrix3(Pmatrix3 a, Pmatrix3 b, Pint* error_ind, Pmatrix3 result) {
  utility(error_ind, [&] {
    need(a, b, result);
    fromMatrix4(composeMatrix3(toMatrix4(a), toMatrix4(b)), result);
    return ErrorCode::None;
  });
}
void pcompose_matrix(Pmatrix a, Pmatrix b, Pint* error_ind, Pmatrix result) {
  utility(error_ind, [&] {
    need(a, b, result);
    fromMatrix3(composeMatrix(toMatrix3(a), toMatrix3(b)), result);
    return ErrorCode::None;
  });
}
void pbuild_tran_matrix3(const Ppoint3* pt, const Pvec3* shift, Pfloat x, Pfloat y, Pfloat z, const Pvec3* scale,
                         Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(pt, shift, scale, out);
    fromMatrix4(buildTransformationMatrix3(toPoint(*pt), toVector(*shift), x, y, z, toVector(*scale)), out);
    return ErrorCode::None;
  });
}
void pbuild_tran_matrix(const Ppoint* pt, const Pvec* shift, Pfloat angle, const Pvec* scale, Pint* error_ind,
                        Pmatrix out) {
  utility(error_ind, [&] {
    need(pt, shift, scale, out);
    fromMatrix3(buildTransformationMatrix(toPoint(*pt), toVector(*shift), angle, toVector(*scale)), out);
    return ErrorCode::None;
  });
}
void pcompose_tran_matrix3(Pmatrix3 m, const Ppoint3* pt, const Pvec3* shift, Pfloat x, Pfloat y, Pfloat z,
                           const Pvec3* scale, Pint* error_ind, Pmatrix3 result) {
  utility(error_ind, [&] {
    need(m, pt, shift, scale, result);
    fromMatrix4(composeTransformationMatrix3(toMatrix4(m), toPoint(*pt), toVector(*shift), x, y, z, toVector(*scale)),
                result);
    return ErrorCode::None;
  });
}
void pcompose_tran_matrix(Pmatrix m, const Ppoint* pt, const Pvec* shift, Pfloat angle, const Pvec* scale,
                          Pint* error_ind, Pmatrix result) {
  utility(error_ind, [&] {
    need(m, pt, shift, scale, result);
    fromMatrix3(composeTransformationMatrix(toMatrix3(m), toPoint(*pt), toVector(*shift), angle, toVector(*scale)),
                result);
    return ErrorCode::None;
  });
}
void ptran_point3(const Ppoint3* p, Pmatrix3 m, Pint* error_ind, Ppoint3* result) {
  utility(error_ind, [&] {
    need(p, m, result);
    const Result<Point3> r = transformPoint3(toPoint(*p), toMatrix4(m));
    if (r) *result = toC(r.value);
    return r.error;
  });
}
void ptran_point(const Ppoint* p, Pmatrix m, Pint* error_ind, Ppoint* result) {
  utility(error_ind, [&] {
    need(p, m, result);
    const Result<Point2> r = transformPoint(toPoint(*p), toMatrix3(m));
    if (r) *result = toC(r.value);
    return r.error;
  });
}
void peval_view_ori_matrix3(const Ppoint3* vrp, const Pvec3* vpn, const Pvec3* vup, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(vrp, vpn, vup, out);
    const Result<Matrix4> r = evaluateViewOrientationMatrix3(toPoint(*vrp), toVector(*vpn), toVector(*vup));
    if (r) fromMatrix4(r.value, out);
    return r.error;
  });
}
void peval_view_ori_matrix(const Ppoint* vrp, const Pvec* vup, Pint* error_ind, Pmatrix out) {
  utility(error_ind, [&] {
    need(vrp, vup, out);
    const Result<Matrix3> r = evaluateViewOrientationMatrix(toPoint(*vrp), toVector(*vup));
    if (r) fromMatrix3(r.value, out);
    return r.error;
  });
}
void peval_view_map_matrix(const Pview_map* map, Pint* error_ind, Pmatrix out) {
  utility(error_ind, [&] {
    need(map, out);
    const Limit2 window = toLimit(map->win);
    const Result<Matrix3> r =
        evaluateViewMappingMatrix({window.xmin, window.xmax, window.ymin, window.ymax, toLimit(map->proj_vp)});
    if (r) fromMatrix3(r.value, out);
    return r.error;
  });
}
void peval_view_map_matrix3(const Pview_map3* map, Pint* error_ind, Pmatrix3 out) {
  utility(error_ind, [&] {
    need(map, out);
    ViewMapping3 m;
    m.umin = map->win.x_min;
    m.umax = map->win.x_max;
    m.vmin = map->win.y_min;
    m.vmax = map->win.y_max;
    m.projectionViewport = toLimit(map->proj_vp);
    m.projection = map->proj_type == PTYPE_PERSPECT ? ProjectionType::Perspective : ProjectionType::Parallel;
    if (map->proj_type != PTYPE_PARAL && map->proj_type != PTYPE_PERSPECT) return ErrorCode::EnumerationOutOfRange;
    m.projectionReferencePoint = toPoint(map->proj_ref_point);
    m.viewPlaneDistance = map->view_plane;
    m.backPlaneDistance = map->back_plane;
    m.frontPlaneDistance = map->front_plane;
    const Result<Matrix4> r = evaluateViewMappingMatrix3(m);
    if (r) fromMatrix4(r.value, out);
    return r.error;
  });
}

// ---- Stores

void pcreate_store(Pint* error_ind, Pstore* store) {
  utility(error_ind, [&] {
    if (!store) return ErrorCode::StorageOverflow;
    State& st = state();
    const std::uintptr_t handle = st.nextStore;
    st.stores.emplace(handle, std::make_unique<Store>());
    ++st.nextStore;
    *store = reinterpret_cast<Pstore>(handle);
    return ErrorCode::None;
  });
}

void pdel_store(Pstore store) { state().stores.erase(reinterpret_cast<std::uintptr_t>(store)); }

// ---- Inquiries

void pinq_edit_mode(Pint* error_ind, Pedit_mode* edit_mode) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (edit_mode) *edit_mode = static_cast<Pedit_mode>(ph.inquireEditMode());
    return ErrorCode::None;
  });
}

void pinq_open_struct(Pint* error_ind, Popen_struct_status* status, Pint* struct_id) {
  inquire(error_ind, [&](const Phigs& ph) {
    const auto open = ph.inquireOpenStructure();
    if (status) *status = open ? PSTRUCT_OPEN : PSTRUCT_NONE;
    if (open && struct_id) *struct_id = toInt(*open);
    return ErrorCode::None;
  });
}

void pinq_elem_ptr(Pint* error_ind, Pint* elem_ptr_value) {
  inquire(error_ind, [&](const Phigs& ph) {
    const Inquiry<int> r = ph.inquireElementPointer();
    if (r && elem_ptr_value) *elem_ptr_value = r.value;
    return r.error;
  });
}

void pinq_struct_status(Pint struct_id, Pint* error_ind, Pstruct_status* status) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (status) *status = static_cast<Pstruct_status>(ph.inquireStructureStatus(sid(struct_id)));
    return ErrorCode::None;
  });
}

void pinq_struct_ids(Pint num_elems_appl_list, Pint start_ind, Pint* error_ind, Pint_list* struct_ids,
                     Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs& ph) {
    return copyIntList(ph.inquireStructureIdentifiers(), num_elems_appl_list, start_ind, struct_ids,
                       num_elems_impl_list);
  });
}

void pinq_model_clip_facs(Pint num_elems_appl_list, Pint start_ind, Pint* error_ind, Pint* num_planes, Pint_list* ops,
                          Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs&) {
    const ModellingClippingFacilities f = Phigs::inquireModellingClippingFacilities();
    if (num_planes) *num_planes = f.distinctPlanes;
    std::vector<int> operators;
    for (ModellingClippingOperator op : f.operators) operators.push_back(static_cast<int>(op));
    return copyIntList(operators, num_elems_appl_list, start_ind, ops, num_elems_impl_list);
  });
}

}  // extern "C"

namespace {
/// INQUIRE (CURRENT) ELEMENT TYPE AND SIZE from an element inquiry's result.
ErrorCode typeAndSize(const Inquiry<std::optional<Element>>& r, Pelem_type* type, size_t* size) {
  if (!r) return r.error;
  if (type) *type = r.value ? toC(typeOf(*r.value)) : PELEM_NIL;
  if (size) *size = r.value ? contentSize(*r.value) : 0;
  return ErrorCode::None;
}
ErrorCode content(const Inquiry<std::optional<Element>>& r, Pstore store, Pelem_data** data) {
  Store* s = liveStore(store);
  if (!s) return static_cast<ErrorCode>(2203);  // the binding's "error while allocating a Store"
  if (!r) return r.error;
  if (!r.value) {  // NIL: no content
    s->reset();
    if (data) *data = nullptr;
    return ErrorCode::None;
  }
  Pelem_data* d = writeContent(*s, *r.value);
  if (data) *data = d;
  return ErrorCode::None;
}
}  // namespace

extern "C" {

void pinq_elem_type_size(Pint struct_id, Pint elem_num, Pint* error_ind, Pelem_type* elem_type, size_t* elem_size) {
  inquire(error_ind, [&](const Phigs& ph) {
    return typeAndSize(ph.inquireElementContent(sid(struct_id), elem_num), elem_type, elem_size);
  });
}

void pinq_cur_elem_type_size(Pint* error_ind, Pelem_type* elem_type, size_t* elem_size) {
  inquire(error_ind,
          [&](const Phigs& ph) { return typeAndSize(ph.inquireCurrentElementContent(), elem_type, elem_size); });
}

void pinq_elem_content(Pint struct_id, Pint elem_num, Pstore store, Pint* error_ind, Pelem_data** elem_data) {
  inquire(error_ind, [&](const Phigs& ph) {
    return content(ph.inquireElementContent(sid(struct_id), elem_num), store, elem_data);
  });
}

void pinq_cur_elem_content(Pstore store, Pint* error_ind, Pelem_data** elem_data) {
  inquire(error_ind, [&](const Phigs& ph) { return content(ph.inquireCurrentElementContent(), store, elem_data); });
}

}  // extern "C"

namespace {
template <class Inquire>
void paths(Pstore store, Pint* error_ind, Pelem_ref_list_list** out, Inquire&& inquiry) {
  inquire(error_ind, [&](const Phigs& ph) {
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    const Inquiry<std::vector<Path>> r = inquiry(ph);
    if (!r) return r.error;
    Pelem_ref_list_list* list = writePaths(*s, r.value);
    if (out) *out = list;
    return ErrorCode::None;
  });
}
}  // namespace

extern "C" {

void pinq_paths_ances(Pint struct_id, Ppath_order order, Pint depth, Pstore store, Pint* error_ind,
                      Pelem_ref_list_list** p) {
  paths(store, error_ind, p, [&](const Phigs& ph) {
    return ph.inquirePathsToAncestors(sid(struct_id), static_cast<PathOrder>(order), depth);
  });
}

void pinq_paths_descs(Pint struct_id, Ppath_order order, Pint depth, Pstore store, Pint* error_ind,
                      Pelem_ref_list_list** p) {
  paths(store, error_ind, p, [&](const Phigs& ph) {
    return ph.inquirePathsToDescendants(sid(struct_id), static_cast<PathOrder>(order), depth);
  });
}

}  // extern "C"

namespace {
/// The two searches' common part: the arguments checked and converted, the path copied out.
ErrorCode spatialSearch(const Phigs& ph, const Point3& ref, Pfloat dist, const Pelem_ref_list* startPath,
                        Pclip_ind mclip, Pint ceiling, const Pfilter_list* norm, const Pfilter_list* inv, Pint len,
                        Pint start, Pelem_ref_list* found, Pint* total) {
  if (mclip != PIND_CLIP && mclip != PIND_NO_CLIP) return ErrorCode::EnumerationOutOfRange;
  if (!startPath || startPath->num_elem_refs < 0 || (startPath->num_elem_refs > 0 && !startPath->elem_refs))
    return static_cast<ErrorCode>(PHIGS_ERR_BAD_LIST);
  SpatialSearch s;
  s.reference = ref;
  s.distance = dist;
  s.modellingClipping = static_cast<ClippingIndicator>(mclip);
  s.ceiling = ceiling;
  for (int i = 0; i < startPath->num_elem_refs; ++i)
    s.startPath.push_back({sid(startPath->elem_refs[i].struct_id), startPath->elem_refs[i].elem_pos});
  const auto filters = [](const Pfilter_list* list, std::vector<Filter>& out) {
    if (!list) return true;
    if (list->num_filters < 0 || (list->num_filters > 0 && !list->filters)) return false;
    try {
      for (int i = 0; i < list->num_filters; ++i) out.push_back(toFilter(&list->filters[i]));
    } catch (const BadList&) {
      return false;
    }
    return true;
  };
  if (!filters(norm, s.normal) || !filters(inv, s.inverted)) return static_cast<ErrorCode>(PHIGS_ERR_BAD_LIST);
  const Inquiry<Path> r = incrementalSpatialSearch3(ph.store(), s);
  if (!r) return r.error;
  Pelem_ref* out = found ? found->elem_refs : nullptr;
  const ErrorCode e = copyRange(r.value, len, start, out, total, [](const ElementReference& x) {
    return Pelem_ref{toInt(x.structure), x.element};
  });
  if (found) {
    const long long left = static_cast<long long>(r.value.size()) - start;
    found->num_elem_refs =
        e == ErrorCode::None && out && len > 0 && left > 0 ? static_cast<Pint>(std::min<long long>(len, left)) : 0;
  }
  return e;
}
}  // namespace

extern "C" {

void pincr_spa_search3(const Ppoint3* ref, Pfloat dist, const Pelem_ref_list* start_path, Pclip_ind mclip, Pint ceiling,
                       const Pfilter_list* norm, const Pfilter_list* inv, Pint len, Pint start, Pint* error_ind,
                       Pelem_ref_list* found, Pint* total) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (!ref) return static_cast<ErrorCode>(PHIGS_ERR_BAD_LIST);
    return spatialSearch(ph, toPoint(*ref), dist, start_path, mclip, ceiling, norm, inv, len, start, found, total);
  });
}
void pincr_spa_search(const Ppoint* ref, Pfloat dist, const Pelem_ref_list* start_path, Pclip_ind mclip, Pint ceiling,
                      const Pfilter_list* norm, const Pfilter_list* inv, Pint len, Pint start, Pint* error_ind,
                      Pelem_ref_list* found, Pint* total) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (!ref) return static_cast<ErrorCode>(PHIGS_ERR_BAD_LIST);
    return spatialSearch(ph, Point3(toPoint(*ref), 0.0), dist, start_path, mclip, ceiling, norm, inv, len, start, found,
                         total);
  });
}

void pelem_search(Pint struct_id, Pint start_elem, Psearch_dir dir, const Pelem_type_list* incl,
                  const Pelem_type_list* excl, Pint* error_ind, Psearch_status* status, Pint* found_elem) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (dir != PDIR_BACKWARD && dir != PDIR_FORWARD) return ErrorCode::EnumerationOutOfRange;
    auto types = [](const Pelem_type_list* list, std::vector<ElementType>& out) {
      if (!list) return true;
      if (list->num_elem_types < 0 || (list->num_elem_types > 0 && !list->elem_types)) return false;
      for (int i = 0; i < list->num_elem_types; ++i) {
        const int t = list->elem_types[i];
        if (t < PELEM_ALL || t >= PELEM_NUM_EL_TYPES) return false;
        // Types the library never creates match nothing: they are left out of the list.
        if (const auto cpp = toCpp(t)) out.push_back(*cpp);
      }
      return true;
    };
    std::vector<ElementType> include, exclude;
    if (!types(incl, include) || !types(excl, exclude)) return ErrorCode::EnumerationOutOfRange;
    const Inquiry<SearchResult> r =
        ph.elementSearch(sid(struct_id), start_elem, static_cast<SearchDirection>(dir), include, exclude);
    if (!r) return r.error;
    if (status) *status = r.value ? PSEARCH_STATUS_SUCCESS : PSEARCH_STATUS_FAILURE;
    if (r.value && found_elem) *found_elem = *r.value;
    return ErrorCode::None;
  });
}

void pinq_posted_structs(Pint ws_id, Pint num_elems_appl_list, Pint start_ind, Pint* error_ind,
                         Pposted_struct_list* list, Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs& ph) {
    const Inquiry<std::vector<PostedStructure>> r = ph.inquirePostedStructures(wid(ws_id));
    if (!r) return r.error;
    Pposted_struct* out = list ? list->postings : nullptr;
    const ErrorCode e =
        copyRange(r.value, num_elems_appl_list, start_ind, out, num_elems_impl_list, [](const PostedStructure& p) {
          return Pposted_struct{toInt(p.structure), static_cast<Pfloat>(p.priority)};
        });
    if (list) {
      const long long left = static_cast<long long>(r.value.size()) - start_ind;
      list->num_postings = e == ErrorCode::None && out && num_elems_appl_list > 0 && left > 0
                               ? static_cast<Pint>(std::min<long long>(num_elems_appl_list, left))
                               : 0;
    }
    return e;
  });
}

}  // extern "C"

namespace {
ErrorCode intRange(const std::vector<WorkstationId>& all, Pint capacity, Pint start, Pint_list* list, Pint* total) {
  return copyIntList(all, capacity, start, list, total, [](WorkstationId id) { return toInt(id); });
}
}  // namespace

namespace {
/// INQUIRE WORKSTATION TRANSFORMATION (3 or 2D, by the limit type): requested = current.
template <class CLimit, class Convert>
void inquireWorkstationTransformation(Pint ws_id, Pint* error_ind, Pupd_st* upd_st, CLimit* req_win_lim,
                                      CLimit* cur_win_lim, CLimit* req_vp_lim, CLimit* cur_vp_lim, Convert convert) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (const ErrorCode e = ph.workstationStateError(wid(ws_id)); e != ErrorCode::None) return e;
    const Workstation* ws = ph.workstation(wid(ws_id));
    if (upd_st) *upd_st = PUPD_NOT_PEND;
    for (CLimit* out : {req_win_lim, cur_win_lim})
      if (out) *out = convert(ws->window());
    for (CLimit* out : {req_vp_lim, cur_vp_lim})
      if (out) *out = convert(ws->viewport());
    return ErrorCode::None;
  });
}

}  // namespace

extern "C" {

void pinq_wss_posted(Pint struct_id, Pint num_elems_appl_list, Pint start_ind, Pint* error_ind, Pint_list* ws,
                     Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs& ph) {
    const Inquiry<std::vector<WorkstationId>> r = ph.inquireSetOfWorkstationsToWhichPosted(sid(struct_id));
    if (!r) return r.error;
    return intRange(r.value, num_elems_appl_list, start_ind, ws, num_elems_impl_list);
  });
}

void pinq_open_wss(Pint num_elems_appl_list, Pint start_ind, Pint* error_ind, Pint_list* open_ws_ids,
                   Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs& ph) {
    return intRange(ph.inquireOpenWorkstations(), num_elems_appl_list, start_ind, open_ws_ids, num_elems_impl_list);
  });
}

void pinq_colr_rep(Pint ws_id, Pint colr_ind, Pinq_type type, Pint* error_ind, Pcolr_rep* colr_rep) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (type != PINQ_SET && type != PINQ_REALIZED) return ErrorCode::EnumerationOutOfRange;
    const Inquiry<Colour> r = ph.inquireColourRepresentation(wid(ws_id), colr_ind);
    if (!r) return r.error;
    if (type == PINQ_SET && !ph.workstation(wid(ws_id))->colourTable().contains(colr_ind))
      return ErrorCode::RepresentationNotDefined;
    if (colr_rep) {
      colr_rep->rgb.red = static_cast<Pfloat>(r.value.red);
      colr_rep->rgb.green = static_cast<Pfloat>(r.value.green);
      colr_rep->rgb.blue = static_cast<Pfloat>(r.value.blue);
    }
    return ErrorCode::None;
  });
}

void pinq_colr_model(Pint ws_id, Pint* error_ind, Pint* colr_model) {
  inquire(error_ind, [&](const Phigs& ph) {
    const Inquiry<ColourModel> r = ph.inquireColourModel(wid(ws_id));
    if (!r) return r.error;
    if (colr_model) *colr_model = static_cast<Pint>(r.value);
    return ErrorCode::None;
  });
}

void pinq_hlhsr_mode(Pint ws_id, Pint* error_ind, Pupd_st* upd_st, Pint* cur_mode, Pint* req_mode) {
  inquire(error_ind, [&](const Phigs& ph) {
    const Inquiry<HlhsrModeState> r = ph.inquireHlhsrMode(wid(ws_id));
    if (!r) return r.error;
    if (upd_st) *upd_st = r.value.pending ? PUPD_PEND : PUPD_NOT_PEND;
    if (cur_mode) *cur_mode = r.value.current;
    if (req_mode) *req_mode = r.value.requested;
    return ErrorCode::None;
  });
}

void pinq_ws_tran3(Pint ws_id, Pint* error_ind, Pupd_st* upd_st, Plimit3* req_win_lim, Plimit3* cur_win_lim,
                   Plimit3* req_vp_lim, Plimit3* cur_vp_lim) {
  inquireWorkstationTransformation(ws_id, error_ind, upd_st, req_win_lim, cur_win_lim, req_vp_lim, cur_vp_lim,
                                   [](const Limit3& l) { return toC(l); });
}

void pinq_ws_tran(Pint ws_id, Pint* error_ind, Pupd_st* upd_st, Plimit* req_win_lim, Plimit* cur_win_lim,
                  Plimit* req_vp_lim, Plimit* cur_vp_lim) {
  inquireWorkstationTransformation(ws_id, error_ind, upd_st, req_win_lim, cur_win_lim, req_vp_lim, cur_vp_lim,
                                   [](const Limit3& l) { return toC2D(l); });
}

void pinq_view_rep(Pint ws_id, Pint view_ind, Pint* error_ind, Pupd_st* upd_st, Pview_rep3* cur_view_rep,
                   Pview_rep3* req_view_rep) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (const ErrorCode e = ph.workstationStateError(wid(ws_id)); e != ErrorCode::None) return e;
    const Workstation* ws = ph.workstation(wid(ws_id));
    if (view_ind < 0) return ErrorCode::ViewIndexInvalid;
    if (view_ind != 0 && !ws->viewTable().contains(view_ind)) return ErrorCode::RepresentationNotDefined;
    const Pview_rep3 view = toCView(ws->view(view_ind));
    for (Pview_rep3* out : {cur_view_rep, req_view_rep})
      if (out) *out = view;
    if (upd_st) *upd_st = PUPD_NOT_PEND;
    return ErrorCode::None;
  });
}

void pinq_disp_upd_st(Pint ws_id, Pint* error_ind, Pdefer_mode* def_mode, Pmod_mode* mod_mode,
                      Pdisp_surf_empty* disp_surf_empty, Pvisual_st* vis_rep) {
  inquire(error_ind, [&](const Phigs& ph) {
    const Inquiry<DisplayUpdateState> r = ph.inquireDisplayUpdateState(wid(ws_id));
    if (!r) return r.error;
    if (def_mode) *def_mode = static_cast<Pdefer_mode>(r.value.deferral);
    if (mod_mode) *mod_mode = static_cast<Pmod_mode>(r.value.modification);
    if (disp_surf_empty) *disp_surf_empty = r.value.displaySurfaceEmpty ? PSURF_EMPTY : PSURF_NOT_EMPTY;
    if (vis_rep) *vis_rep = static_cast<Pvisual_st>(r.value.visualState);
    return ErrorCode::None;
  });
}

void pinq_pat_rep(Pint ws_id, Pint pat_ind, Pinq_type type, Pstore store, Pint* error_ind, Ppat_rep** pat_rep) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (type != PINQ_SET && type != PINQ_REALIZED) return ErrorCode::EnumerationOutOfRange;
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    const Inquiry<PatternRepresentation> r = ph.inquirePatternRepresentation(wid(ws_id), pat_ind);
    if (!r) return r.error;
    if (type == PINQ_SET && !ph.workstation(wid(ws_id))->patternTable().contains(pat_ind))
      return ErrorCode::RepresentationNotDefined;
    Ppat_rep* rep = copyPattern(*s, r.value);
    if (pat_rep) *pat_rep = rep;
    return ErrorCode::None;
  });
}

void pinq_ws_conn_type(Pint ws_id, Pstore store, Pint* error_ind, void** conn_id, Pint* ws_type) {
  inquire(error_ind, [&](const Phigs& ph) {
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    if (const ErrorCode e = ph.workstationStateError(wid(ws_id)); e != ErrorCode::None) return e;
    const auto it = state().connections.find(ws_id);
    const State::Connection unknown;  // opened through the C++ API
    const State::Connection& c = it != state().connections.end() ? it->second : unknown;
    s->reset();
    char* text = copyText(*s, c.path);
    if (conn_id) *conn_id = c.type == PHIGS_WS_TYPE_WINDOW ? const_cast<void*>(c.raw) : text;
    if (ws_type) *ws_type = c.type;
    return ErrorCode::None;
  });
}

}  // extern "C"

namespace {
template <class Table>
void tableIndices(Pint ws_id, Pint capacity, Pint start, Pint* error_ind, Pint_list* list, Pint* total, Table&& table) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (const ErrorCode e = ph.workstationStateError(wid(ws_id)); e != ErrorCode::None) return e;
    const Workstation* ws = ph.workstation(wid(ws_id));
    std::vector<int> indices;
    for (const auto& entry : table(*ws)) indices.push_back(entry.first);
    return copyIntList(indices, capacity, start, list, total);
  });
}
}  // namespace

extern "C" {

void pinq_list_colr_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.colourTable(); });
}

void pinq_list_pat_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.patternTable(); });
}

void pinq_list_view_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total, [](const Workstation& ws) -> const auto& { return ws.viewTable(); });
}

}  // extern "C"

namespace {
template <class Bundle, class CBundle, class Convert>
void inquireRepresentation(Pint ws_id, Pint index, Pinq_type type, Pint* error_ind, CBundle* rep,
                           Inquiry<Bundle> (Phigs::*inquiry)(WorkstationId, int, ReturnedValues) const,
                           Convert convert) {
  inquire(error_ind, [&](const Phigs& ph) {
    if (type != PINQ_SET && type != PINQ_REALIZED) return ErrorCode::EnumerationOutOfRange;
    const Inquiry<Bundle> r = (ph.*inquiry)(wid(ws_id), index, static_cast<ReturnedValues>(type));
    if (!r) return r.error;
    if (rep) *rep = convert(r.value);
    return ErrorCode::None;
  });
}
}  // namespace

extern "C" {

void pset_line_rep(Pint ws_id, Pint line_ind, const Pline_bundle* b) {
  edit(Pfn_set_line_rep, [&](Phigs& ph) {
    if (!b) throw BadList{};
    ph.setPolylineRepresentation(wid(ws_id), line_ind, PolylineBundle{b->type, b->width, b->colr_ind});
  });
}
void pset_marker_rep(Pint ws_id, Pint marker_ind, const Pmarker_bundle* b) {
  edit(Pfn_set_marker_rep, [&](Phigs& ph) {
    if (!b) throw BadList{};
    ph.setPolymarkerRepresentation(wid(ws_id), marker_ind, PolymarkerBundle{b->type, b->size, b->colr_ind});
  });
}
void pset_text_rep(Pint ws_id, Pint text_ind, const Ptext_bundle* b) {
  edit(Pfn_set_text_rep, [&](Phigs& ph) {
    if (!b) throw BadList{};
    ph.setTextRepresentation(
        wid(ws_id), text_ind,
        TextBundle{b->font, static_cast<TextPrecision>(b->prec), b->char_expan, b->char_space, b->colr_ind});
  });
}
void pset_int_rep(Pint ws_id, Pint int_ind, const Pint_bundle* b) {
  edit(Pfn_set_int_rep, [&](Phigs& ph) {
    if (!b) throw BadList{};
    ph.setInteriorRepresentation(wid(ws_id), int_ind,
                                 InteriorBundle{static_cast<InteriorStyle>(b->style), b->style_ind, b->colr_ind});
  });
}
void pset_edge_rep(Pint ws_id, Pint edge_ind, const Pedge_bundle* b) {
  edit(Pfn_set_edge_rep, [&](Phigs& ph) {
    if (!b) throw BadList{};
    ph.setEdgeRepresentation(wid(ws_id), edge_ind,
                             EdgeBundle{static_cast<EdgeFlag>(b->flag), b->type, b->width, b->colr_ind});
  });
}

void pinq_line_rep(Pint ws_id, Pint line_ind, Pinq_type type, Pint* error_ind, Pline_bundle* rep) {
  inquireRepresentation(ws_id, line_ind, type, error_ind, rep, &Phigs::inquirePolylineRepresentation,
                        [](const PolylineBundle& b) { return toCBundle(b); });
}
void pinq_marker_rep(Pint ws_id, Pint marker_ind, Pinq_type type, Pint* error_ind, Pmarker_bundle* rep) {
  inquireRepresentation(ws_id, marker_ind, type, error_ind, rep, &Phigs::inquirePolymarkerRepresentation,
                        [](const PolymarkerBundle& b) { return toCBundle(b); });
}
void pinq_text_rep(Pint ws_id, Pint text_ind, Pinq_type type, Pint* error_ind, Ptext_bundle* rep) {
  inquireRepresentation(ws_id, text_ind, type, error_ind, rep, &Phigs::inquireTextRepresentation,
                        [](const TextBundle& b) { return toCBundle(b); });
}
void pinq_int_rep(Pint ws_id, Pint int_ind, Pinq_type type, Pint* error_ind, Pint_bundle* rep) {
  inquireRepresentation(ws_id, int_ind, type, error_ind, rep, &Phigs::inquireInteriorRepresentation,
                        [](const InteriorBundle& b) { return toCBundle(b); });
}
void pinq_edge_rep(Pint ws_id, Pint edge_ind, Pinq_type type, Pint* error_ind, Pedge_bundle* rep) {
  inquireRepresentation(ws_id, edge_ind, type, error_ind, rep, &Phigs::inquireEdgeRepresentation,
                        [](const EdgeBundle& b) { return toCBundle(b); });
}

void pinq_list_line_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.bundleTables().polyline; });
}
void pinq_list_marker_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.bundleTables().polymarker; });
}
void pinq_list_text_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.bundleTables().text; });
}
void pinq_list_int_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.bundleTables().interior; });
}
void pinq_list_edge_inds(Pint ws_id, Pint n, Pint start, Pint* error_ind, Pint_list* indices, Pint* total) {
  tableIndices(
      ws_id, n, start, error_ind, indices, total,
      [](const Workstation& ws) -> const auto& { return ws.bundleTables().edge; });
}

}  // extern "C"

namespace {
/// The open archive `id`, or nullptr with `error` 7 (none open) or 404.
script::ArchiveFile* findArchive(Pint id, ErrorCode& error) {
  auto& archives = state().archives;
  const auto it = archives.find(id);
  error = archives.empty()       ? ErrorCode::RequiresArchiveOpen
          : it == archives.end() ? ErrorCode::ArchiveNotOpen
                                 : ErrorCode::None;
  return error == ErrorCode::None ? &it->second : nullptr;
}

/// The open archive `id`, or nullptr after reporting 7 (none open) or 404.
script::ArchiveFile* openArchive(Pint id) {
  ErrorCode error = ErrorCode::None;
  script::ArchiveFile* file = findArchive(id, error);
  report(error);
  return file;
}

std::vector<StructureId> toIds(const Pint_list* list) {
  std::vector<StructureId> ids;
  for (int id : toInts(list)) ids.push_back(sid(id));
  return ids;
}

/// ARCHIVE …; `list` nullptr: ALL STRUCTURES.
void archive(Pint function, Pint archiveId, const Pint_list* list, bool networks, bool all = false) {
  edit(function, [&](Phigs& ph) {
    const std::vector<StructureId> requested = all ? ph.inquireStructureIdentifiers() : toIds(list);
    script::ArchiveFile* file = openArchive(archiveId);
    if (!file) return;
    const std::vector<StructureId> ids = networks ? script::networksOf(ph.store(), requested) : requested;
    bool missing = false;
    const script::ArchiveResult r =
        script::archiveStructures(ph, *file, ids, all ? std::vector<StructureId>{} : requested, missing);
    if (missing) report(ErrorCode::IgnoringNonexistentStructures);
    report(r.error);
  });
}

/// RETRIEVE …; `all`: ALL STRUCTURES.
void retrieve(Pint function, Pint archiveId, const Pint_list* list, bool networks, bool all = false) {
  edit(function, [&](Phigs& ph) {
    const std::vector<StructureId> ids = all ? std::vector<StructureId>{} : toIds(list);
    script::ArchiveFile* file = openArchive(archiveId);
    if (!file) return;
    if (all)
      ph.retrieveAllStructures(file->structures);
    else if (networks)
      ph.retrieveStructureNetworks(file->structures, ids);
    else
      ph.retrieveStructures(file->structures, ids);
  });
}

/// DELETE STRUCTURES (or, `networks`, STRUCTURE NETWORKS, as the archive holds them) FROM
/// ARCHIVE: warning 407, once, when some of `list` are not in the archive.
void deleteFromArchive(Pint function, Pint archiveId, const Pint_list* list, bool networks) {
  edit(function, [&](Phigs&) {
    const std::vector<StructureId> ids = toIds(list);
    script::ArchiveFile* file = openArchive(archiveId);
    if (!file) return;
    ArchivedStructures updated = file->structures;
    const bool missing = std::any_of(ids.begin(), ids.end(), [&](StructureId id) { return !updated.contains(id); });
    const std::vector<StructureId> deleted =
        networks ? script::networksOf(script::archivedNetwork(file->structures)->store(), ids) : ids;
    for (StructureId id : deleted) updated.erase(id);
    if (missing) report(ErrorCode::ArchiveMissingStructures);  // warning, once
    report(script::commitArchive(*file, std::move(updated)).error);
  });
}
}  // namespace

extern "C" {

void popen_ar_file(Pint archive_id, const char* archive_file) {
  edit(Pfn_open_ar_file, [&](Phigs&) {
    const std::string path = toText(archive_file);
    auto& archives = state().archives;
    if (archives.contains(archive_id)) return report(ErrorCode::ArchiveIdentifierInUse);
    if (archives.size() >= script::maxOpenArchives) return report(ErrorCode::TooManyArchives);
    for (const auto& [other, open] : archives)
      if (files::sameFile(open.path, path)) return report(ErrorCode::ArchiveCannotOpen);
    script::ArchiveFile file;
    const script::ArchiveResult r = script::openArchiveFile(path, file);
    if (r.error != ErrorCode::None) return report(r.error);
    archives.emplace(archive_id, std::move(file));
  });
}

void pclose_ar_file(Pint archive_id) {
  call(Pfn_close_ar_file, [&](Phigs&) {
    if (openArchive(archive_id)) state().archives.erase(archive_id);
  });
}

void par_structs(Pint archive_id, const Pint_list* struct_ids) {
  archive(Pfn_ar_structs, archive_id, struct_ids, false);
}
void par_struct_nets(Pint archive_id, const Pint_list* struct_ids) {
  archive(Pfn_ar_struct_nets, archive_id, struct_ids, true);
}
void par_all_structs(Pint archive_id) { archive(Pfn_ar_all_structs, archive_id, nullptr, false, true); }

void pset_conf_res(Pconf_res archive_res, Pconf_res retrieve_res) {
  call(Pfn_set_conf_res, [&](Phigs& ph) {
    ph.setConflictResolution(static_cast<ConflictResolution>(archive_res),
                             static_cast<ConflictResolution>(retrieve_res));
  });
}

void pret_structs(Pint archive_id, const Pint_list* struct_ids) {
  retrieve(Pfn_ret_structs, archive_id, struct_ids, false);
}
void pret_struct_nets(Pint archive_id, const Pint_list* struct_ids) {
  retrieve(Pfn_ret_struct_nets, archive_id, struct_ids, true);
}
void pret_all_structs(Pint archive_id) { retrieve(Pfn_ret_all_structs, archive_id, nullptr, false, true); }

}  // extern "C"

namespace {
/// RETRIEVE PATHS TO ANCESTORS / DESCENDANTS: the paths in the archive's network, in `store`.
void retrievePaths(Pint function, Pint archiveId, Pint structId, Ppath_order order, Pint depth, Pstore store,
                   Pelem_ref_list_list** out, bool ancestors) {
  call(function, [&](Phigs&) {
    const script::ArchiveFile* file = openArchive(archiveId);
    if (!file) return;
    if (depth < 0) return report(ErrorCode::PathDepthInvalid);
    if (order != PORDER_TOP_FIRST && order != PORDER_BOTTOM_FIRST) return report(ErrorCode::EnumerationOutOfRange);
    Store* s = liveStore(store);
    if (!s) return report(static_cast<ErrorCode>(2203));
    const std::unique_ptr<Phigs> session = script::archivedNetwork(file->structures);
    const StructureStore& network = session->store();
    const StructureId id = sid(structId);
    const auto o = static_cast<PathOrder>(order);
    std::vector<Path> paths;
    if (network.exists(id))
      paths = ancestors ? network.pathsToAncestors(id, o, depth) : network.pathsToDescendants(id, o, depth);
    Pelem_ref_list_list* list = writePaths(*s, paths);
    if (out) *out = list;
  });
}
}  // namespace

extern "C" {

void pret_paths_ances(Pint archive_id, Pint struct_id, Ppath_order order, Pint depth, Pstore store,
                      Pelem_ref_list_list** paths) {
  retrievePaths(Pfn_ret_paths_ances, archive_id, struct_id, order, depth, store, paths, true);
}

void pret_paths_descs(Pint archive_id, Pint struct_id, Ppath_order order, Pint depth, Pstore store,
                      Pelem_ref_list_list** paths) {
  retrievePaths(Pfn_ret_paths_descs, archive_id, struct_id, order, depth, store, paths, false);
}

void pret_struct_ids(Pint archive_id, Pint num_elems_appl_list, Pint start_ind, Pint_list* ids,
                     Pint* num_elems_impl_list) {
  call(Pfn_ret_struct_ids, [&](Phigs&) {
    script::ArchiveFile* file = openArchive(archive_id);
    if (!file) return;
    std::vector<int> all;
    for (const auto& entry : file->structures) all.push_back(toInt(entry.first));
    report(copyIntList(all, num_elems_appl_list, start_ind, ids, num_elems_impl_list));
  });
}

void pdel_structs_ar(Pint archive_id, const Pint_list* struct_ids) {
  deleteFromArchive(Pfn_del_structs_ar, archive_id, struct_ids, false);
}

void pdel_struct_nets_ar(Pint archive_id, const Pint_list* struct_ids) {
  deleteFromArchive(Pfn_del_struct_nets_ar, archive_id, struct_ids, true);
}

void pdel_all_structs_ar(Pint archive_id) {
  call(Pfn_del_all_structs_ar, [&](Phigs&) {
    if (script::ArchiveFile* file = openArchive(archive_id)) report(script::commitArchive(*file, {}).error);
  });
}

void pinq_ar_files(Pstore store, Pint* error_ind, Par_file_list** ar_files) {
  inquire(error_ind, [&](const Phigs&) {
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    const auto& archives = state().archives;
    s->reset();
    auto* out = s->array<Par_file_list>(1);
    out->num_ar_files = static_cast<Pint>(archives.size());
    out->ar_files = s->array<Par_file>(archives.size());
    Par_file* file = out->ar_files;
    for (const auto& [id, open] : archives) {
      file->id = id;
      file->name = s->array<char>(open.path.size() + 1);
      std::memcpy(file->name, open.path.c_str(), open.path.size() + 1);
      ++file;
    }
    if (ar_files) *ar_files = out;
    return ErrorCode::None;
  });
}

void pinq_all_conf_structs(Pint archive_id, Pint num_elems_appl_list, Pint start_ind, Pint* error_ind, Pint_list* ids,
                           Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs& ph) {
    ErrorCode e = ErrorCode::None;
    const script::ArchiveFile* file = findArchive(archive_id, e);
    if (!file) return e;
    std::vector<StructureId> conflicts;
    for (const auto& entry : file->structures)
      if (ph.store().exists(entry.first)) conflicts.push_back(entry.first);
    return copyIntList(conflicts, num_elems_appl_list, start_ind, ids, num_elems_impl_list);
  });
}

void pinq_conf_structs_net(Pint archive_id, Pint struct_id, Pstruct_net_source source, Pint num_elems_appl_list,
                           Pint start_ind, Pint* error_ind, Pint_list* ids, Pint* num_elems_impl_list) {
  inquire(error_ind, [&](const Phigs& ph) {
    ErrorCode e = ErrorCode::None;
    const script::ArchiveFile* file = findArchive(archive_id, e);
    if (!file) return e;
    if (source != PNET_CSS && source != PNET_AR) return ErrorCode::EnumerationOutOfRange;
    const StructureId root = sid(struct_id);
    std::vector<StructureId> network;
    if (source == PNET_CSS) {
      if (!ph.store().exists(root)) return ErrorCode::StructureDoesNotExist;
      network = script::networksOf(ph.store(), {root});
    } else {
      if (!file->structures.contains(root)) return ErrorCode::StructureDoesNotExist;
      network = script::networksOf(script::archivedNetwork(file->structures)->store(), {root});
    }
    std::vector<StructureId> conflicts;
    for (StructureId id : network)
      if (file->structures.contains(id) && ph.store().exists(id)) conflicts.push_back(id);
    std::sort(conflicts.begin(), conflicts.end());
    return copyIntList(conflicts, num_elems_appl_list, start_ind, ids, num_elems_impl_list);
  });
}

void pinq_ar_st(Par_st* archive_state) {
  if (archive_state) *archive_state = state().archives.empty() ? PST_ARCL : PST_AROP;
}

void pinq_conf_res(Pint* error_ind, Pconf_res* archive_res, Pconf_res* retrieve_res) {
  inquire(error_ind, [&](const Phigs& ph) {
    const auto [archival, retrieval] = ph.inquireConflictResolution();
    if (archive_res) *archive_res = static_cast<Pconf_res>(archival);
    if (retrieve_res) *retrieve_res = static_cast<Pconf_res>(retrieval);
    return ErrorCode::None;
  });
}

}  // extern "C"

namespace {
void inquireFilter(Pint ws_id, Pstore store, Pint* error_ind, Pfilter** filter, bool highlighting) {
  inquire(error_ind, [&](const Phigs& ph) {
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    if (const ErrorCode e = ph.workstationStateError(wid(ws_id)); e != ErrorCode::None) return e;
    const Workstation* ws = ph.workstation(wid(ws_id));
    const Filter& f = highlighting ? ws->highlightingFilter() : ws->invisibilityFilter();
    s->reset();
    Pfilter* out = copyFilter(*s, f);
    if (filter) *filter = out;
    return ErrorCode::None;
  });
}
}  // namespace

extern "C" {

void pinq_highl_filter(Pint ws_id, Pstore store, Pint* error_ind, Pfilter** highl_filter) {
  inquireFilter(ws_id, store, error_ind, highl_filter, true);
}

void pinq_invis_filter(Pint ws_id, Pstore store, Pint* error_ind, Pfilter** invis_filter) {
  inquireFilter(ws_id, store, error_ind, invis_filter, false);
}

}  // extern "C"

// The ISO C binding's input functions (INITIALIZE, SET MODE, REQUEST, SAMPLE, AWAIT EVENT, GET,
// FLUSH DEVICE EVENTS, INQUIRE INPUT QUEUE OVERFLOW) over the C++ input model (<phigs/input.hpp>).
// Output pointers are checked before the C++ function runs: a REQUEST with nowhere to put its
// result is PHIGS_ERR_BAD_LIST and does not wait for the operator.
#include <phigs/phigs.h>

#include "session.hpp"

#include <phigs/phigs.hpp>

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

using namespace phigs;
using namespace phigs::c;

namespace {

WorkstationId wid(Pint id) { return WorkstationId{id}; }

template <class... T>
void need(const T*... pointers) {
  if (!(pointers && ...)) throwBadList();
}

Limit3 toLimit(const Plimit3* l) {
  need(l);
  return {l->x_min, l->x_max, l->y_min, l->y_max, l->z_min, l->z_max};
}
Limit3 toLimit(const Plimit* l) {
  need(l);
  return {l->x_min, l->x_max, l->y_min, l->y_max, 0, 1};
}
Point3 toPoint(const Ppoint3& p) { return {p.x, p.y, p.z}; }
Point3 toPoint(const Ppoint& p) { return {p.x, p.y, 0}; }
Ppoint3 toC3(const Point3& p) { return {static_cast<Pfloat>(p.x), static_cast<Pfloat>(p.y), static_cast<Pfloat>(p.z)}; }
Ppoint toC2(const Point3& p) { return {static_cast<Pfloat>(p.x), static_cast<Pfloat>(p.y)}; }
void put(Ppoint3* out, const Point3& p) { *out = toC3(p); }
void put(Ppoint* out, const Point3& p) { *out = toC2(p); }

template <class List>
std::vector<Point3> toPoints(const List* list) {
  need(list);
  if (list->num_points < 0 || (list->num_points > 0 && !list->points)) throwBadList();
  std::vector<Point3> out;
  for (int i = 0; i < list->num_points; ++i) out.push_back(toPoint(list->points[i]));
  return out;
}

bool validOrder(Ppath_order order) { return order == PORDER_TOP_FIRST || order == PORDER_BOTTOM_FIRST; }
bool validStatus(Pin_status s) { return s >= PIN_STATUS_NONE && s <= PIN_STATUS_NO_IN; }

PickPath toPath(const Ppick_path* path) {
  if (!path) return {};
  if (path->depth < 0 || (path->depth > 0 && !path->path_list)) throwBadList();
  PickPath out;
  for (int i = 0; i < path->depth; ++i)
    out.push_back({StructureId{path->path_list[i].struct_id}, path->path_list[i].pick_id, path->path_list[i].elem_pos});
  return out;
}

/// The path cut to `depth` elements into the application's path_list.
void putPath(const PickPath& path, Pint depth, Ppick_path* out) {
  const int n = std::min<int>(std::max(depth, 0), static_cast<int>(path.size()));
  for (int i = 0; i < n; ++i) {
    const PickPathItem& item = path[static_cast<std::size_t>(i)];
    out->path_list[i] = {toInt(item.structure), item.pickIdentifier, item.element};
  }
  out->depth = n;
}

/// The stroke into the application's points (room for the device's buffer size).
template <class List>
void putStroke(const StrokeMeasure& m, Pint* view, List* out) {
  *view = m.view;
  out->num_points = static_cast<Pint>(m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) put(&out->points[i], m.points[i]);
}

void putString(const std::string& text, char* out) { std::memcpy(out, text.c_str(), text.size() + 1); }

/// The data record's buffer size, for the strokes and strings.
template <class Record>
int bufferSize(const Record* record) {
  need(record);
  return record->buffer_size;
}

void setMode(Pint function, Pint ws, InputClass c, Pint device, Pop_mode mode, Pecho_switch echo) {
  runFunction(function, [&](Phigs& ph) {
    ph.setInputMode(wid(ws), c, device, static_cast<OperatingMode>(mode), static_cast<EchoSwitch>(echo));
  });
}

/// Checks the device (54, 61, 250) without the mode rules, for an early PHIGS_ERR_BAD_LIST.
bool deviceExists(Phigs& ph, Pint ws, InputClass c, Pint device) {
  return ph.inquireInputDeviceState(wid(ws), c, device).error == ErrorCode::None;
}

template <class List>
void requestStroke(Pint function, Pint ws_id, Pint stroke_num, Pin_status* in_status, Pint* view_ind, List* stroke) {
  runFunction(function, [&](Phigs& ph) {
    if (deviceExists(ph, ws_id, InputClass::Stroke, stroke_num)) {
      need(in_status, view_ind, stroke);
      need(stroke->points);
    }
    const auto r = ph.requestStroke3(wid(ws_id), stroke_num);
    if (!r) return;
    *in_status = static_cast<Pin_status>(r.status);
    putStroke(r.measure, view_ind, stroke);
  });
}

template <class Point>
void requestLocator(Pint function, Pint ws_id, Pint loc_num, Pin_status* in_status, Pint* view_ind, Point* loc_pos) {
  runFunction(function, [&](Phigs& ph) {
    if (deviceExists(ph, ws_id, InputClass::Locator, loc_num)) need(in_status, view_ind, loc_pos);
    const auto r = ph.requestLocator3(wid(ws_id), loc_num);
    if (!r) return;
    *in_status = static_cast<Pin_status>(r.status);
    *view_ind = r.measure.view;
    put(loc_pos, r.measure.position);
  });
}

/// SAMPLE or GET LOCATOR (3): `take` gives the measure.
template <class Point, class Take>
void takeLocator(Pint function, Take take, Pint* view_ind, Point* loc_pos) {
  runFunction(function, [&](Phigs& ph) {
    const InputResult<LocatorMeasure> r = take(ph);
    if (!r) return;
    need(view_ind, loc_pos);
    *view_ind = r.measure.view;
    put(loc_pos, r.measure.position);
  });
}
/// SAMPLE or GET STROKE (3): `take` gives the measure.
template <class List, class Take>
void takeStroke(Pint function, Take take, Pint* view_ind, List* stroke) {
  runFunction(function, [&](Phigs& ph) {
    const InputResult<StrokeMeasure> r = take(ph);
    if (!r) return;
    need(view_ind, stroke);
    need(stroke->points);
    putStroke(r.measure, view_ind, stroke);
  });
}

// ---- INQUIRE ... DEVICE STATE

void put(Plimit3* out, const Limit3& v) {
  *out = {static_cast<Pfloat>(v.xmin), static_cast<Pfloat>(v.xmax), static_cast<Pfloat>(v.ymin),
          static_cast<Pfloat>(v.ymax), static_cast<Pfloat>(v.zmin), static_cast<Pfloat>(v.zmax)};
}
void put(Plimit* out, const Limit3& v) {
  *out = {static_cast<Pfloat>(v.xmin), static_cast<Pfloat>(v.xmax), static_cast<Pfloat>(v.ymin),
          static_cast<Pfloat>(v.ymax)};
}

/// Where an inquiry's outputs go; any may be NULL (the binding's inquiries skip those).
template <class Volume>
struct StateOut {
  Pop_mode* mode;
  Pecho_switch* echo;
  Pint* promptEcho;
  Volume* echoVolume;
};

/// Every INQUIRE ... DEVICE STATE: the inquiry type (2202; SET and REALIZED are the same state,
/// whose prompt/echo type is the one realized), the store (2203), the workstation (3, 54, 61)
/// and the device (250); then the common values, and `fill` the class's from the state into
/// the store (reset first).
template <class Volume, class Fill>
void inquireDeviceState(Pint ws_id, InputClass c, Pint device, Pinq_type type, Pstore store, Pint* error_ind,
                        StateOut<Volume> out, Fill fill) {
  runInquiry(error_ind, [&](Phigs& ph) {
    if (type != PINQ_SET && type != PINQ_REALIZED) return ErrorCode::EnumerationOutOfRange;
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    if (const ErrorCode e = ph.workstationStateError(wid(ws_id)); e != ErrorCode::None) return e;
    const Inquiry<InputDeviceState> r = ph.inquireInputDeviceState(wid(ws_id), c, device);
    if (!r) return r.error;
    s->reset();
    if (out.mode) *out.mode = static_cast<Pop_mode>(r.value.mode);
    if (out.echo) *out.echo = static_cast<Pecho_switch>(r.value.echo);
    if (out.promptEcho) *out.promptEcho = r.value.promptEchoType;
    if (out.echoVolume) put(out.echoVolume, r.value.echoVolume);
    fill(ph, r.value, *s);
    return ErrorCode::None;
  });
}

/// A data record of prompt/echo type 1 in the store (no fields the program sets).
template <class Record>
void putRecord(Store& s, Record** out) {
  Record* record = s.array<Record>(1);
  *record = {};
  if (out) *out = record;
}

/// The stroke data record: the buffer size kept; the operator's positions are added after the
/// `points` initial points (editing position: their number + 1), each one (intervals 0).
template <class Record>
void putStrokeRecord(Store& s, const InputDataRecord& data, Pint points, Record** out) {
  Record* record = s.array<Record>(1);
  *record = {};
  record->buffer_size = data.bufferSize;
  record->init_pos = points + 1;
  if (out) *out = record;
}
template <class Record>
void putValuatorRecord(Store& s, const InputDataRecord& data, Record** out) {
  Record* record = s.array<Record>(1);
  *record = {};
  record->low = static_cast<Pfloat>(data.low);
  record->high = static_cast<Pfloat>(data.high);
  if (out) *out = record;
}
/// The string data record: the buffer size kept; the operator's text replaces the initial
/// string (editing position 1).
template <class Record>
void putStringRecord(Store& s, const InputDataRecord& data, Record** out) {
  Record* record = s.array<Record>(1);
  *record = {};
  record->buffer_size = data.bufferSize;
  record->init_pos = 1;
  if (out) *out = record;
}

template <class Point, class Volume, class Record>
void locatorState(Pint ws_id, Pint loc_num, Pinq_type type, Pstore store, Pint* error_ind, StateOut<Volume> out,
                  Pint* init_view_ind, Point* init_loc_pos, Record** loc_data) {
  inquireDeviceState(ws_id, InputClass::Locator, loc_num, type, store, error_ind, out,
                     [&](Phigs&, const InputDeviceState& st, Store& s) {
                       const auto& m = std::get<LocatorMeasure>(st.initial);
                       if (init_view_ind) *init_view_ind = m.view;
                       if (init_loc_pos) put(init_loc_pos, m.position);
                       putRecord(s, loc_data);
                     });
}

template <class List, class Point, class Volume, class Record>
void strokeState(Pint ws_id, Pint stroke_num, Pinq_type type, Pstore store, Pint* error_ind, StateOut<Volume> out,
                 Pint* init_view_ind, List** init_stroke, Record** stroke_data) {
  inquireDeviceState(ws_id, InputClass::Stroke, stroke_num, type, store, error_ind, out,
                     [&](Phigs&, const InputDeviceState& st, Store& s) {
                       const auto& m = std::get<StrokeMeasure>(st.initial);
                       if (init_view_ind) *init_view_ind = m.view;
                       List* list = s.array<List>(1);
                       list->num_points = static_cast<Pint>(m.points.size());
                       list->points = s.array<Point>(m.points.size());
                       for (std::size_t i = 0; i < m.points.size(); ++i) put(&list->points[i], m.points[i]);
                       if (init_stroke) *init_stroke = list;
                       putStrokeRecord(s, st.data, list->num_points, stroke_data);
                     });
}

template <class Volume, class Record>
void valuatorState(Pint ws_id, Pint val_num, Pstore store, Pint* error_ind, StateOut<Volume> out, Pfloat* init_value,
                   Record** val_data) {
  inquireDeviceState(ws_id, InputClass::Valuator, val_num, PINQ_SET, store, error_ind, out,
                     [&](Phigs&, const InputDeviceState& st, Store& s) {
                       if (init_value) *init_value = static_cast<Pfloat>(std::get<double>(st.initial));
                       putValuatorRecord(s, st.data, val_data);
                     });
}

template <class Volume, class Record>
void choiceState(Pint ws_id, Pint choice_num, Pstore store, Pint* error_ind, StateOut<Volume> out,
                 Pin_status* init_status, Pint* init_choice, Record** choice_data) {
  inquireDeviceState(ws_id, InputClass::Choice, choice_num, PINQ_SET, store, error_ind, out,
                     [&](Phigs&, const InputDeviceState& st, Store& s) {
                       const auto& m = std::get<ChoiceMeasure>(st.initial);
                       if (init_status) *init_status = static_cast<Pin_status>(m.status);
                       if (init_choice) *init_choice = m.choice;
                       putRecord(s, choice_data);
                     });
}

/// The pick filter is the workstation's (SET PICK FILTER applies to its one pick device).
template <class Volume, class Record>
void pickState(Pint ws_id, Pint pick_num, Pinq_type type, Pstore store, Pint* error_ind, StateOut<Volume> out,
               Pfilter** filter, Pin_status* init_status, Ppick_path** init_pick, Record** pick_data,
               Ppath_order* order) {
  inquireDeviceState(ws_id, InputClass::Pick, pick_num, type, store, error_ind, out,
                     [&](Phigs& ph, const InputDeviceState& st, Store& s) {
                       const auto& m = std::get<PickMeasure>(st.initial);
                       Pfilter* f = copyFilter(s, ph.workstation(wid(ws_id))->pickFilter());
                       if (filter) *filter = f;
                       if (init_status) *init_status = static_cast<Pin_status>(m.status);
                       auto* path = s.array<Ppick_path>(1);
                       path->path_list = s.array<Ppick_path_elem>(m.path.size());
                       putPath(m.path, static_cast<Pint>(m.path.size()), path);
                       if (init_pick) *init_pick = path;
                       putRecord(s, pick_data);
                       if (order) *order = static_cast<Ppath_order>(st.data.order);
                     });
}

template <class Volume, class Record>
void stringState(Pint ws_id, Pint string_num, Pstore store, Pint* error_ind, StateOut<Volume> out, char** init_string,
                 Record** string_data) {
  inquireDeviceState(ws_id, InputClass::String, string_num, PINQ_SET, store, error_ind, out,
                     [&](Phigs&, const InputDeviceState& st, Store& s) {
                       const auto& text = std::get<std::string>(st.initial);
                       char* copy = s.array<char>(text.size() + 1);
                       putString(text, copy);
                       if (init_string) *init_string = copy;
                       putStringRecord(s, st.data, string_data);
                     });
}
/// The largest buffer INITIALIZE STROKE and STRING accept (only one below 1 is 260).
constexpr Pint maxBufferSize = std::numeric_limits<Pint>::max();

/// Every INQUIRE DEFAULT ... DEVICE DATA: the store (2203), the type (52, 61) and the device
/// (250); then the prompt/echo types and the echo volume into the store (reset first), and
/// `fill` the class's values from the state a device starts in.
template <class Volume, class Fill>
void inquireDefaultData(Pint ws_type, InputClass c, Pint device, Pstore store, Pint* error_ind, Pint_list** pets,
                        Volume* echo_volume, Fill fill) {
  runInquiry(error_ind, [&](Phigs& ph) {
    Store* s = liveStore(store);
    if (!s) return static_cast<ErrorCode>(2203);
    const Inquiry<DefaultDeviceData> r = ph.inquireDefaultDeviceData(workstationTypeName(ws_type), c, device);
    if (!r) return r.error;
    s->reset();
    auto* list = s->array<Pint_list>(1);
    list->num_ints = static_cast<Pint>(r.value.promptEchoTypes.size());
    list->ints = s->array<Pint>(r.value.promptEchoTypes.size());
    std::copy(r.value.promptEchoTypes.begin(), r.value.promptEchoTypes.end(), list->ints);
    if (pets) *pets = list;
    if (echo_volume) put(echo_volume, r.value.echoVolume);
    fill(r.value, *s);
    return ErrorCode::None;
  });
}

template <class Point, class Volume, class Record>
void defaultLocator(Pint ws_type, Pint device, Pstore store, Pint* error_ind, Point* position, Pint_list** pets,
                    Volume* echo_volume, Record** data) {
  inquireDefaultData(ws_type, InputClass::Locator, device, store, error_ind, pets, echo_volume,
                     [&](const DefaultDeviceData& d, Store& s) {
                       if (position) put(position, std::get<LocatorMeasure>(d.initial).position);
                       putRecord(s, data);
                     });
}
template <class Volume, class Record>
void defaultStroke(Pint ws_type, Pint device, Pstore store, Pint* error_ind, Pint* max_buffer, Pint_list** pets,
                   Volume* echo_volume, Record** data) {
  inquireDefaultData(ws_type, InputClass::Stroke, device, store, error_ind, pets, echo_volume,
                     [&](const DefaultDeviceData& d, Store& s) {
                       if (max_buffer) *max_buffer = maxBufferSize;
                       const auto points = std::get<StrokeMeasure>(d.initial).points.size();
                       putStrokeRecord(s, d.data, static_cast<Pint>(points), data);
                     });
}
template <class Volume, class Record>
void defaultValuator(Pint ws_type, Pint device, Pstore store, Pint* error_ind, Pfloat* value, Pint_list** pets,
                     Volume* echo_volume, Record** data) {
  inquireDefaultData(ws_type, InputClass::Valuator, device, store, error_ind, pets, echo_volume,
                     [&](const DefaultDeviceData& d, Store& s) {
                       if (value) *value = static_cast<Pfloat>(std::get<double>(d.initial));
                       putValuatorRecord(s, d.data, data);
                     });
}
template <class Volume, class Record>
void defaultChoice(Pint ws_type, Pint device, Pstore store, Pint* error_ind, Pint* max_choices, Pint_list** pets,
                   Volume* echo_volume, Record** data) {
  inquireDefaultData(ws_type, InputClass::Choice, device, store, error_ind, pets, echo_volume,
                     [&](const DefaultDeviceData&, Store& s) {
                       if (max_choices) *max_choices = Phigs::choiceAlternatives;
                       putRecord(s, data);
                     });
}
template <class Volume, class Record>
void defaultPick(Pint ws_type, Pint device, Pstore store, Pint* error_ind, Pint_list** pets, Volume* echo_volume,
                 Record** data) {
  inquireDefaultData(ws_type, InputClass::Pick, device, store, error_ind, pets, echo_volume,
                     [&](const DefaultDeviceData&, Store& s) { putRecord(s, data); });
}
template <class Volume, class Record>
void defaultString(Pint ws_type, Pint device, Pstore store, Pint* error_ind, Pint* max_buffer, Pint_list** pets,
                   Volume* echo_volume, Record** data) {
  inquireDefaultData(ws_type, InputClass::String, device, store, error_ind, pets, echo_volume,
                     [&](const DefaultDeviceData& d, Store& s) {
                       if (max_buffer) *max_buffer = maxBufferSize;
                       putStringRecord(s, d.data, data);
                     });
}
}  // namespace

extern "C" {

void pset_view_tran_in_pri(Pint ws_id, Pint view_ind, Pint ref_view_ind, Prel_pri rel_pri) {
  runFunction(Pfn_set_view_tran_in_pri, [&](Phigs& ph) {
    ph.setViewTransformationInputPriority(wid(ws_id), view_ind, ref_view_ind, static_cast<RelativePriority>(rel_pri));
  });
}

// ---- INITIALIZE

void pinit_loc3(Pint ws_id, Pint loc_num, Pint init_view_ind, const Ppoint3* init_loc_pos, Pint pet,
                const Plimit3* echo_vol, const Ploc_data3*) {
  runFunction(Pfn_init_loc3, [&](Phigs& ph) {
    need(init_loc_pos);
    ph.initializeLocator3(wid(ws_id), loc_num, {init_view_ind, toPoint(*init_loc_pos)}, pet, toLimit(echo_vol));
  });
}

void pinit_loc(Pint ws_id, Pint loc_num, Pint init_view_ind, const Ppoint* init_loc_pos, Pint pet,
               const Plimit* echo_area, const Ploc_data*) {
  runFunction(Pfn_init_loc, [&](Phigs& ph) {
    need(init_loc_pos);
    ph.initializeLocator3(wid(ws_id), loc_num, {init_view_ind, toPoint(*init_loc_pos)}, pet, toLimit(echo_area));
  });
}

void pinit_stroke3(Pint ws_id, Pint stroke_num, Pint init_view_ind, const Ppoint_list3* init_stroke, Pint pet,
                   const Plimit3* echo_vol, const Pstroke_data3* stroke_data) {
  runFunction(Pfn_init_stroke3, [&](Phigs& ph) {
    ph.initializeStroke3(wid(ws_id), stroke_num, {init_view_ind, toPoints(init_stroke)}, pet, toLimit(echo_vol),
                         bufferSize(stroke_data));
  });
}

void pinit_stroke(Pint ws_id, Pint stroke_num, Pint init_view_ind, const Ppoint_list* init_stroke, Pint pet,
                  const Plimit* echo_area, const Pstroke_data* stroke_data) {
  runFunction(Pfn_init_stroke, [&](Phigs& ph) {
    ph.initializeStroke3(wid(ws_id), stroke_num, {init_view_ind, toPoints(init_stroke)}, pet, toLimit(echo_area),
                         bufferSize(stroke_data));
  });
}

void pinit_val3(Pint ws_id, Pint val_num, Pfloat init_value, Pint pet, const Plimit3* echo_vol,
                const Pval_data3* val_data) {
  runFunction(Pfn_init_val3, [&](Phigs& ph) {
    need(val_data);
    ph.initializeValuator3(wid(ws_id), val_num, init_value, pet, toLimit(echo_vol), val_data->low, val_data->high);
  });
}

void pinit_val(Pint ws_id, Pint val_num, Pfloat init_value, Pint pet, const Plimit* echo_area,
               const Pval_data* val_data) {
  runFunction(Pfn_init_val, [&](Phigs& ph) {
    need(val_data);
    ph.initializeValuator3(wid(ws_id), val_num, init_value, pet, toLimit(echo_area), val_data->low, val_data->high);
  });
}

void pinit_choice3(Pint ws_id, Pint choice_num, Pin_status init_status, Pint init_choice, Pint pet,
                   const Plimit3* echo_vol, const Pchoice_data3*) {
  runFunction(Pfn_init_choice3, [&](Phigs& ph) {
    if (!validStatus(init_status)) return reportError(ErrorCode::EnumerationOutOfRange);
    ph.initializeChoice3(wid(ws_id), choice_num, {static_cast<InputStatus>(init_status), init_choice}, pet,
                         toLimit(echo_vol));
  });
}

void pinit_choice(Pint ws_id, Pint choice_num, Pin_status init_status, Pint init_choice, Pint pet,
                  const Plimit* echo_area, const Pchoice_data*) {
  runFunction(Pfn_init_choice, [&](Phigs& ph) {
    if (!validStatus(init_status)) return reportError(ErrorCode::EnumerationOutOfRange);
    ph.initializeChoice3(wid(ws_id), choice_num, {static_cast<InputStatus>(init_status), init_choice}, pet,
                         toLimit(echo_area));
  });
}

void pinit_pick3(Pint ws_id, Pint pick_num, Pin_status init_status, const Ppick_path* init_pick, Pint pet,
                 const Plimit3* echo_vol, const Ppick_data3*, Ppath_order order) {
  runFunction(Pfn_init_pick3, [&](Phigs& ph) {
    if (!validStatus(init_status) || !validOrder(order)) return reportError(ErrorCode::EnumerationOutOfRange);
    ph.initializePick3(wid(ws_id), pick_num, {static_cast<InputStatus>(init_status), toPath(init_pick)}, pet,
                       toLimit(echo_vol), static_cast<PathOrder>(order));
  });
}

void pinit_pick(Pint ws_id, Pint pick_num, Pin_status init_status, const Ppick_path* init_pick, Pint pet,
                const Plimit* echo_area, const Ppick_data*, Ppath_order order) {
  runFunction(Pfn_init_pick, [&](Phigs& ph) {
    if (!validStatus(init_status) || !validOrder(order)) return reportError(ErrorCode::EnumerationOutOfRange);
    ph.initializePick3(wid(ws_id), pick_num, {static_cast<InputStatus>(init_status), toPath(init_pick)}, pet,
                       toLimit(echo_area), static_cast<PathOrder>(order));
  });
}

void pinit_string3(Pint ws_id, Pint string_num, const char* init_string, Pint pet, const Plimit3* echo_vol,
                   const Pstring_data3* string_data) {
  runFunction(Pfn_init_string3, [&](Phigs& ph) {
    need(init_string);
    ph.initializeString3(wid(ws_id), string_num, init_string, pet, toLimit(echo_vol), bufferSize(string_data));
  });
}

void pinit_string(Pint ws_id, Pint string_num, const char* init_string, Pint pet, const Plimit* echo_area,
                  const Pstring_data* string_data) {
  runFunction(Pfn_init_string, [&](Phigs& ph) {
    need(init_string);
    ph.initializeString3(wid(ws_id), string_num, init_string, pet, toLimit(echo_area), bufferSize(string_data));
  });
}

// ---- SET MODE

void pset_loc_mode(Pint ws, Pint dev, Pop_mode mode, Pecho_switch echo) {
  setMode(Pfn_set_loc_mode, ws, InputClass::Locator, dev, mode, echo);
}
void pset_stroke_mode(Pint ws, Pint dev, Pop_mode mode, Pecho_switch echo) {
  setMode(Pfn_set_stroke_mode, ws, InputClass::Stroke, dev, mode, echo);
}
void pset_val_mode(Pint ws, Pint dev, Pop_mode mode, Pecho_switch echo) {
  setMode(Pfn_set_val_mode, ws, InputClass::Valuator, dev, mode, echo);
}
void pset_choice_mode(Pint ws, Pint dev, Pop_mode mode, Pecho_switch echo) {
  setMode(Pfn_set_choice_mode, ws, InputClass::Choice, dev, mode, echo);
}
void pset_pick_mode(Pint ws, Pint dev, Pop_mode mode, Pecho_switch echo) {
  setMode(Pfn_set_pick_mode, ws, InputClass::Pick, dev, mode, echo);
}
void pset_string_mode(Pint ws, Pint dev, Pop_mode mode, Pecho_switch echo) {
  setMode(Pfn_set_string_mode, ws, InputClass::String, dev, mode, echo);
}

// ---- REQUEST

void preq_loc3(Pint ws_id, Pint loc_num, Pin_status* in_status, Pint* view_ind, Ppoint3* loc_pos) {
  requestLocator(Pfn_req_loc3, ws_id, loc_num, in_status, view_ind, loc_pos);
}
void preq_loc(Pint ws_id, Pint loc_num, Pin_status* in_status, Pint* view_ind, Ppoint* loc_pos) {
  requestLocator(Pfn_req_loc, ws_id, loc_num, in_status, view_ind, loc_pos);
}

void preq_stroke3(Pint ws_id, Pint stroke_num, Pin_status* in_status, Pint* view_ind, Ppoint_list3* stroke) {
  requestStroke(Pfn_req_stroke3, ws_id, stroke_num, in_status, view_ind, stroke);
}
void preq_stroke(Pint ws_id, Pint stroke_num, Pin_status* in_status, Pint* view_ind, Ppoint_list* stroke) {
  requestStroke(Pfn_req_stroke, ws_id, stroke_num, in_status, view_ind, stroke);
}

void preq_val(Pint ws_id, Pint val_num, Pin_status* in_status, Pfloat* value) {
  runFunction(Pfn_req_val, [&](Phigs& ph) {
    if (deviceExists(ph, ws_id, InputClass::Valuator, val_num)) need(in_status, value);
    const auto r = ph.requestValuator(wid(ws_id), val_num);
    if (!r) return;
    *in_status = static_cast<Pin_status>(r.status);
    *value = static_cast<Pfloat>(r.measure);
  });
}

void preq_choice(Pint ws_id, Pint choice_num, Pin_status* in_status, Pint* choice) {
  runFunction(Pfn_req_choice, [&](Phigs& ph) {
    if (deviceExists(ph, ws_id, InputClass::Choice, choice_num)) need(in_status, choice);
    const auto r = ph.requestChoice(wid(ws_id), choice_num);
    if (!r) return;
    *in_status = static_cast<Pin_status>(r.status);
    *choice = r.measure.choice;
  });
}

void preq_pick(Pint ws_id, Pint pick_num, Pint depth, Pin_status* in_status, Ppick_path* pick) {
  runFunction(Pfn_req_pick, [&](Phigs& ph) {
    if (deviceExists(ph, ws_id, InputClass::Pick, pick_num)) {
      need(in_status, pick);
      if (depth < 0 || (depth > 0 && !pick->path_list)) throwBadList();
    }
    const auto r = ph.requestPick(wid(ws_id), pick_num);
    if (!r) return;
    *in_status = static_cast<Pin_status>(r.status);
    putPath(r.measure.path, depth, pick);
  });
}

void preq_string(Pint ws_id, Pint string_num, Pin_status* in_status, char* string) {
  runFunction(Pfn_req_string, [&](Phigs& ph) {
    if (deviceExists(ph, ws_id, InputClass::String, string_num)) need(in_status, string);
    const auto r = ph.requestString(wid(ws_id), string_num);
    if (!r) return;
    *in_status = static_cast<Pin_status>(r.status);
    putString(r.measure, string);
  });
}

// ---- SAMPLE

void psample_loc3(Pint ws_id, Pint loc_num, Pint* view_ind, Ppoint3* loc_pos) {
  takeLocator(
      Pfn_sample_loc3, [&](Phigs& ph) { return ph.sampleLocator3(wid(ws_id), loc_num); }, view_ind, loc_pos);
}
void psample_loc(Pint ws_id, Pint loc_num, Pint* view_ind, Ppoint* loc_pos) {
  takeLocator(
      Pfn_sample_loc, [&](Phigs& ph) { return ph.sampleLocator3(wid(ws_id), loc_num); }, view_ind, loc_pos);
}

void psample_stroke3(Pint ws_id, Pint stroke_num, Pint* view_ind, Ppoint_list3* stroke) {
  takeStroke(
      Pfn_sample_stroke3, [&](Phigs& ph) { return ph.sampleStroke3(wid(ws_id), stroke_num); }, view_ind, stroke);
}
void psample_stroke(Pint ws_id, Pint stroke_num, Pint* view_ind, Ppoint_list* stroke) {
  takeStroke(
      Pfn_sample_stroke, [&](Phigs& ph) { return ph.sampleStroke3(wid(ws_id), stroke_num); }, view_ind, stroke);
}

void psample_val(Pint ws_id, Pint val_num, Pfloat* value) {
  runFunction(Pfn_sample_val, [&](Phigs& ph) {
    const auto r = ph.sampleValuator(wid(ws_id), val_num);
    if (!r) return;
    need(value);
    *value = static_cast<Pfloat>(r.measure);
  });
}

void psample_choice(Pint ws_id, Pint choice_num, Pin_status* choice_in_status, Pint* choice) {
  runFunction(Pfn_sample_choice, [&](Phigs& ph) {
    const auto r = ph.sampleChoice(wid(ws_id), choice_num);
    if (!r) return;
    need(choice_in_status, choice);
    *choice_in_status = static_cast<Pin_status>(r.measure.status);
    *choice = r.measure.choice;
  });
}

void psample_pick(Pint ws_id, Pint pick_num, Pint depth, Pin_status* pick_in_status, Ppick_path* pick) {
  runFunction(Pfn_sample_pick, [&](Phigs& ph) {
    const auto r = ph.samplePick(wid(ws_id), pick_num);
    if (!r) return;
    need(pick_in_status, pick);
    if (depth < 0 || (depth > 0 && !pick->path_list)) throwBadList();
    *pick_in_status = static_cast<Pin_status>(r.measure.status);
    putPath(r.measure.path, depth, pick);
  });
}

void psample_string(Pint ws_id, Pint string_num, char* string) {
  runFunction(Pfn_sample_string, [&](Phigs& ph) {
    const auto r = ph.sampleString(wid(ws_id), string_num);
    if (!r) return;
    need(string);
    putString(r.measure, string);
  });
}

// ---- The event queue

void pawait_event(Pfloat timeout, Pint* ws_id, Pin_class* in_class, Pint* in_num) {
  runFunction(Pfn_await_event, [&](Phigs& ph) {
    need(ws_id, in_class, in_num);
    const auto r = ph.awaitEvent(timeout);
    if (r.error != ErrorCode::None && r.error != ErrorCode::InputQueueOverflow) return;
    *ws_id = toInt(r.value.workstation);
    *in_class = static_cast<Pin_class>(r.value.inputClass);
    *in_num = r.value.device;
  });
}

void pflush_events(Pint ws_id, Pin_class in_class, Pint in_num) {
  runFunction(Pfn_flush_events,
              [&](Phigs& ph) { ph.flushDeviceEvents(wid(ws_id), static_cast<InputClass>(in_class), in_num); });
}

void pget_loc3(Pint* view_ind, Ppoint3* loc_pos) {
  takeLocator(
      Pfn_get_loc3, [](Phigs& ph) { return ph.getLocator3(); }, view_ind, loc_pos);
}
void pget_loc(Pint* view_ind, Ppoint* loc_pos) {
  takeLocator(
      Pfn_get_loc, [](Phigs& ph) { return ph.getLocator3(); }, view_ind, loc_pos);
}

void pget_stroke3(Pint* view_ind, Ppoint_list3* stroke) {
  takeStroke(
      Pfn_get_stroke3, [](Phigs& ph) { return ph.getStroke3(); }, view_ind, stroke);
}
void pget_stroke(Pint* view_ind, Ppoint_list* stroke) {
  takeStroke(
      Pfn_get_stroke, [](Phigs& ph) { return ph.getStroke3(); }, view_ind, stroke);
}

void pget_val(Pfloat* value) {
  runFunction(Pfn_get_val, [&](Phigs& ph) {
    const auto r = ph.getValuator();
    if (!r) return;
    need(value);
    *value = static_cast<Pfloat>(r.measure);
  });
}

void pget_choice(Pin_status* in_status, Pint* choice) {
  runFunction(Pfn_get_choice, [&](Phigs& ph) {
    const auto r = ph.getChoice();
    if (!r) return;
    need(in_status, choice);
    *in_status = static_cast<Pin_status>(r.measure.status);
    *choice = r.measure.choice;
  });
}

void pget_pick(Pint depth, Pin_status* in_status, Ppick_path* pick) {
  runFunction(Pfn_get_pick, [&](Phigs& ph) {
    const auto r = ph.getPick();
    if (!r) return;
    need(in_status, pick);
    if (depth < 0 || (depth > 0 && !pick->path_list)) throwBadList();
    *in_status = static_cast<Pin_status>(r.measure.status);
    putPath(r.measure.path, depth, pick);
  });
}

void pget_string(char* string) {
  runFunction(Pfn_get_string, [&](Phigs& ph) {
    const auto r = ph.getString();
    if (!r) return;
    need(string);
    putString(r.measure, string);
  });
}

void pinq_more_simult_events(Pint* error_ind, Pmore_simult_events* simult_events) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const auto r = ph.inquireMoreSimultaneousEvents();
    if (r && simult_events) *simult_events = static_cast<Pmore_simult_events>(r.value);
    return r.error;
  });
}

void pinq_in_overf(Pint* error_ind, Pint* ws_id, Pin_class* in_class, Pint* in_num) {
  runInquiry(error_ind, [&](Phigs& ph) {
    const auto r = ph.inquireInputQueueOverflow();
    if (r.error == ErrorCode::None || r.error == ErrorCode::InputQueueOverflowWorkstationClosed) {
      if (ws_id) *ws_id = toInt(r.value.workstation);
      if (in_class) *in_class = static_cast<Pin_class>(r.value.inputClass);
      if (in_num) *in_num = r.value.device;
    }
    return r.error;
  });
}

// ---- INQUIRE ... DEVICE STATE

void pinq_loc_st3(Pint ws_id, Pint loc_num, Pinq_type type, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                  Pecho_switch* echo_switch, Pint* init_view_ind, Ppoint3* init_loc_pos, Pint* prompt_echo,
                  Plimit3* echo_vol, Ploc_data3** loc_data) {
  locatorState(ws_id, loc_num, type, store, error_ind, StateOut<Plimit3>{op_mode, echo_switch, prompt_echo, echo_vol},
               init_view_ind, init_loc_pos, loc_data);
}
void pinq_loc_st(Pint ws_id, Pint loc_num, Pinq_type type, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                 Pecho_switch* echo_switch, Pint* init_view_ind, Ppoint* init_loc_pos, Pint* prompt_echo,
                 Plimit* echo_area, Ploc_data** loc_data) {
  locatorState(ws_id, loc_num, type, store, error_ind, StateOut<Plimit>{op_mode, echo_switch, prompt_echo, echo_area},
               init_view_ind, init_loc_pos, loc_data);
}
void pinq_stroke_st3(Pint ws_id, Pint stroke_num, Pinq_type type, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                     Pecho_switch* echo_switch, Pint* init_view_ind, Ppoint_list3** init_stroke, Pint* prompt_echo,
                     Plimit3* echo_vol, Pstroke_data3** stroke_data) {
  strokeState<Ppoint_list3, Ppoint3>(ws_id, stroke_num, type, store, error_ind,
                                     StateOut<Plimit3>{op_mode, echo_switch, prompt_echo, echo_vol}, init_view_ind,
                                     init_stroke, stroke_data);
}
void pinq_stroke_st(Pint ws_id, Pint stroke_num, Pinq_type type, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                    Pecho_switch* echo_switch, Pint* init_view_ind, Ppoint_list** init_stroke, Pint* prompt_echo,
                    Plimit* echo_area, Pstroke_data** stroke_data) {
  strokeState<Ppoint_list, Ppoint>(ws_id, stroke_num, type, store, error_ind,
                                   StateOut<Plimit>{op_mode, echo_switch, prompt_echo, echo_area}, init_view_ind,
                                   init_stroke, stroke_data);
}
void pinq_val_st3(Pint ws_id, Pint val_num, Pstore store, Pint* error_ind, Pop_mode* op_mode, Pecho_switch* echo_switch,
                  Pfloat* init_value, Pint* prompt_echo, Plimit3* echo_vol, Pval_data3** val_data) {
  valuatorState(ws_id, val_num, store, error_ind, StateOut<Plimit3>{op_mode, echo_switch, prompt_echo, echo_vol},
                init_value, val_data);
}
void pinq_val_st(Pint ws_id, Pint val_num, Pstore store, Pint* error_ind, Pop_mode* op_mode, Pecho_switch* echo_switch,
                 Pfloat* init_value, Pint* prompt_echo, Plimit* echo_area, Pval_data** val_data) {
  valuatorState(ws_id, val_num, store, error_ind, StateOut<Plimit>{op_mode, echo_switch, prompt_echo, echo_area},
                init_value, val_data);
}
void pinq_choice_st3(Pint ws_id, Pint choice_num, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                     Pecho_switch* echo_switch, Pin_status* init_status, Pint* init_choice, Pint* prompt_echo,
                     Plimit3* echo_vol, Pchoice_data3** choice_data) {
  choiceState(ws_id, choice_num, store, error_ind, StateOut<Plimit3>{op_mode, echo_switch, prompt_echo, echo_vol},
              init_status, init_choice, choice_data);
}
void pinq_choice_st(Pint ws_id, Pint choice_num, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                    Pecho_switch* echo_switch, Pin_status* init_status, Pint* init_choice, Pint* prompt_echo,
                    Plimit* echo_area, Pchoice_data** choice_data) {
  choiceState(ws_id, choice_num, store, error_ind, StateOut<Plimit>{op_mode, echo_switch, prompt_echo, echo_area},
              init_status, init_choice, choice_data);
}
void pinq_pick_st3(Pint ws_id, Pint pick_num, Pinq_type type, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                   Pecho_switch* echo_switch, Pfilter** pick_filter, Pin_status* init_status, Ppick_path** init_pick,
                   Pint* prompt_echo, Plimit3* echo_vol, Ppick_data3** pick_data, Ppath_order* path_order) {
  pickState(ws_id, pick_num, type, store, error_ind, StateOut<Plimit3>{op_mode, echo_switch, prompt_echo, echo_vol},
            pick_filter, init_status, init_pick, pick_data, path_order);
}
void pinq_pick_st(Pint ws_id, Pint pick_num, Pinq_type type, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                  Pecho_switch* echo_switch, Pfilter** pick_filter, Pin_status* init_status, Ppick_path** init_pick,
                  Pint* prompt_echo, Plimit* echo_area, Ppick_data** pick_data, Ppath_order* path_order) {
  pickState(ws_id, pick_num, type, store, error_ind, StateOut<Plimit>{op_mode, echo_switch, prompt_echo, echo_area},
            pick_filter, init_status, init_pick, pick_data, path_order);
}
void pinq_string_st3(Pint ws_id, Pint string_num, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                     Pecho_switch* echo_switch, char** init_string, Pint* prompt_echo, Plimit3* echo_vol,
                     Pstring_data3** string_data) {
  stringState(ws_id, string_num, store, error_ind, StateOut<Plimit3>{op_mode, echo_switch, prompt_echo, echo_vol},
              init_string, string_data);
}
void pinq_string_st(Pint ws_id, Pint string_num, Pstore store, Pint* error_ind, Pop_mode* op_mode,
                    Pecho_switch* echo_switch, char** init_string, Pint* prompt_echo, Plimit* echo_area,
                    Pstring_data** string_data) {
  stringState(ws_id, string_num, store, error_ind, StateOut<Plimit>{op_mode, echo_switch, prompt_echo, echo_area},
              init_string, string_data);
}

// ---- INQUIRE DEFAULT ... DEVICE DATA

void pinq_def_loc_data3(Pint ws_type, Pint loc_num, Pstore store, Pint* error_ind, Ppoint3* loc_pos, Pint_list** pets,
                        Plimit3* echo_vol, Ploc_data3** loc_data) {
  defaultLocator(ws_type, loc_num, store, error_ind, loc_pos, pets, echo_vol, loc_data);
}
void pinq_def_loc_data(Pint ws_type, Pint loc_num, Pstore store, Pint* error_ind, Ppoint* loc_pos, Pint_list** pets,
                       Plimit* echo_area, Ploc_data** loc_data) {
  defaultLocator(ws_type, loc_num, store, error_ind, loc_pos, pets, echo_area, loc_data);
}
void pinq_def_stroke_data3(Pint ws_type, Pint stroke_num, Pstore store, Pint* error_ind, Pint* max_buf_size,
                           Pint_list** pets, Plimit3* echo_vol, Pstroke_data3** stroke_data) {
  defaultStroke(ws_type, stroke_num, store, error_ind, max_buf_size, pets, echo_vol, stroke_data);
}
void pinq_def_stroke_data(Pint ws_type, Pint stroke_num, Pstore store, Pint* error_ind, Pint* max_buf_size,
                          Pint_list** pets, Plimit* echo_area, Pstroke_data** stroke_data) {
  defaultStroke(ws_type, stroke_num, store, error_ind, max_buf_size, pets, echo_area, stroke_data);
}
void pinq_def_val_data3(Pint ws_type, Pint val_num, Pstore store, Pint* error_ind, Pfloat* def_value, Pint_list** pets,
                        Plimit3* echo_vol, Pval_data3** val_data) {
  defaultValuator(ws_type, val_num, store, error_ind, def_value, pets, echo_vol, val_data);
}
void pinq_def_val_data(Pint ws_type, Pint val_num, Pstore store, Pint* error_ind, Pfloat* def_value, Pint_list** pets,
                       Plimit* echo_area, Pval_data** val_data) {
  defaultValuator(ws_type, val_num, store, error_ind, def_value, pets, echo_area, val_data);
}
void pinq_def_choice_data3(Pint ws_type, Pint choice_num, Pstore store, Pint* error_ind, Pint* max_choices,
                           Pint_list** pets, Plimit3* echo_vol, Pchoice_data3** choice_data) {
  defaultChoice(ws_type, choice_num, store, error_ind, max_choices, pets, echo_vol, choice_data);
}
void pinq_def_choice_data(Pint ws_type, Pint choice_num, Pstore store, Pint* error_ind, Pint* max_choices,
                          Pint_list** pets, Plimit* echo_area, Pchoice_data** choice_data) {
  defaultChoice(ws_type, choice_num, store, error_ind, max_choices, pets, echo_area, choice_data);
}
void pinq_def_pick_data3(Pint ws_type, Pint pick_num, Pstore store, Pint* error_ind, Pint_list** pets,
                         Plimit3* echo_vol, Ppick_data3** pick_data) {
  defaultPick(ws_type, pick_num, store, error_ind, pets, echo_vol, pick_data);
}
void pinq_def_pick_data(Pint ws_type, Pint pick_num, Pstore store, Pint* error_ind, Pint_list** pets, Plimit* echo_area,
                        Ppick_data** pick_data) {
  defaultPick(ws_type, pick_num, store, error_ind, pets, echo_area, pick_data);
}
void pinq_def_string_data3(Pint ws_type, Pint string_num, Pstore store, Pint* error_ind, Pint* max_buf_size,
                           Pint_list** pets, Plimit3* echo_vol, Pstring_data3** string_data) {
  defaultString(ws_type, string_num, store, error_ind, max_buf_size, pets, echo_vol, string_data);
}
void pinq_def_string_data(Pint ws_type, Pint string_num, Pstore store, Pint* error_ind, Pint* max_buf_size,
                          Pint_list** pets, Plimit* echo_area, Pstring_data** string_data) {
  defaultString(ws_type, string_num, store, error_ind, max_buf_size, pets, echo_area, string_data);
}

}  // extern "C"

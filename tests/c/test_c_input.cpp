// The C binding's input functions over an offscreen VTK workstation, the operator's actions
// injected through the C++ session: the binding's types, the application-memory conventions
// (stroke points, pick path cut to depth, strings), and each error with its number, its
// function identifier and nothing changed.
#include <phigs/phigs.h>

#include "session.hpp"

#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#ifdef PHIGS_C_WITH_VTK

namespace {

using phigs::InputClass;
using A = phigs::OperatorAction;

struct Reported {
  Pint error;
  Pint function;
};
std::vector<Reported> reported;
void recordError(Pint error, Pint function, const char*) { reported.push_back({error, function}); }

constexpr phigs::WorkstationId WS{1};

class CInput : public ::testing::Test {
 protected:
  void SetUp() override {
    reported.clear();
    pset_err_hand(recordError, nullptr);
    popen_phigs(nullptr, PDEF_MEM_SIZE);
    popen_ws(1, nullptr, PHIGS_WS_TYPE_OFFSCREEN);
    ASSERT_TRUE(reported.empty());
  }
  void TearDown() override {
    for (phigs::WorkstationId ws : ph().inquireOpenWorkstations()) pclose_ws(phigs::toInt(ws));
    pclose_phigs();
    pset_err_hand(nullptr, nullptr);
  }
  static phigs::Phigs& ph() { return *phigs::c::session(); }
  static void operatorDoes(std::vector<A> actions) { ph().scheduleOperatorActions(WS, std::move(actions)); }
  static phigs::InputDeviceState state(InputClass c) { return ph().inquireInputDeviceState(WS, c, 1).value; }
  /// A pickable red square (name 1, pick id 4) in the middle, in structure 1 under structure 2.
  static void pickableNetwork() {
    popen_struct(1);
    Pint names[] = {1};
    Pint_list set{1, names};
    padd_names_set(&set);
    pset_pick_id(4);
    Ppoint corners[] = {{0.4f, 0.4f}, {0.6f, 0.4f}, {0.6f, 0.6f}, {0.4f, 0.6f}};
    Ppoint_list area{4, corners};
    pset_int_style(PSTYLE_SOLID);
    pfill_area(&area);
    pclose_struct();
    popen_struct(2);
    pset_pick_id(9);
    pexec_struct(1);
    pclose_struct();
    ppost_struct(1, 2, 0.5f);
    Pfilter filter{set, {0, nullptr}};
    pset_pick_filter(1, 1, &filter);
    pupd_ws(1, PFLAG_PERFORM);
  }
};

}  // namespace

TEST(CInputTypes, TheEnumerationsHaveTheBindingsValues) {
  static_assert(std::is_same_v<decltype(Ppick_path{}.path_list), Ppick_path_elem*>);
  EXPECT_EQ(static_cast<int>(PIN_STATUS_NONE), 0);
  EXPECT_EQ(static_cast<int>(PIN_STATUS_OK), 1);
  EXPECT_EQ(static_cast<int>(PIN_STATUS_NO_IN), 2);
  EXPECT_EQ(static_cast<int>(PIN_LOC), 1);
  EXPECT_EQ(static_cast<int>(PIN_PICK), 5);
  EXPECT_EQ(static_cast<int>(PIN_STRING), 6);
  EXPECT_EQ(static_cast<int>(POP_EVENT), 2);
  EXPECT_EQ(static_cast<int>(PSWITCH_ECHO), 1);
  EXPECT_EQ(static_cast<int>(PPRI_LOWER), 1);
  EXPECT_EQ(offsetof(Ppick_path_elem, elem_pos), 2 * sizeof(Pint));
  EXPECT_EQ(offsetof(Ploc3, position), sizeof(Pint));
}

TEST_F(CInput, RequestPickFillsTheApplicationsPathCutToDepth) {
  pickableNetwork();
  operatorDoes({A::at(InputClass::Pick, 0.5, 0.5), A::trigger(InputClass::Pick)});
  Ppick_path_elem elements[4]{};
  Ppick_path path{0, elements};
  Pin_status status = PIN_STATUS_NO_IN;
  preq_pick(1, 1, 4, &status, &path);
  EXPECT_EQ(status, PIN_STATUS_OK);
  ASSERT_EQ(path.depth, 2);
  EXPECT_EQ(elements[0].struct_id, 2);
  EXPECT_EQ(elements[0].pick_id, 9);
  EXPECT_EQ(elements[0].elem_pos, 2);
  EXPECT_EQ(elements[1].struct_id, 1);
  EXPECT_EQ(elements[1].elem_pos, 4);
  // BOTTOM_FIRST, cut to one element: the primitive's level only.
  pinit_pick3(1, 1, PIN_STATUS_NONE, nullptr, 1, nullptr, nullptr, PORDER_BOTTOM_FIRST);
  EXPECT_EQ(reported.size(), 1u);  // a NULL echo volume
  EXPECT_EQ(reported.back().error, PHIGS_ERR_BAD_LIST);
  Plimit3 volume{0, 1, 0, 1, 0, 1};
  pinit_pick3(1, 1, PIN_STATUS_NONE, nullptr, 1, &volume, nullptr, PORDER_BOTTOM_FIRST);
  operatorDoes({A::at(InputClass::Pick, 0.5, 0.5), A::trigger(InputClass::Pick)});
  preq_pick(1, 1, 1, &status, &path);
  ASSERT_EQ(path.depth, 1);
  EXPECT_EQ(elements[0].struct_id, 1);
  // Over nothing: NONE; no operator left: NO_IN.
  operatorDoes({A::at(InputClass::Pick, 0.1, 0.1), A::trigger(InputClass::Pick)});
  preq_pick(1, 1, 4, &status, &path);
  EXPECT_EQ(status, PIN_STATUS_NONE);
  EXPECT_EQ(path.depth, 0);
  preq_pick(1, 1, 4, &status, &path);
  EXPECT_EQ(status, PIN_STATUS_NO_IN);
  EXPECT_EQ(reported.size(), 1u);
}

TEST_F(CInput, LocatorStrokeValuatorChoiceAndStringRequests) {
  operatorDoes({A::at(InputClass::Locator, 0.25, 0.75), A::trigger(InputClass::Locator)});
  Pin_status status{};
  Pint view = -1;
  Ppoint3 at{};
  preq_loc3(1, 1, &status, &view, &at);
  EXPECT_EQ(status, PIN_STATUS_OK);
  EXPECT_EQ(view, 0);
  EXPECT_NEAR(at.x, 0.25, 1e-6);
  EXPECT_NEAR(at.y, 0.75, 1e-6);

  Plimit3 volume{0, 1, 0, 1, 0, 1};
  Pstroke_data3 record{};
  record.buffer_size = 3;
  pinit_stroke3(1, 1, 0, nullptr, 1, &volume, &record);
  EXPECT_EQ(reported.back().error, PHIGS_ERR_BAD_LIST);  // the initial stroke is required
  Ppoint_list3 none{0, nullptr};
  pinit_stroke3(1, 1, 0, &none, 1, &volume, &record);
  operatorDoes({A::at(InputClass::Stroke, 0.1, 0.1), A::at(InputClass::Stroke, 0.2, 0.2),
                A::at(InputClass::Stroke, 0.3, 0.3), A::at(InputClass::Stroke, 0.4, 0.4),
                A::trigger(InputClass::Stroke)});
  Ppoint3 room[3]{};
  Ppoint_list3 stroke{0, room};
  preq_stroke3(1, 1, &status, &view, &stroke);
  ASSERT_EQ(stroke.num_points, 3);  // the buffer size
  EXPECT_NEAR(room[2].x, 0.3, 1e-6);

  Pval_data3 range{};
  range.low = -1;
  range.high = 1;
  pinit_val3(1, 1, 0, 1, &volume, &range);
  operatorDoes({A::valuator(0.5), A::trigger(InputClass::Valuator)});
  Pfloat value = 0;
  preq_val(1, 1, &status, &value);
  EXPECT_EQ(value, 0.5f);

  operatorDoes({A::choose(7), A::trigger(InputClass::Choice)});
  Pint choice = 0;
  preq_choice(1, 1, &status, &choice);
  EXPECT_EQ(status, PIN_STATUS_OK);
  EXPECT_EQ(choice, 7);

  Pstring_data text{};
  text.buffer_size = 8;
  Plimit area{0, 1, 0, 1};
  pinit_string(1, 1, "", 1, &area, &text);
  operatorDoes({A::type("PHIGS"), A::trigger(InputClass::String)});
  char buffer[9] = "xxxxxxxx";
  preq_string(1, 1, &status, buffer);
  EXPECT_STREQ(buffer, "PHIGS");
  EXPECT_EQ(reported.size(), 1u);
}

TEST_F(CInput, EventModeAwaitGetFlushAndTheQueueOverflow) {
  pset_choice_mode(1, 1, POP_EVENT, PSWITCH_ECHO);
  pset_val_mode(1, 1, POP_EVENT, PSWITCH_NO_ECHO);
  for (int i = 1; i <= 3; ++i) {
    ph().performOperatorAction(WS, A::choose(i));
    ph().performOperatorAction(WS, A::trigger(InputClass::Choice));
    ph().performOperatorAction(WS, A::valuator(0.25 * i));
    ph().performOperatorAction(WS, A::trigger(InputClass::Valuator));
  }
  pflush_events(1, PIN_VAL, 1);
  Pint ws = 0, device = 0;
  Pin_class cls = PIN_NONE;
  pawait_event(0, &ws, &cls, &device);
  EXPECT_EQ(ws, 1);
  EXPECT_EQ(cls, PIN_CHOICE);
  EXPECT_EQ(device, 1);
  Pin_status status{};
  Pint choice = 0;
  pget_choice(&status, &choice);
  EXPECT_EQ(choice, 1);
  Pfloat value = -1;
  pget_val(&value);  // the current report is a choice: 259
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 259);
  EXPECT_EQ(reported[0].function, Pfn_get_val);
  EXPECT_EQ(value, -1);
  pawait_event(0, &ws, &cls, &device);
  pawait_event(0, &ws, &cls, &device);
  pawait_event(0, &ws, &cls, &device);
  EXPECT_EQ(cls, PIN_NONE);  // the valuator reports were flushed

  Pint error = 0;
  pinq_in_overf(&error, &ws, &cls, &device);
  EXPECT_EQ(error, 257);
  for (int i = 0; i <= 100; ++i) ph().performOperatorAction(WS, A::trigger(InputClass::Choice));
  pawait_event(0, &ws, &cls, &device);
  EXPECT_EQ(reported.back().error, 256);  // a warning: the event is still returned
  EXPECT_EQ(reported.back().function, Pfn_await_event);
  EXPECT_EQ(cls, PIN_CHOICE);
  ws = cls = PIN_NONE;
  pinq_in_overf(&error, &ws, &cls, &device);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(ws, 1);
  EXPECT_EQ(cls, PIN_CHOICE);
}

TEST_F(CInput, ErrorsHaveTheirNumbersAndFunctionsAndChangeNothing) {
  const auto valuator = state(InputClass::Valuator);
  Plimit3 volume{0, 1, 0, 1, 0, 1};
  Pval_data3 range{};
  range.low = 1;
  range.high = 1;
  pinit_val3(1, 1, 1, 1, &volume, &range);                      // 260
  pinit_val3(7, 1, 1, 1, &volume, &range);                      // 54
  pinit_val3(1, 2, 1, 1, &volume, &range);                      // 250
  pset_val_mode(1, 1, static_cast<Pop_mode>(9), PSWITCH_ECHO);  // 2202
  Pfloat value = 0;
  psample_val(1, 1, &value);                                                                    // 252: REQUEST mode
  pinit_pick3(1, 1, PIN_STATUS_OK, nullptr, 1, &volume, nullptr, static_cast<Ppath_order>(4));  // 2202
  pset_view_tran_in_pri(1, -1, 0, PPRI_HIGHER);                                                 // 114
  const std::vector<std::pair<Pint, Pint>> expected{
      {260, Pfn_init_val3},  {54, Pfn_init_val3},    {250, Pfn_init_val3},           {2202, Pfn_set_val_mode},
      {252, Pfn_sample_val}, {2202, Pfn_init_pick3}, {114, Pfn_set_view_tran_in_pri}};
  ASSERT_EQ(reported.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(reported[i].error, expected[i].first) << i;
    EXPECT_EQ(reported[i].function, expected[i].second) << i;
  }
  const auto after = state(InputClass::Valuator);
  EXPECT_EQ(after.mode, valuator.mode);
  EXPECT_EQ(after.data, valuator.data);
  EXPECT_EQ(after.initial, valuator.initial);
}

TEST_F(CInput, ARequestWithNowhereToPutItsResultDoesNotWaitForTheOperator) {
  operatorDoes({A::choose(2), A::trigger(InputClass::Choice)});
  Pin_status status{};
  preq_choice(1, 1, &status, nullptr);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[0].function, Pfn_req_choice);
  Pint choice = 0;
  preq_choice(1, 1, &status, &choice);  // the scheduled actions are still there
  EXPECT_EQ(choice, 2);
  preq_choice(1, 5, &status, nullptr);  // no such device: 250 comes before the pointer check
  EXPECT_EQ(reported.back().error, 250);
}

TEST_F(CInput, DeviceStateInquiriesReturnWhatInitializeAndSetModeSet) {
  Pstore store = nullptr;
  Pint error = -1;
  pcreate_store(&error, &store);
  ASSERT_EQ(error, 0);
  Pop_mode mode{};
  Pecho_switch echo{};
  Pint pet = 0, view = -1;

  // Locator: initialized in 3D, inquired in 3D and 2D (the echo area is the volume's x and y).
  Plimit3 volume{0.1f, 0.9f, 0.2f, 0.8f, 0.25f, 0.75f};
  Ppoint3 at{0.5f, 0.25f, 0.125f};
  pinit_loc3(1, 1, 0, &at, 3, &volume, nullptr);  // prompt/echo type 3: warning 253, type 1 kept
  EXPECT_EQ(reported.back().error, 253);
  pset_loc_mode(1, 1, POP_SAMPLE, PSWITCH_NO_ECHO);
  Ppoint3 at3{};
  Plimit3 vol3{};
  Ploc_data3* loc3 = nullptr;
  pinq_loc_st3(1, 1, PINQ_SET, store, &error, &mode, &echo, &view, &at3, &pet, &vol3, &loc3);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(mode, POP_SAMPLE);
  EXPECT_EQ(echo, PSWITCH_NO_ECHO);
  EXPECT_EQ(view, 0);
  EXPECT_EQ(pet, 1);
  EXPECT_FLOAT_EQ(at3.z, 0.125f);
  EXPECT_FLOAT_EQ(vol3.z_min, 0.25f);
  EXPECT_FLOAT_EQ(vol3.x_max, 0.9f);
  EXPECT_NE(loc3, nullptr);
  Ppoint at2{};
  Plimit area{};
  Ploc_data* loc2 = nullptr;
  pinq_loc_st(1, 1, PINQ_REALIZED, store, &error, &mode, &echo, &view, &at2, &pet, &area, &loc2);
  EXPECT_EQ(error, 0);
  EXPECT_FLOAT_EQ(at2.y, 0.25f);
  EXPECT_FLOAT_EQ(area.y_min, 0.2f);
  EXPECT_NE(loc2, nullptr);

  // Stroke: the initial points, the buffer size and the editing position after them.
  Ppoint3 points[2]{{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}};
  Ppoint_list3 initial{2, points};
  Pstroke_data3 strokeRecord{};
  strokeRecord.buffer_size = 5;
  pinit_stroke3(1, 1, 0, &initial, 1, &volume, &strokeRecord);
  Ppoint_list3* stroke3 = nullptr;
  Pstroke_data3* strokeData3 = nullptr;
  pinq_stroke_st3(1, 1, PINQ_SET, store, &error, &mode, &echo, &view, &stroke3, &pet, &vol3, &strokeData3);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(mode, POP_REQ);
  EXPECT_EQ(echo, PSWITCH_ECHO);
  ASSERT_NE(stroke3, nullptr);
  ASSERT_EQ(stroke3->num_points, 2);
  EXPECT_FLOAT_EQ(stroke3->points[1].z, 0.6f);
  ASSERT_NE(strokeData3, nullptr);
  EXPECT_EQ(strokeData3->buffer_size, 5);
  EXPECT_EQ(strokeData3->init_pos, 3);
  EXPECT_EQ(strokeData3->time_interval, 0.0f);
  Ppoint_list* stroke2 = nullptr;
  Pstroke_data* strokeData2 = nullptr;
  pinq_stroke_st(1, 1, PINQ_REALIZED, store, &error, &mode, &echo, &view, &stroke2, &pet, &area, &strokeData2);
  ASSERT_NE(stroke2, nullptr);
  ASSERT_EQ(stroke2->num_points, 2);
  EXPECT_FLOAT_EQ(stroke2->points[0].y, 0.2f);
  EXPECT_EQ(strokeData2->buffer_size, 5);

  // Valuator: the initial value and the range.
  Pval_data3 range{};
  range.low = -2;
  range.high = 4;
  pinit_val3(1, 1, 3, 1, &volume, &range);
  Pfloat value = 0;
  Pval_data3* val3 = nullptr;
  pinq_val_st3(1, 1, store, &error, &mode, &echo, &value, &pet, &vol3, &val3);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(value, 3.0f);
  ASSERT_NE(val3, nullptr);
  EXPECT_EQ(val3->low, -2.0f);
  EXPECT_EQ(val3->high, 4.0f);
  Pval_data* val2 = nullptr;
  pinq_val_st(1, 1, store, &error, &mode, &echo, &value, &pet, &area, &val2);
  EXPECT_EQ(val2->high, 4.0f);

  // Choice: status and alternative.
  Plimit echoArea{0.5f, 1, 0, 0.5f};
  pinit_choice(1, 1, PIN_STATUS_OK, 4, 1, &echoArea, nullptr);
  pset_choice_mode(1, 1, POP_EVENT, PSWITCH_ECHO);
  Pin_status status = PIN_STATUS_NO_IN;
  Pint choice = 0;
  Pchoice_data3* choice3 = nullptr;
  pinq_choice_st3(1, 1, store, &error, &mode, &echo, &status, &choice, &pet, &vol3, &choice3);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(mode, POP_EVENT);
  EXPECT_EQ(status, PIN_STATUS_OK);
  EXPECT_EQ(choice, 4);
  EXPECT_FLOAT_EQ(vol3.x_min, 0.5f);  // the 2D echo area with z [0, 1]
  EXPECT_FLOAT_EQ(vol3.z_max, 1.0f);
  Pchoice_data* choice2 = nullptr;
  pinq_choice_st(1, 1, store, &error, &mode, &echo, &status, &choice, &pet, &area, &choice2);
  EXPECT_FLOAT_EQ(area.y_max, 0.5f);
  EXPECT_NE(choice2, nullptr);

  // Pick: the initial path, the path order and the workstation's pick filter.
  pickableNetwork();
  Ppick_path_elem elements[2]{{2, 9, 2}, {1, 4, 4}};
  Ppick_path path{2, elements};
  pinit_pick3(1, 1, PIN_STATUS_OK, &path, 1, &volume, nullptr, PORDER_BOTTOM_FIRST);
  Pfilter* filter = nullptr;
  Ppick_path* pick = nullptr;
  Ppick_data3* pick3 = nullptr;
  Ppath_order order = PORDER_TOP_FIRST;
  pinq_pick_st3(1, 1, PINQ_SET, store, &error, &mode, &echo, &filter, &status, &pick, &pet, &vol3, &pick3, &order);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(order, PORDER_BOTTOM_FIRST);
  EXPECT_EQ(status, PIN_STATUS_OK);
  ASSERT_NE(pick, nullptr);
  ASSERT_EQ(pick->depth, 2);
  EXPECT_EQ(pick->path_list[1].struct_id, 1);
  EXPECT_EQ(pick->path_list[0].pick_id, 9);
  ASSERT_NE(filter, nullptr);
  ASSERT_EQ(filter->incl_set.num_ints, 1);
  EXPECT_EQ(filter->incl_set.ints[0], 1);
  EXPECT_EQ(filter->excl_set.num_ints, 0);
  EXPECT_NE(pick3, nullptr);
  Ppick_data* pick2 = nullptr;
  pinq_pick_st(1, 1, PINQ_REALIZED, store, &error, &mode, &echo, &filter, &status, &pick, &pet, &area, &pick2, &order);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(pick->depth, 2);

  // String: the initial text and the buffer size.
  Pstring_data3 text{};
  text.buffer_size = 12;
  pinit_string3(1, 1, "initial", 1, &volume, &text);
  char* initialText = nullptr;
  Pstring_data3* string3 = nullptr;
  pinq_string_st3(1, 1, store, &error, &mode, &echo, &initialText, &pet, &vol3, &string3);
  EXPECT_EQ(error, 0);
  ASSERT_NE(initialText, nullptr);
  EXPECT_STREQ(initialText, "initial");
  EXPECT_EQ(string3->buffer_size, 12);
  EXPECT_EQ(string3->init_pos, 1);
  Pstring_data* string2 = nullptr;
  pinq_string_st(1, 1, store, &error, &mode, &echo, &initialText, &pet, &area, &string2);
  EXPECT_STREQ(initialText, "initial");
  EXPECT_EQ(string2->buffer_size, 12);
  EXPECT_EQ(reported.size(), 1u);  // only the warning 253
  pdel_store(store);
}

TEST_F(CInput, DeviceStateInquiryErrorsHaveTheirNumbersAndChangeNothing) {
  Pstore store = nullptr;
  Pint error = -1;
  pcreate_store(&error, &store);
  Pop_mode mode = static_cast<Pop_mode>(7);
  Pecho_switch echo = static_cast<Pecho_switch>(7);
  Pint pet = -7, view = -7;
  Ppoint3 at{-7, -7, -7};
  Plimit3 volume{-7, -7, -7, -7, -7, -7};
  Ploc_data3* data = nullptr;
  const auto unchanged = [&] {
    EXPECT_EQ(static_cast<int>(mode), 7);
    EXPECT_EQ(static_cast<int>(echo), 7);
    EXPECT_EQ(pet, -7);
    EXPECT_EQ(view, -7);
    EXPECT_EQ(at.x, -7.0f);
    EXPECT_EQ(volume.x_min, -7.0f);
    EXPECT_EQ(data, nullptr);
  };
  const auto inquire = [&](Pint ws, Pint device, Pinq_type type, Pstore s) {
    error = -1;
    pinq_loc_st3(ws, device, type, s, &error, &mode, &echo, &view, &at, &pet, &volume, &data);
    return error;
  };
  EXPECT_EQ(inquire(7, 1, PINQ_SET, store), 54);
  EXPECT_EQ(inquire(1, 2, PINQ_SET, store), 250);
  EXPECT_EQ(inquire(1, 1, static_cast<Pinq_type>(5), store), 2202);
  EXPECT_EQ(inquire(1, 1, PINQ_SET, reinterpret_cast<Pstore>(std::uintptr_t{999})), 2203);
  unchanged();
  popen_ws(2, nullptr, PHIGS_WS_TYPE_TRACE);
  EXPECT_EQ(inquire(2, 1, PINQ_SET, store), 61);  // the trace workstation has no input devices
  unchanged();
  Pfloat value = -7;
  Pval_data3* valData = nullptr;
  pinq_val_st3(1, 3, store, &error, &mode, &echo, &value, &pet, &volume, &valData);
  EXPECT_EQ(error, 250);
  char* text = nullptr;
  pinq_string_st(2, 1, store, &error, &mode, &echo, &text, &pet, nullptr, nullptr);
  EXPECT_EQ(error, 61);
  Pfilter* filter = nullptr;
  Ppick_path* path = nullptr;
  pinq_pick_st(1, 1, static_cast<Pinq_type>(-1), store, &error, &mode, &echo, &filter, nullptr, &path, &pet, nullptr,
               nullptr, nullptr);
  EXPECT_EQ(error, 2202);
  EXPECT_EQ(value, -7.0f);
  EXPECT_EQ(valData, nullptr);
  EXPECT_EQ(text, nullptr);
  EXPECT_EQ(filter, nullptr);
  EXPECT_EQ(path, nullptr);
  unchanged();
  // Inquiries do not call the error handler.
  EXPECT_TRUE(reported.empty());
  pclose_ws(1);
  pclose_ws(2);
  EXPECT_EQ(inquire(1, 1, PINQ_SET, store), 3);  // no workstation open
  pclose_phigs();
  EXPECT_EQ(inquire(1, 1, PINQ_SET, store), 2);  // PHIGS closed
  unchanged();
  pdel_store(store);
  popen_phigs(nullptr, PDEF_MEM_SIZE);  // for TearDown
}

// ---- INQUIRE DEFAULT ... DEVICE DATA

TEST_F(CInput, DefaultDeviceDataIsTheStateADeviceStartsIn) {
  Pint error = -1;
  Pstore store = nullptr, states = nullptr;
  pcreate_store(&error, &store);
  pcreate_store(&error, &states);
  Pint_list* pets = nullptr;
  Plimit3 volume{};
  Ppoint3 position{9, 9, 9};
  Ploc_data3* loc = nullptr;
  pinq_def_loc_data3(PHIGS_WS_TYPE_OFFSCREEN, 1, store, &error, &position, &pets, &volume, &loc);
  ASSERT_EQ(error, 0);
  ASSERT_NE(pets, nullptr);
  ASSERT_EQ(pets->num_ints, 1);
  EXPECT_EQ(pets->ints[0], 1);
  EXPECT_NE(loc, nullptr);
  // The open workstation's locator, never initialized, is in that state.
  Pop_mode mode{};
  Pecho_switch echo{};
  Pint view = -1, pet = 0;
  Ppoint3 initial{};
  Plimit3 stateVolume{};
  Ploc_data3* stateData = nullptr;
  pinq_loc_st3(1, 1, PINQ_SET, states, &error, &mode, &echo, &view, &initial, &pet, &stateVolume, &stateData);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(position.x, initial.x);
  EXPECT_EQ(position.y, initial.y);
  EXPECT_EQ(position.z, initial.z);
  EXPECT_EQ(volume.x_max, stateVolume.x_max);
  EXPECT_EQ(volume.z_max, stateVolume.z_max);
  EXPECT_EQ(pet, pets->ints[0]);

  Pint maxBuffer = 0;
  Pstroke_data3* stroke = nullptr;
  pinq_def_stroke_data3(PHIGS_WS_TYPE_OFFSCREEN, 1, store, &error, &maxBuffer, &pets, &volume, &stroke);
  ASSERT_EQ(error, 0);
  ASSERT_NE(stroke, nullptr);
  EXPECT_EQ(stroke->buffer_size, state(InputClass::Stroke).data.bufferSize);
  EXPECT_EQ(stroke->init_pos, 1);
  // The largest buffer is one INITIALIZE STROKE takes.
  Pstroke_data3 big = *stroke;
  big.buffer_size = maxBuffer;
  const Ppoint_list3 none{0, nullptr};
  const Plimit3 unit{0, 1, 0, 1, 0, 1};
  pinit_stroke3(1, 1, 0, &none, 1, &unit, &big);
  EXPECT_TRUE(reported.empty());
  EXPECT_EQ(state(InputClass::Stroke).data.bufferSize, maxBuffer);

  Pfloat value = -1;
  Pval_data* val = nullptr;
  Plimit area{};
  pinq_def_val_data(PHIGS_WS_TYPE_OFFSCREEN, 1, store, &error, &value, &pets, &area, &val);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(value, static_cast<Pfloat>(std::get<double>(state(InputClass::Valuator).initial)));
  EXPECT_EQ(val->low, 0.0f);
  EXPECT_EQ(val->high, 1.0f);

  Pint maxChoices = 0;
  Pchoice_data3* choice = nullptr;
  pinq_def_choice_data3(PHIGS_WS_TYPE_OFFSCREEN, 1, store, &error, &maxChoices, &pets, &volume, &choice);
  ASSERT_EQ(error, 0);
  pinit_choice3(1, 1, PIN_STATUS_OK, maxChoices, 1, &unit, choice);
  EXPECT_TRUE(reported.empty());
  pinit_choice3(1, 1, PIN_STATUS_OK, maxChoices + 1, 1, &unit, choice);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 261);  // one more alternative than the device has
  reported.clear();

  Ppick_data* pick = nullptr;
  pinq_def_pick_data(PHIGS_WS_TYPE_OFFSCREEN, 1, store, &error, &pets, &area, &pick);
  EXPECT_EQ(error, 0);
  Pstring_data3* string = nullptr;
  pinq_def_string_data3(PHIGS_WS_TYPE_OFFSCREEN, 1, store, &error, &maxBuffer, &pets, &volume, &string);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(string->buffer_size, state(InputClass::String).data.bufferSize);

  // The errors: a device the type does not have, a type without input, a type that does not
  // exist, a store pcreate_store did not make; none calls the handler.
  pinq_def_loc_data3(PHIGS_WS_TYPE_OFFSCREEN, 2, store, &error, &position, &pets, &volume, &loc);
  EXPECT_EQ(error, 250);
  pinq_def_loc_data3(PHIGS_WS_TYPE_TRACE, 1, store, &error, &position, &pets, &volume, &loc);
  EXPECT_EQ(error, 61);
  pinq_def_loc_data3(4242, 1, store, &error, &position, &pets, &volume, &loc);
  EXPECT_EQ(error, 52);
  pinq_def_loc_data3(PHIGS_WS_TYPE_OFFSCREEN, 1, nullptr, &error, &position, &pets, &volume, &loc);
  EXPECT_EQ(error, 2203);
  EXPECT_TRUE(reported.empty());
  pdel_store(store);
  pdel_store(states);
}

#endif  // PHIGS_C_WITH_VTK

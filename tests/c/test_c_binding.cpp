// The ISO C binding called from C++: layouts, the matrix convention, errors through the
// handler (state unchanged), stores, the list conventions, and no exception crossing.
#include <phigs/phigs.h>

#include "session.hpp"

#include <phigs/phigs.hpp>
#include <phigs/trace.hpp>
#ifdef PHIGS_C_WITH_VTK
#include <phigs/vtk/workstation.hpp>
#endif

#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

struct Reported {
  Pint error;
  Pint function;
};
std::vector<Reported> reported;

void recordError(Pint error, Pint function, const char*) { reported.push_back({error, function}); }

class CBinding : public ::testing::Test {
 protected:
  void SetUp() override {
    reported.clear();
    pset_err_hand(recordError, nullptr);
    popen_phigs(nullptr, PDEF_MEM_SIZE);
    ASSERT_NE(phigs::c::session(), nullptr);
  }
  void TearDown() override {
    Pstruct_st st;
    pinq_struct_st(&st);
    if (st == PSTRUCT_ST_STOP) pclose_struct();
    for (phigs::WorkstationId ws : phigs::c::session()->inquireOpenWorkstations()) pclose_ws(phigs::toInt(ws));
    pclose_phigs();
    pset_err_hand(nullptr, nullptr);
  }
  static phigs::Phigs& ph() { return *phigs::c::session(); }
  static const phigs::Structure& structure(int id) { return *ph().store().find(phigs::StructureId{id}); }
};

Ppoint3 p3(float x, float y, float z) { return {x, y, z}; }

TEST(CBindingTypes, LayoutsAreTheBindingsFloatsAndInts) {
  static_assert(std::is_same_v<Pint, int>);
  static_assert(std::is_same_v<Pfloat, float>);
  static_assert(std::is_same_v<Pstore, void*>);
  EXPECT_EQ(sizeof(Pmatrix3), 16 * sizeof(float));
  EXPECT_EQ(sizeof(Pmatrix), 9 * sizeof(float));
  EXPECT_EQ(sizeof(Ppoint3), 3 * sizeof(float));
  EXPECT_EQ(sizeof(Ppoint), 2 * sizeof(float));
  EXPECT_EQ(sizeof(Pvec3), 3 * sizeof(float));
  EXPECT_EQ(offsetof(Ppoint3, z), 2 * sizeof(float));
  EXPECT_EQ(offsetof(Pvec3, delta_z), 2 * sizeof(float));
  EXPECT_EQ(offsetof(Ppoint_list3, points), sizeof(void*));  // count, then the pointer
  EXPECT_EQ(offsetof(Pelem_ref, elem_pos), sizeof(int));
  EXPECT_EQ(offsetof(Plimit3, z_max), 5 * sizeof(float));
  EXPECT_EQ(static_cast<int>(PTYPE_PRECONCAT), 0);
  EXPECT_EQ(static_cast<int>(PTYPE_POSTCONCAT), 1);
  EXPECT_EQ(static_cast<int>(PTYPE_REPLACE), 2);
  EXPECT_EQ(static_cast<int>(PELEM_POLYLINE3), 2);
  EXPECT_EQ(static_cast<int>(PELEM_LOCAL_MODEL_TRAN3), 57);
  EXPECT_EQ(static_cast<int>(PELEM_EXEC_STRUCT), 66);
  EXPECT_EQ(static_cast<int>(PELEM_PICK_ID), 70);
  EXPECT_EQ(phigs_ws_type_x_tool, PHIGS_WS_TYPE_WINDOW);
  EXPECT_EQ(phigs_ws_type_x_drawable, PHIGS_WS_TYPE_WINDOW);
}

TEST(CBindingMatrix, Pmatrix3IsRowColumnWithColumnVectors) {
  Pint error = -1;
  Pmatrix3 m;
  const Pvec3 shift{1, 2, 3};
  ptranslate3(&shift, &error, m);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(m[0][3], 1.0f);
  EXPECT_EQ(m[1][3], 2.0f);
  EXPECT_EQ(m[2][3], 3.0f);
  EXPECT_EQ(m[3][0], 0.0f);
  EXPECT_EQ(m[3][3], 1.0f);
  const Ppoint3 origin{0, 0, 0};
  Ppoint3 moved{};
  ptran_point3(&origin, m, &error, &moved);  // p' = M.p
  EXPECT_EQ(error, 0);
  EXPECT_FLOAT_EQ(moved.x, 1);
  EXPECT_FLOAT_EQ(moved.y, 2);
  EXPECT_FLOAT_EQ(moved.z, 3);
}

TEST(CBindingMatrix, ComposeAppliesTheSecondMatrixFirst) {
  Pint error = -1;
  Pmatrix3 t, r, tr;
  const Pvec3 shift{1, 0, 0};
  ptranslate3(&shift, &error, t);
  protate_z(static_cast<Pfloat>(3.14159265358979 / 2), &error, r);
  pcompose_matrix3(t, r, &error, tr);  // T.R: rotate, then translate
  const Ppoint3 x{1, 0, 0};
  Ppoint3 out{};
  ptran_point3(&x, tr, &error, &out);
  EXPECT_EQ(error, 0);
  EXPECT_NEAR(out.x, 1, 1e-6);
  EXPECT_NEAR(out.y, 1, 1e-6);
}

TEST(CBindingMatrix, TransformPointAtInfinityIsErrorMinus101) {
  Pmatrix3 m = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}};
  const Ppoint3 p{1, 1, 1};
  Ppoint3 out{7, 7, 7};
  Pint error = 0;
  ptran_point3(&p, m, &error, &out);
  EXPECT_EQ(error, -101);
  EXPECT_EQ(out.x, 7.0f);  // unchanged
}

TEST(CBindingMatrix, MissingArgumentsAreMinus200NotACrash) {
  Pint error = 0;
  Pmatrix3 m;
  ptranslate3(nullptr, &error, m);
  EXPECT_EQ(error, PHIGS_ERR_BAD_LIST);
  error = 0;
  const Ppoint3 p{0, 0, 0};
  ptran_point3(&p, m, &error, nullptr);
  EXPECT_EQ(error, PHIGS_ERR_BAD_LIST);
  error = 0;
  peval_view_map_matrix3(nullptr, &error, m);
  EXPECT_EQ(error, PHIGS_ERR_BAD_LIST);
}

TEST(CBindingMatrix, ViewOrientationErrorsAreReturnedNotReported) {
  reported.clear();
  const Ppoint3 vrp{0, 0, 0};
  const Pvec3 zero{0, 0, 0}, up{0, 1, 0};
  Pmatrix3 m;
  Pint error = 0;
  peval_view_ori_matrix3(&vrp, &zero, &up, &error, m);
  EXPECT_EQ(error, 159);
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, LocalTransformationReachesTheStoreRowForRow) {
  Pmatrix3 m = {{1, 0, 0, 5}, {0, 1, 0, 6}, {0, 0, 1, 7}, {0, 0, 0, 1}};
  popen_struct(1);
  pset_local_tran3(m, PTYPE_POSTCONCAT);
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  const auto& e = std::get<phigs::SetLocalTransformation3>(structure(1).elements().at(0));
  EXPECT_EQ(phigs::entry(e.matrix, 0, 3), 5.0);
  EXPECT_EQ(phigs::entry(e.matrix, 2, 3), 7.0);
  EXPECT_EQ(e.compose, phigs::ComposeType::Postconcatenate);
}

TEST_F(CBinding, OpenStructureWhileOneIsOpenReportsSixAndChangesNothing) {
  popen_struct(1);
  plabel(10);
  pset_elem_ptr(0);
  popen_struct(2);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 6);
  EXPECT_EQ(reported[0].function, Pfn_open_struct);
  Pint error = -1, id = 0, ep = -1;
  Popen_struct_status status;
  pinq_open_struct(&error, &status, &id);
  EXPECT_EQ(status, PSTRUCT_OPEN);
  EXPECT_EQ(id, 1);
  pinq_elem_ptr(&error, &ep);
  EXPECT_EQ(ep, 0);
  Pstruct_status exists;
  pinq_struct_status(2, &error, &exists);
  EXPECT_EQ(exists, PSTRUCT_STATUS_NON_EXISTENT);
  Pstruct_st st;
  pinq_struct_st(&st);
  EXPECT_EQ(st, PSTRUCT_ST_STOP);
}

TEST_F(CBinding, ElementFunctionsWithoutAnOpenStructureReportFive) {
  Ppoint3 pts[2] = {p3(0, 0, 0), p3(1, 1, 0)};
  const Ppoint_list3 list{2, pts};
  ppolyline3(&list);
  ppolyline3(nullptr);  // the state is checked before the arguments
  ASSERT_EQ(reported.size(), 2u);
  EXPECT_EQ(reported[0].error, 5);
  EXPECT_EQ(reported[0].function, Pfn_polyline3);
  EXPECT_EQ(reported[1].error, 5);
}

TEST_F(CBinding, ComposeTypeOutOfRangeReports2202AndAddsNothing) {
  Pmatrix3 m = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  popen_struct(1);
  pset_local_tran3(m, static_cast<Pcompose_type>(7));
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 2202);
  EXPECT_EQ(reported[0].function, Pfn_set_local_tran3);
  EXPECT_EQ(structure(1).size(), 0u);
}

TEST_F(CBinding, BundleIndexBelowOneReports100AndAnAspectOutOfRange2202) {
  popen_struct(1);
  pset_line_ind(0);
  pset_edge_ind(-4);
  pset_indiv_asf(static_cast<Paspect>(18), PASF_BUNDLED);
  pset_indiv_asf(PASPECT_LINETYPE, static_cast<Pasf>(2));
  ASSERT_EQ(reported.size(), 4u);
  EXPECT_EQ(reported[0].error, 100);
  EXPECT_EQ(reported[0].function, Pfn_set_line_ind);
  EXPECT_EQ(reported[1].error, 100);
  EXPECT_EQ(reported[1].function, Pfn_set_edge_ind);
  EXPECT_EQ(reported[2].error, 2202);
  EXPECT_EQ(reported[2].function, Pfn_set_indiv_asf);
  EXPECT_EQ(reported[3].error, 2202);
  EXPECT_EQ(structure(1).size(), 0u);
}

TEST_F(CBinding, MalformedListsReportMinus200AndAddNothing) {
  popen_struct(1);
  const Ppoint_list3 negative{-1, nullptr};
  ppolyline3(&negative);
  const Ppoint_list3 missing{3, nullptr};
  pfill_area3(&missing);
  const Pint_list names{2, nullptr};
  padd_names_set(&names);
  ptext(nullptr, "x");
  ASSERT_EQ(reported.size(), 4u);
  for (const Reported& r : reported) EXPECT_EQ(r.error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[1].function, Pfn_fill_area3);
  EXPECT_EQ(structure(1).size(), 0u);
}

TEST_F(CBinding, ErrorHandlingModeOffSilencesTheHandler) {
  pset_err_hand_mode(PERR_OFF);
  pclose_struct();  // error 5
  EXPECT_TRUE(reported.empty());
  Pint error = -1;
  Perr_mode mode;
  pinq_err_hand_mode(&error, &mode);
  EXPECT_EQ(mode, PERR_OFF);
  pset_err_hand_mode(PERR_ON);
  pclose_struct();
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 5);
}

Pint pointerSeenByTheHandler = -1;
void inquiringHandler(Pint error, Pint function, const char*) {
  reported.push_back({error, function});
  Pint inquiryError = -1;
  pinq_elem_ptr(&inquiryError, &pointerSeenByTheHandler);  // allowed in a handler
}

TEST_F(CBinding, TheHandlerMayInquireTheUnchangedState) {
  popen_struct(1);
  for (int label : {1, 2, 3}) plabel(label);
  pset_elem_ptr(2);
  pset_err_hand(inquiringHandler, nullptr);
  pset_elem_ptr_label(99);
  pset_err_hand(recordError, nullptr);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 205);
  EXPECT_EQ(pointerSeenByTheHandler, 2);
}

TEST_F(CBinding, SetErrorHandlerReturnsThePreviousOne) {
  Perr_hand_func old = nullptr;
  pset_err_hand(perr_hand, &old);
  EXPECT_EQ(old, &recordError);
  pset_err_hand(recordError, &old);
  EXPECT_EQ(old, &perr_hand);
}

TEST(CBindingErrors, FunctionsBeforeOpenPhigsReportTwo) {
  reported.clear();
  pset_err_hand(recordError, nullptr);
  popen_struct(1);
  Pint error = 0, ep = 0;
  pinq_elem_ptr(&error, &ep);
  pset_err_hand(nullptr, nullptr);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 2);
  EXPECT_EQ(reported[0].function, Pfn_open_struct);
  EXPECT_EQ(error, 2);  // inquiries: in error_ind
  Psys_st st;
  pinq_sys_st(&st);
  EXPECT_EQ(st, PSYS_ST_PHCL);
}

TEST(CBindingErrors, OpenPhigsTwiceReportsOneAndCloseWithAStructureOpenReportsFour) {
  reported.clear();
  pset_err_hand(recordError, nullptr);
  popen_phigs(nullptr, PDEF_MEM_SIZE);
  popen_phigs(nullptr, PDEF_MEM_SIZE);
  popen_struct(3);
  pclose_phigs();
  Psys_st st;
  pinq_sys_st(&st);
  EXPECT_EQ(st, PSYS_ST_PHOP);  // the failed CLOSE PHIGS changed nothing
  pclose_struct();
  pclose_phigs();
  pinq_sys_st(&st);
  EXPECT_EQ(st, PSYS_ST_PHCL);
  pset_err_hand(nullptr, nullptr);
  ASSERT_EQ(reported.size(), 2u);
  EXPECT_EQ(reported[0].error, 1);
  EXPECT_EQ(reported[0].function, Pfn_open_phigs);
  EXPECT_EQ(reported[1].error, 4);
  EXPECT_EQ(reported[1].function, Pfn_close_phigs);
}

TEST(CBindingErrors, EmergencyCloseClosesEverythingAndReportsNothing) {
  const std::string path = ::testing::TempDir() + "phigs_c_emergency.txt";
  std::remove(path.c_str());
  reported.clear();
  pset_err_hand(recordError, nullptr);
  popen_phigs(nullptr, PDEF_MEM_SIZE);
  popen_ws(1, path.c_str(), PHIGS_WS_TYPE_TRACE);
  Pint error;
  Pstore store;
  pcreate_store(&error, &store);
  void* conn = nullptr;
  Pint type = 0;
  pinq_ws_conn_type(1, store, &error, &conn, &type);
  EXPECT_STREQ(static_cast<const char*>(conn), path.c_str());
  popen_struct(1);
  pemergency_close_phigs();
  Psys_st st;
  pinq_sys_st(&st);
  EXPECT_EQ(st, PSYS_ST_PHCL);
  EXPECT_TRUE(reported.empty());
  pemergency_close_phigs();  // closed already: nothing, no error
  EXPECT_TRUE(reported.empty());
  pset_err_hand(nullptr, nullptr);
}

TEST(CBindingErrors, ClosePhigsFreesTheStores) {
  popen_phigs(nullptr, PDEF_MEM_SIZE);
  popen_struct(1);
  plabel(1);
  pclose_struct();
  Pint error = -1;
  Pstore store = nullptr;
  pcreate_store(&error, &store);
  Pelem_data* data = nullptr;
  pinq_elem_content(1, 1, store, &error, &data);
  EXPECT_EQ(error, 0);
  pclose_phigs();
  popen_phigs(nullptr, PDEF_MEM_SIZE);
  pempty_struct(1);
  pinq_elem_content(1, 1, store, &error, &data);
  EXPECT_EQ(error, 2203);  // the store went with the session
  pclose_phigs();
}

TEST(CBindingErrors, TheDefaultHandlerLogsToTheErrorFile) {
  const std::string path = ::testing::TempDir() + "phigs_c_errors.log";
  std::remove(path.c_str());
  pset_err_hand(nullptr, nullptr);
  popen_phigs(path.c_str(), PDEF_MEM_SIZE);
  pclose_struct();
  pexec_struct(-1);
  pclose_phigs();
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(),
            "PHIGS error 5 in CLOSE STRUCTURE: Ignoring function, function requires state (PHOP, *, STOP, *)\n"
            "PHIGS error 5 in EXECUTE STRUCTURE: Ignoring function, function requires state (PHOP, *, STOP, *)\n");
}

// ---- No exception crosses the binding

class ThrowingWorkstation : public phigs::Workstation {
 public:
  ThrowingWorkstation(phigs::WorkstationId id, bool outOfMemory)
      : Workstation(id, "throwing"), outOfMemory_(outOfMemory) {}
  void update(const phigs::Phigs&) override {
    if (outOfMemory_) throw std::bad_alloc();
    throw std::runtime_error("device failure");
  }
  void close(const phigs::Phigs&) override {}

 private:
  bool outOfMemory_;
};

TEST_F(CBinding, OutOfMemoryInsideAFunctionIsError900NotAnException) {
  ph().registerWorkstationType("unknown type 77", [](phigs::WorkstationId id, const std::string&) {
    return std::make_unique<ThrowingWorkstation>(id, true);
  });
  popen_ws(1, nullptr, 77);
  ASSERT_TRUE(reported.empty());
  EXPECT_NO_THROW(pupd_ws(1, PFLAG_PERFORM));
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 900);
  EXPECT_EQ(reported[0].function, Pfn_upd_ws);
}

TEST_F(CBinding, AnyOtherExceptionIsTheInternalError) {
  ph().registerWorkstationType("unknown type 78", [](phigs::WorkstationId id, const std::string&) {
    return std::make_unique<ThrowingWorkstation>(id, false);
  });
  popen_ws(2, nullptr, 78);
  EXPECT_NO_THROW(predraw_all_structs(2, PFLAG_ALWAYS));
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, PHIGS_ERR_INTERNAL);
  EXPECT_EQ(reported[0].function, Pfn_redraw_all_structs);
}

TEST_F(CBinding, AnUnknownWorkstationTypeIsError52) {
  popen_ws(1, nullptr, 4242);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 52);
  EXPECT_EQ(reported[0].function, Pfn_open_ws);
  EXPECT_TRUE(ph().inquireOpenWorkstations().empty());
}

#ifdef PHIGS_C_WITH_VTK
TEST_F(CBinding, TheWindowTypeIsTheVtkWindowOrErrorFiftyFiveWithoutADisplay) {
  const int x11_connection[2] = {7, 7};  // an X11 program's Pconnid_x_drawable: not a string
  popen_ws(1, x11_connection, phigs_ws_type_x_tool);
  if (phigs::vtk::displayAvailable()) {
    ASSERT_TRUE(reported.empty());
    EXPECT_EQ(ph().workstation(phigs::WorkstationId{1})->type(), phigs::vtk::windowType);
    Pint error = -1, type = 0;
    Pstore store;
    pcreate_store(&error, &store);
    void* conn = nullptr;
    pinq_ws_conn_type(1, store, &error, &conn, &type);
    EXPECT_EQ(error, 0);
    EXPECT_EQ(conn, x11_connection);  // given back as it was given
    EXPECT_EQ(type, PHIGS_WS_TYPE_WINDOW);
    pdel_store(store);
    EXPECT_EQ(dynamic_cast<phigs::vtk::VtkWorkstation&>(*ph().workstation(phigs::WorkstationId{1})).width(), 600);
  } else {
    ASSERT_EQ(reported.size(), 1u);
    EXPECT_EQ(reported[0].error, 55);
  }
}

TEST_F(CBinding, TheOffscreenTypeWritesItsPngAtEachUpdateAndAtClose) {
  const std::string path = ::testing::TempDir() + "phigs_c_offscreen.png";
  std::filesystem::remove(path);
  popen_ws(1, (path + "@64x48").c_str(), PHIGS_WS_TYPE_OFFSCREEN);
  ASSERT_TRUE(reported.empty());
  EXPECT_FALSE(std::filesystem::exists(path));
  pupd_ws(1, PFLAG_PERFORM);
  EXPECT_TRUE(std::filesystem::exists(path));
  std::filesystem::remove(path);
  pclose_ws(1);
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_TRUE(reported.empty());
}
#else
TEST_F(CBinding, TheWindowTypeIsErrorFiftyTwoWithoutVtk) {
  popen_ws(1, nullptr, PHIGS_WS_TYPE_WINDOW);
  popen_ws(2, "x.png", PHIGS_WS_TYPE_OFFSCREEN);
  ASSERT_EQ(reported.size(), 2u);
  EXPECT_EQ(reported[0].error, 52);
  EXPECT_EQ(reported[1].error, 52);
}
#endif

// ---- Archive files

TEST_F(CBinding, ArchivedStructuresComeBackWithTheirElements) {
  const std::string path = ::testing::TempDir() + "phigs_c_archive.phs";
  std::filesystem::remove(path);
  Ppoint3 pts[2] = {p3(0, 0, 0), p3(1, 2, 3)};
  const Ppoint_list3 line{2, pts};
  popen_struct(1);
  plabel(5);
  ppolyline3(&line);
  pexec_struct(2);
  pclose_struct();
  const std::vector<phigs::Element> elements = structure(1).elements();
  Par_st st;
  pinq_ar_st(&st);
  EXPECT_EQ(st, PST_ARCL);
  popen_ar_file(1, path.c_str());  // created, empty
  ASSERT_TRUE(reported.empty());
  pinq_ar_st(&st);
  EXPECT_EQ(st, PST_AROP);
  popen_ar_file(1, path.c_str());  // 402: the identifier is in use
  popen_ar_file(2, path.c_str());  // 400: the same file is open
  Pint ids[] = {1, 9};
  const Pint_list list{2, ids};
  par_structs(1, &list);  // 200: 9 does not exist; 1 is archived
  par_structs(3, &list);  // 404
  ASSERT_EQ(reported.size(), 4u);
  EXPECT_EQ(reported[0].error, 402);
  EXPECT_EQ(reported[0].function, Pfn_open_ar_file);
  EXPECT_EQ(reported[1].error, 400);
  EXPECT_EQ(reported[2].error, 200);
  EXPECT_EQ(reported[2].function, Pfn_ar_structs);
  EXPECT_EQ(reported[3].error, 404);
  reported.clear();
  pclose_phigs();  // 4: an archive file is open
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 4);
  reported.clear();
  pclose_ar_file(1);
  pclose_ar_file(1);  // 7: none open
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 7);
  reported.clear();

  popen_ar_file(1, path.c_str());
  pret_structs(1, &list);  // 405: 1 exists (retrieval ABANDON, the default)
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 405);
  EXPECT_EQ(reported[0].function, Pfn_ret_structs);
  reported.clear();
  pdel_all_structs();
  pret_structs(1, &list);  // 408: 9 is not in the archive (created empty)
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 408);
  reported.clear();
  EXPECT_EQ(structure(1).elements(), elements);
  EXPECT_EQ(structure(9).size(), 0u);
  Pint got[4] = {0, 0, 0, 0};
  Pint_list got_list{0, got};
  Pint total = 0;
  pret_struct_ids(1, 4, 0, &got_list, &total);  // 1 only: 9 did not exist when it was archived
  EXPECT_TRUE(reported.empty());
  EXPECT_EQ(total, 1);
  ASSERT_EQ(got_list.num_ints, 1);
  EXPECT_EQ(got[0], 1);
  pret_struct_ids(1, 4, 3, &got_list, &total);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 2201);
  EXPECT_EQ(reported[0].function, Pfn_ret_struct_ids);
  reported.clear();

  Pint error = -1;
  Pconf_res archival, retrieval;
  pinq_conf_res(&error, &archival, &retrieval);
  EXPECT_EQ(archival, PRES_UPD);
  EXPECT_EQ(retrieval, PRES_ABANDON);
  pset_conf_res(PRES_MAINTAIN, PRES_UPD);
  pinq_conf_res(&error, &archival, &retrieval);
  EXPECT_EQ(archival, PRES_MAINTAIN);
  EXPECT_EQ(retrieval, PRES_UPD);
  pret_all_structs(1);  // UPDATE: no conflict error
  par_all_structs(1);
  par_struct_nets(1, &list);
  pret_struct_nets(1, &list);
  EXPECT_TRUE(reported.empty());
  Pint missing[] = {9, 42};
  const Pint_list gone{2, missing};
  pdel_structs_ar(1, &gone);  // 407: 42 is not in the archive (9 is deleted)
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 407);
  reported.clear();
  pdel_all_structs_ar(1);
  pclose_ar_file(1);
  pdel_all_structs();
  popen_ar_file(1, path.c_str());
  pret_all_structs(1);
  EXPECT_TRUE(ph().inquireStructureIdentifiers().empty());  // the archive is empty now
  pemergency_close_phigs();                                 // closes the archive file too
  popen_phigs(nullptr, PDEF_MEM_SIZE);
  EXPECT_TRUE(reported.empty());
}

/// The element reference lists of `paths`, for comparing one inquiry's paths with another's.
std::vector<std::vector<std::pair<int, int>>> refs(const Pelem_ref_list_list* paths) {
  std::vector<std::vector<std::pair<int, int>>> out;
  for (int i = 0; i < paths->num_elem_ref_lists; ++i) {
    out.emplace_back();
    for (int j = 0; j < paths->elem_ref_lists[i].num_elem_refs; ++j)
      out.back().emplace_back(paths->elem_ref_lists[i].elem_refs[j].struct_id,
                              paths->elem_ref_lists[i].elem_refs[j].elem_pos);
  }
  return out;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The archive's identifiers, by RETRIEVE STRUCTURE IDENTIFIERS.
std::vector<int> archivedIds(Pint archive) {
  Pint got[16];
  Pint_list list{0, got};
  Pint total = 0;
  pret_struct_ids(archive, 16, 0, &list, &total);
  return {got, got + list.num_ints};
}

TEST_F(CBinding, ArchiveNetworksGivePathsConflictsAndDeletions) {
  const std::string path = ::testing::TempDir() + "phigs_c_archive_networks.phs";
  const std::string other = ::testing::TempDir() + "phigs_c_archive_networks_2.phs";
  std::filesystem::remove(path);
  std::filesystem::remove(other);
  popen_struct(1);  // 1 executes 2 and 3, 2 executes 3; 4 stands alone
  pexec_struct(2);
  pexec_struct(3);
  pclose_struct();
  popen_struct(2);
  plabel(7);
  pexec_struct(3);
  pclose_struct();
  popen_struct(4);
  pclose_struct();
  Pint error = -1;
  Pstore store = nullptr;
  pcreate_store(&error, &store);
  Pint ints[8];
  Pint_list ids{0, ints};
  Pint total = -1;
  Pelem_ref_list_list* paths = nullptr;
  Pint two[] = {2, 99};
  const Pint_list twoAnd99{2, two};

  // No archive open: 7 for each, reported or in the error indicator.
  pret_paths_ances(1, 3, PORDER_TOP_FIRST, 0, store, &paths);
  pret_paths_descs(1, 1, PORDER_TOP_FIRST, 0, store, &paths);
  pdel_struct_nets_ar(1, &twoAnd99);
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_EQ(reported[0].error, 7);
  EXPECT_EQ(reported[0].function, Pfn_ret_paths_ances);
  EXPECT_EQ(reported[1].error, 7);
  EXPECT_EQ(reported[1].function, Pfn_ret_paths_descs);
  EXPECT_EQ(reported[2].error, 7);
  EXPECT_EQ(reported[2].function, Pfn_del_struct_nets_ar);
  reported.clear();
  EXPECT_EQ(paths, nullptr);
  pinq_all_conf_structs(1, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 7);
  pinq_conf_structs_net(1, 1, PNET_CSS, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 7);
  EXPECT_EQ(total, -1);
  Par_file_list* files = nullptr;
  pinq_ar_files(store, &error, &files);
  EXPECT_EQ(error, 0);
  ASSERT_NE(files, nullptr);
  EXPECT_EQ(files->num_ar_files, 0);

  // INQUIRE ARCHIVE FILES: identifiers ascending, the names as given, in the store.
  popen_ar_file(3, other.c_str());
  popen_ar_file(1, path.c_str());
  par_all_structs(1);
  ASSERT_TRUE(reported.empty());
  pinq_ar_files(store, &error, &files);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(files->num_ar_files, 2);
  EXPECT_EQ(files->ar_files[0].id, 1);
  EXPECT_EQ(std::string(files->ar_files[0].name), path);
  EXPECT_EQ(files->ar_files[1].id, 3);
  EXPECT_EQ(std::string(files->ar_files[1].name), other);
  Pstore deleted = nullptr;
  pcreate_store(&error, &deleted);
  pdel_store(deleted);
  Par_file_list* untouched = files;
  pinq_ar_files(deleted, &error, &untouched);
  EXPECT_EQ(error, 2203);
  EXPECT_EQ(untouched, files);
  pclose_ar_file(3);

  // RETRIEVE PATHS: the archive's network gives the paths INQUIRE PATHS gives for the same
  // structures, after they are gone from the store too; a structure the archive lacks has none.
  pinq_paths_ances(3, PORDER_BOTTOM_FIRST, 0, store, &error, &paths);
  ASSERT_EQ(error, 0);
  const auto ancestors = refs(paths);
  ASSERT_EQ(ancestors.size(), 2u);
  pinq_paths_descs(1, PORDER_TOP_FIRST, 1, store, &error, &paths);
  ASSERT_EQ(error, 0);
  const auto descendants = refs(paths);
  pdel_all_structs();
  pret_paths_ances(1, 3, PORDER_BOTTOM_FIRST, 0, store, &paths);
  EXPECT_TRUE(reported.empty());
  EXPECT_EQ(refs(paths), ancestors);
  pret_paths_descs(1, 1, PORDER_TOP_FIRST, 1, store, &paths);  // the store's next use replaces it
  EXPECT_TRUE(reported.empty());
  EXPECT_EQ(refs(paths), descendants);
  EXPECT_FALSE(descendants.empty());
  pret_paths_ances(1, 99, PORDER_TOP_FIRST, 0, store, &paths);
  EXPECT_TRUE(reported.empty());
  EXPECT_EQ(paths->num_elem_ref_lists, 0);
  pret_paths_ances(1, 3, PORDER_BOTTOM_FIRST, 0, store, &paths);
  Pelem_ref_list_list* kept = paths;
  pret_paths_ances(1, 3, PORDER_TOP_FIRST, -1, store, &paths);            // 207
  pret_paths_descs(5, 1, PORDER_TOP_FIRST, 0, store, &paths);             // 404
  pret_paths_descs(1, 1, static_cast<Ppath_order>(7), 0, store, &paths);  // 2202
  pret_paths_ances(1, 3, PORDER_TOP_FIRST, 0, deleted, &paths);           // 2203
  ASSERT_EQ(reported.size(), 4u);
  EXPECT_EQ(reported[0].error, 207);
  EXPECT_EQ(reported[0].function, Pfn_ret_paths_ances);
  EXPECT_EQ(reported[1].error, 404);
  EXPECT_EQ(reported[1].function, Pfn_ret_paths_descs);
  EXPECT_EQ(reported[2].error, 2202);
  EXPECT_EQ(reported[3].error, 2203);
  reported.clear();
  EXPECT_EQ(paths, kept);  // nothing changed: the pointer and the store's content
  EXPECT_EQ(refs(paths), ancestors);
  EXPECT_TRUE(ph().inquireStructureIdentifiers().empty());

  // Conflicts: archived identifiers that exist in the store too, by the list convention.
  pset_conf_res(PRES_UPD, PRES_UPD);
  pret_all_structs(1);  // 1, 2, 3, 4 again
  popen_struct(1);
  pexec_struct(5);  // in the store's network of 1, not in the archive's
  pclose_struct();
  Pint five[] = {5};
  const Pint_list only5{1, five};
  par_structs(1, &only5);
  pdel_struct(4);
  ASSERT_TRUE(reported.empty());
  pinq_all_conf_structs(1, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 4);  // 1, 2, 3, 5 (4 is in the archive only)
  EXPECT_EQ(std::vector<int>(ints, ints + ids.num_ints), (std::vector<int>{1, 2, 3, 5}));
  pinq_all_conf_structs(1, 2, 1, &error, &ids, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(std::vector<int>(ints, ints + ids.num_ints), (std::vector<int>{2, 3}));
  pinq_all_conf_structs(1, 0, 0, &error, &ids, &total);  // the total only
  EXPECT_EQ(error, 0);
  EXPECT_EQ(ids.num_ints, 0);
  EXPECT_EQ(total, 4);
  pinq_all_conf_structs(1, 8, 4, &error, &ids, &total);
  EXPECT_EQ(error, 2201);
  pinq_all_conf_structs(2, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 404);
  pinq_conf_structs_net(1, 1, PNET_CSS, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(std::vector<int>(ints, ints + ids.num_ints), (std::vector<int>{1, 2, 3, 5}));
  pinq_conf_structs_net(1, 1, PNET_AR, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(std::vector<int>(ints, ints + ids.num_ints), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(total, 3);
  pinq_conf_structs_net(1, 4, PNET_AR, 8, 0, &error, &ids, &total);  // 4 is not in the store
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 0);
  EXPECT_EQ(ids.num_ints, 0);
  pinq_conf_structs_net(1, 4, PNET_CSS, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 201);
  pinq_conf_structs_net(1, 99, PNET_AR, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 201);
  pinq_conf_structs_net(1, 1, static_cast<Pstruct_net_source>(2), 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 2202);
  pinq_conf_structs_net(2, 1, PNET_AR, 8, 0, &error, &ids, &total);
  EXPECT_EQ(error, 404);
  EXPECT_TRUE(reported.empty());  // inquiries never call the handler

  // DELETE STRUCTURE NETWORKS FROM ARCHIVE: the networks as the archive holds them.
  const std::string before = fileBytes(path);
  pdel_struct_nets_ar(2, &twoAnd99);  // 404
  const Pint_list malformed{-1, two};
  pdel_struct_nets_ar(1, &malformed);  // -200
  pdel_struct_nets_ar(1, nullptr);     // -200
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_EQ(reported[0].error, 404);
  EXPECT_EQ(reported[0].function, Pfn_del_struct_nets_ar);
  EXPECT_EQ(reported[1].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[2].error, PHIGS_ERR_BAD_LIST);
  reported.clear();
  EXPECT_EQ(fileBytes(path), before);  // nothing changed
  EXPECT_EQ(archivedIds(1), (std::vector<int>{1, 2, 3, 4, 5}));
  pdel_struct_nets_ar(1, &twoAnd99);  // 407 for 99; 2's network (2, 3) is deleted
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 407);
  EXPECT_EQ(reported[0].function, Pfn_del_struct_nets_ar);
  reported.clear();
  EXPECT_EQ(archivedIds(1), (std::vector<int>{1, 4, 5}));
  pclose_ar_file(1);
  popen_ar_file(1, path.c_str());  // the deletion was written to the file
  EXPECT_EQ(archivedIds(1), (std::vector<int>{1, 4, 5}));
  pclose_ar_file(1);
  pdel_store(store);
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, AFileThatIsNotAnArchiveIsError403) {
  const std::string path = ::testing::TempDir() + "phigs_c_not_an_archive.phs";
  {
    std::ofstream out(path);
    out << "OPEN STRUCTURE (1)\nCLOSE STRUCTURE\n";
  }
  popen_ar_file(1, path.c_str());
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 403);
  Par_st st;
  pinq_ar_st(&st);
  EXPECT_EQ(st, PST_ARCL);
}

// ---- Stores and element content

TEST_F(CBinding, ElementContentIsLaidOutInTheStoreAndReplacedByItsNextUse) {
  Ppoint3 pts[3] = {p3(0, 0, 0), p3(1, 2, 3), p3(4, 5, 6)};
  const Ppoint_list3 list{3, pts};
  popen_struct(1);
  ppolyline3(&list);
  ptext(nullptr, nullptr);  // -200, nothing added
  const Ppoint pos{0.5f, 0.25f};
  ptext(&pos, "hello");
  pclose_struct();
  ASSERT_EQ(reported.size(), 1u);

  Pint error = -1;
  Pstore store = nullptr;
  pcreate_store(&error, &store);
  ASSERT_EQ(error, 0);
  Pelem_data* data = nullptr;
  pinq_elem_content(1, 1, store, &error, &data);
  ASSERT_EQ(error, 0);
  ASSERT_EQ(data->point_list3.num_points, 3);
  EXPECT_EQ(data->point_list3.points[2].z, 6.0f);
  EXPECT_NE(data->point_list3.points, pts);  // a copy, in the store

  Pelem_type type;
  size_t size = 0;
  pinq_elem_type_size(1, 2, &error, &type, &size);
  EXPECT_EQ(type, PELEM_TEXT);
  EXPECT_EQ(size, sizeof(Pelem_data) + 6);  // the record and "hello\0"
  pinq_elem_content(1, 2, store, &error, &data);
  ASSERT_EQ(error, 0);
  EXPECT_STREQ(data->text.char_string, "hello");
  EXPECT_EQ(data->text.pos.y, 0.25f);

  pinq_elem_content(1, 3, store, &error, &data);
  EXPECT_EQ(error, 202);
  pinq_elem_content(9, 1, store, &error, &data);
  EXPECT_EQ(error, 201);
  pdel_store(store);
  pinq_elem_content(1, 1, store, &error, &data);  // a deleted store is not used
  EXPECT_EQ(error, 2203);
  EXPECT_EQ(reported.size(), 1u);  // inquiries never call the handler
}

TEST_F(CBinding, EveryElementTypeInquiresAsItsBindingType) {
  Pmatrix3 m4 = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  Pmatrix m3 = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Pint names[2] = {1, 2};
  const Pint_list set{2, names};
  const Pvec up{0, 1};
  popen_struct(1);
  pset_local_tran3(m4, PTYPE_REPLACE);
  pset_global_tran(m3);
  pexec_struct(2);
  plabel(3);
  pset_line_colr_ind(2);
  pset_linewidth(2.5f);
  pset_int_style(PSTYLE_HATCH);
  padd_names_set(&set);
  pset_char_up_vec(&up);
  pset_pick_id(9);
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  const Pelem_type expected[] = {
      PELEM_LOCAL_MODEL_TRAN3, PELEM_GLOBAL_MODEL_TRAN, PELEM_EXEC_STRUCT,   PELEM_LABEL,       PELEM_LINE_COLR_IND,
      PELEM_LINEWIDTH,         PELEM_INT_STYLE,         PELEM_ADD_NAMES_SET, PELEM_CHAR_UP_VEC, PELEM_PICK_ID};
  Pstore store;
  Pint error;
  pcreate_store(&error, &store);
  for (int i = 0; i < 10; ++i) {
    Pelem_type type;
    size_t size;
    pinq_elem_type_size(1, i + 1, &error, &type, &size);
    EXPECT_EQ(type, expected[i]) << "element " << i + 1;
  }
  Pelem_data* d;
  pinq_elem_content(1, 3, store, &error, &d);
  EXPECT_EQ(d->int_data, 2);
  pinq_elem_content(1, 6, store, &error, &d);
  EXPECT_EQ(d->float_data, 2.5f);
  pinq_elem_content(1, 7, store, &error, &d);
  EXPECT_EQ(d->int_style, PSTYLE_HATCH);
  pinq_elem_content(1, 8, store, &error, &d);
  ASSERT_EQ(d->names.num_ints, 2);
  EXPECT_EQ(d->names.ints[1], 2);
  pinq_elem_content(1, 1, store, &error, &d);
  EXPECT_EQ(d->local_tran3.compose_type, PTYPE_REPLACE);
  EXPECT_EQ(d->local_tran3.matrix[3][3], 1.0f);
  pset_elem_ptr(0);  // no structure open: 5
  EXPECT_EQ(reported.size(), 1u);
  pdel_store(store);
}

TEST_F(CBinding, CurrentElementAtPointerZeroIsNil) {
  popen_struct(1);
  plabel(1);
  pset_elem_ptr(0);
  Pint error = -1;
  Pelem_type type = PELEM_ALL;
  size_t size = 99;
  pinq_cur_elem_type_size(&error, &type, &size);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(type, PELEM_NIL);
  EXPECT_EQ(size, 0u);
}

TEST_F(CBinding, PathsToAncestorsAreElementReferenceListsInTheStore) {
  popen_struct(1);
  pexec_struct(3);
  pclose_struct();
  popen_struct(2);
  plabel(0);
  pexec_struct(3);
  pclose_struct();
  Pint error = -1;
  Pstore store;
  pcreate_store(&error, &store);
  Pelem_ref_list_list* paths = nullptr;
  pinq_paths_ances(3, PORDER_TOP_FIRST, 0, store, &error, &paths);
  ASSERT_EQ(error, 0);
  ASSERT_EQ(paths->num_elem_ref_lists, 2);
  const Pelem_ref_list& second = paths->elem_ref_lists[1];
  ASSERT_EQ(second.num_elem_refs, 2);
  EXPECT_EQ(second.elem_refs[0].struct_id, 2);
  EXPECT_EQ(second.elem_refs[0].elem_pos, 2);
  EXPECT_EQ(second.elem_refs[1].struct_id, 3);
  EXPECT_EQ(second.elem_refs[1].elem_pos, 0);
  pinq_paths_descs(1, PORDER_TOP_FIRST, -1, store, &error, &paths);
  EXPECT_EQ(error, 207);
  pdel_store(store);
}

TEST_F(CBinding, StructureIdentifiersFollowTheListConvention) {
  for (int id : {5, 1, 3}) pempty_struct(id);
  Pint ids[2] = {0, 0};
  Pint_list list{0, ids};
  Pint error = -1, total = 0;
  pinq_struct_ids(2, 1, &error, &list, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 3);
  ASSERT_EQ(list.num_ints, 2);
  EXPECT_EQ(ids[0], 3);
  EXPECT_EQ(ids[1], 5);
  pinq_struct_ids(0, 0, &error, &list, &total);  // how many, nothing copied
  EXPECT_EQ(error, 0);
  EXPECT_EQ(list.num_ints, 0);
  EXPECT_EQ(total, 3);
  pinq_struct_ids(2, 3, &error, &list, &total);
  EXPECT_EQ(error, 2201);
}

TEST_F(CBinding, ElementSearchFindsTheFirstIncludedType) {
  Ppoint3 pts[2] = {p3(0, 0, 0), p3(1, 0, 0)};
  const Ppoint_list3 line{2, pts};
  popen_struct(1);
  plabel(1);
  ppolyline3(&line);
  plabel(2);
  pclose_struct();
  Pelem_type labels[] = {PELEM_LABEL};
  const Pelem_type_list incl{1, labels};
  const Pelem_type_list excl{0, nullptr};
  Pint error = -1, found = 0;
  Psearch_status status;
  pelem_search(1, 2, PDIR_FORWARD, &incl, &excl, &error, &status, &found);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(status, PSEARCH_STATUS_SUCCESS);
  EXPECT_EQ(found, 3);
  Pelem_type cells[] = {PELEM_CELL_ARRAY3};  // a type the library never creates
  const Pelem_type_list none{1, cells};
  pelem_search(1, 0, PDIR_FORWARD, &none, &excl, &error, &status, &found);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(status, PSEARCH_STATUS_FAILURE);
  pelem_search(7, 0, PDIR_FORWARD, &incl, &excl, &error, &status, &found);
  EXPECT_EQ(error, 201);
}

TEST_F(CBinding, TraceWorkstationWritesTheCompositeTableAtEachUpdate) {
  const std::string path = ::testing::TempDir() + "phigs_c_trace.txt";
  Pmatrix3 m;
  Pint error;
  const Pvec3 shift{1, 0, 0};
  ptranslate3(&shift, &error, m);
  popen_struct(4);
  pset_local_tran3(m, PTYPE_REPLACE);
  pclose_struct();
  popen_ws(1, path.c_str(), PHIGS_WS_TYPE_TRACE);
  ppost_struct(1, 4, 0.5f);
  pupd_ws(1, PFLAG_PERFORM);
  ASSERT_TRUE(reported.empty());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::ostringstream expected;
  phigs::writeTable(expected, phigs::traceStructure(ph().store(), phigs::StructureId{4}), phigs::MatrixMode::Numeric);
  EXPECT_EQ(text.str(), expected.str());
  EXPECT_NE(text.str().find("[1 0 0 1; 0 1 0 0; 0 0 1 0; 0 0 0 1]"), std::string::npos);

  Pposted_struct posted[1];
  Pposted_struct_list list{0, posted};
  Pint total = 0;
  pinq_posted_structs(1, 1, 0, &error, &list, &total);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(list.num_postings, 1);
  EXPECT_EQ(posted[0].id, 4);
  EXPECT_EQ(posted[0].disp_pri, 0.5f);
  pinq_posted_structs(9, 1, 0, &error, &list, &total);
  EXPECT_EQ(error, 54);
}

TEST_F(CBinding, FiltersAndViewsReachTheWorkstationState) {
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  Pint incl[] = {1, 3}, excl[] = {3};
  const Pfilter filter{{2, incl}, {1, excl}};
  pset_invis_filter(1, &filter);
  pset_pick_filter(1, 1, &filter);
  const phigs::Workstation& ws = *ph().workstation(phigs::WorkstationId{1});
  EXPECT_TRUE(ws.invisibilityFilter().inclusion.contains(3));
  {
    Pint e = -1;
    Pstore store;
    pcreate_store(&e, &store);
    Pfilter* got = nullptr;
    pinq_invis_filter(1, store, &e, &got);
    EXPECT_EQ(e, 0);
    ASSERT_EQ(got->incl_set.num_ints, 2);
    EXPECT_EQ(got->incl_set.ints[1], 3);
    ASSERT_EQ(got->excl_set.num_ints, 1);
    pinq_highl_filter(1, store, &e, &got);  // never set: empty
    EXPECT_EQ(e, 0);
    EXPECT_EQ(got->incl_set.num_ints, 0);
    pinq_highl_filter(7, store, &e, &got);
    EXPECT_EQ(e, 54);
    pdel_store(store);
  }
  EXPECT_TRUE(ws.pickFilter().exclusion.contains(3));
  EXPECT_FALSE(ws.pickFilter().inclusion.contains(2));
  Pview_rep3 rep{};
  Pint error;
  const Pvec3 shift{0.1f, 0, 0};
  ptranslate3(&shift, &error, rep.ori_matrix);
  const Pvec3 one{1, 1, 1};
  pscale3(&one, &error, rep.map_matrix);
  rep.clip_limit = {0, 1, 0, 1, 0, 1};
  rep.xy_clip = rep.back_clip = rep.front_clip = PIND_CLIP;
  pset_view_rep3(1, 1, &rep);
  pset_view_rep3(1, 0, &rep);  // 115: view 0 cannot be set
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 115);
  EXPECT_EQ(reported[0].function, Pfn_set_view_rep3);
  EXPECT_NEAR(phigs::entry(ws.view(1).orientation, 0, 3), 0.1, 1e-7);
  EXPECT_EQ(ws.view(0).orientation, phigs::Matrix4(1.0));
  Pview_rep3 cur{}, req{};
  Pupd_st upd;
  pinq_view_rep(1, 1, &error, &upd, &cur, &req);
  EXPECT_EQ(error, 0);
  EXPECT_FLOAT_EQ(cur.ori_matrix[0][3], 0.1f);
  EXPECT_EQ(req.front_clip, PIND_CLIP);
  pinq_view_rep(1, 0, &error, &upd, &cur, &req);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(cur.ori_matrix[0][3], 0.0f);
  pinq_view_rep(1, 2, &error, &upd, &cur, &req);
  EXPECT_EQ(error, 101);
  pinq_view_rep(1, -1, &error, &upd, &cur, &req);
  EXPECT_EQ(error, 114);
  // SET VIEW REPRESENTATION (2D): the 3×3 matrices embedded, z limits [0, 1], no depth clipping.
  Pview_rep flat{};
  const Ppoint vrp{0.5f, 0};
  const Pvec up{0, 1};
  peval_view_ori_matrix(&vrp, &up, &error, flat.ori_matrix);
  EXPECT_EQ(error, 0);
  const Pview_map flat_map{{0, 2, 0, 2}, {0, 1, 0, 1}};
  peval_view_map_matrix(&flat_map, &error, flat.map_matrix);
  EXPECT_EQ(error, 0);
  EXPECT_FLOAT_EQ(flat.map_matrix[0][0], 0.5f);
  flat.clip_limit = {0, 1, 0, 0.5f};
  flat.xy_clip = PIND_CLIP;
  reported.clear();
  pset_view_rep(1, 2, &flat);
  EXPECT_TRUE(reported.empty());
  pinq_view_rep(1, 2, &error, &upd, &cur, &req);
  EXPECT_EQ(error, 0);
  EXPECT_FLOAT_EQ(cur.ori_matrix[0][3], -0.5f);
  EXPECT_FLOAT_EQ(cur.ori_matrix[2][2], 1.0f);
  EXPECT_FLOAT_EQ(cur.map_matrix[1][1], 0.5f);
  EXPECT_EQ(cur.clip_limit.z_max, 1.0f);
  EXPECT_EQ(cur.front_clip, PIND_NO_CLIP);
  EXPECT_EQ(cur.back_clip, PIND_NO_CLIP);
  EXPECT_EQ(cur.xy_clip, PIND_CLIP);
  pset_view_rep(1, 0, &flat);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 115);
  EXPECT_EQ(reported[0].function, Pfn_set_view_rep);
  const Pvec zero{0, 0};
  peval_view_ori_matrix(&vrp, &zero, &error, flat.ori_matrix);
  EXPECT_EQ(error, 160);
  const Pview_map outside{{0, 1, 0, 1}, {0, 2, 0, 1}};
  peval_view_map_matrix(&outside, &error, flat.map_matrix);
  EXPECT_EQ(error, 155);
  reported.clear();
  const Pcolr_rep red{{1, 0, 0}};
  pset_colr_rep(1, 300, &red);
  Pcolr_rep back{};
  pinq_colr_rep(1, 300, PINQ_SET, &error, &back);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(back.rgb.red, 1.0f);
  pinq_colr_rep(1, 301, PINQ_SET, &error, &back);
  EXPECT_EQ(error, 101);
  pinq_colr_rep(1, 301, PINQ_REALIZED, &error, &back);
  EXPECT_EQ(error, 0);
}

// ---- Every function of the header does what its C++ counterpart does

TEST_F(CBinding, EveryElementFunctionCreatesItsElementWithItsContent) {
  Ppoint3 p3s[2] = {p3(0, 0, 0), p3(1, 2, 3)};
  Ppoint p2s[2] = {{0, 0}, {4, 5}};
  const Ppoint_list3 l3{2, p3s};
  const Ppoint_list l2{2, p2s};
  Ppoint_list3 sets3[1] = {l3};
  Ppoint_list sets2[1] = {l2};
  const Ppoint_list_list3 ll3{1, sets3};
  const Ppoint_list_list ll2{1, sets2};
  Pmatrix m3 = {{1, 0, 7}, {0, 1, 0}, {0, 0, 1}};
  Pmatrix3 m4 = {{1, 0, 0, 8}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const Ppoint3 pos3{1, 2, 3};
  const Ppoint pos2{1, 2};
  const Pvec3 dirs[2] = {{1, 0, 0}, {0, 1, 0}};
  const Pvec3 off3{0.1f, 0.2f, 0.3f};
  const Pvec off2{0.1f, 0.2f};
  const Pvec up{0.5f, 1};
  const Ptext_align align{PHOR_CTR, PVERT_HALF};
  const Pfloat_size pat{2, 3};
  Pint names[1] = {7};
  const Pint_list set{1, names};
  char bytes[3] = {'a', 'b', 'c'};
  const Pdata data{3, bytes};
  popen_struct(1);
  pset_local_tran3(m4, PTYPE_PRECONCAT);                // 1
  pset_local_tran(m3, PTYPE_REPLACE);                   // 2
  pset_global_tran3(m4);                                // 3
  pset_global_tran(m3);                                 // 4
  pexec_struct(2);                                      // 5
  plabel(11);                                           // 6
  pappl_data(&data);                                    // 7
  ppolyline3(&l3);                                      // 8
  ppolyline(&l2);                                       // 9
  ppolymarker3(&l3);                                    // 10
  ppolymarker(&l2);                                     // 11
  pfill_area3(&l3);                                     // 12
  pfill_area(&l2);                                      // 13
  pfill_area_set3(&ll3);                                // 14
  pfill_area_set(&ll2);                                 // 15
  ptext3(&pos3, dirs, "t3");                            // 16
  ptext(&pos2, "t2");                                   // 17
  panno_text_rel3(&pos3, &off3, "a3");                  // 18
  panno_text_rel(&pos2, &off2, "a2");                   // 19
  pset_line_colr_ind(20);                               // 20
  pset_linetype(PLINE_DASH);                            // 21
  pset_linewidth(2.5f);                                 // 22
  pset_marker_colr_ind(23);                             // 23
  pset_marker_type(PMARKER_CROSS);                      // 24
  pset_marker_size(3.5f);                               // 25
  pset_int_colr_ind(26);                                // 26
  pset_int_style(PSTYLE_PAT);                           // 27
  pset_int_style_ind(28);                               // 28
  pset_pat_size(&pat);                                  // 29
  pset_pat_ref_point(&pos2);                            // 30
  pset_pat_ref_point_vecs(&pos3, dirs);                 // 31
  pset_edge_colr_ind(32);                               // 32
  pset_edge_flag(PEDGE_ON);                             // 33
  pset_edgetype(3);                                     // 34
  pset_edgewidth(4.5f);                                 // 35
  pset_text_colr_ind(36);                               // 36
  pset_char_ht(0.25f);                                  // 37
  pset_char_up_vec(&up);                                // 38
  pset_text_path(PPATH_UP);                             // 39
  pset_text_font(2);                                    // 40
  pset_text_prec(PPREC_STROKE);                         // 41
  pset_char_expan(1.5f);                                // 42
  pset_char_space(0.125f);                              // 43
  pset_text_align(&align);                              // 44
  pset_anno_char_ht(0.0625f);                           // 45
  pset_anno_char_up_vec(&up);                           // 46
  pset_anno_path(PPATH_LEFT);                           // 47
  pset_anno_align(&align);                              // 48
  pset_anno_style(PANNO_STYLE_LEAD_LINE);               // 49
  padd_names_set(&set);                                 // 50
  premove_names_set(&set);                              // 51
  pset_pick_id(52);                                     // 52
  pset_view_ind(53);                                    // 53
  pset_line_ind(54);                                    // 54
  pset_marker_ind(55);                                  // 55
  pset_text_ind(56);                                    // 56
  pset_int_ind(57);                                     // 57
  pset_edge_ind(58);                                    // 58
  pset_indiv_asf(PASPECT_EDGE_COLR_IND, PASF_BUNDLED);  // 59
  pset_hlhsr_id(60);                                    // 60
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  const Pelem_type types[] = {PELEM_LOCAL_MODEL_TRAN3,
                              PELEM_LOCAL_MODEL_TRAN,
                              PELEM_GLOBAL_MODEL_TRAN3,
                              PELEM_GLOBAL_MODEL_TRAN,
                              PELEM_EXEC_STRUCT,
                              PELEM_LABEL,
                              PELEM_APPL_DATA,
                              PELEM_POLYLINE3,
                              PELEM_POLYLINE,
                              PELEM_POLYMARKER3,
                              PELEM_POLYMARKER,
                              PELEM_FILL_AREA3,
                              PELEM_FILL_AREA,
                              PELEM_FILL_AREA_SET3,
                              PELEM_FILL_AREA_SET,
                              PELEM_TEXT3,
                              PELEM_TEXT,
                              PELEM_ANNO_TEXT_REL3,
                              PELEM_ANNO_TEXT_REL,
                              PELEM_LINE_COLR_IND,
                              PELEM_LINETYPE,
                              PELEM_LINEWIDTH,
                              PELEM_MARKER_COLR_IND,
                              PELEM_MARKER_TYPE,
                              PELEM_MARKER_SIZE,
                              PELEM_INT_COLR_IND,
                              PELEM_INT_STYLE,
                              PELEM_INT_STYLE_IND,
                              PELEM_PAT_SIZE,
                              PELEM_PAT_REF_POINT,
                              PELEM_PAT_REF_POINT_VECS,
                              PELEM_EDGE_COLR_IND,
                              PELEM_EDGE_FLAG,
                              PELEM_EDGETYPE,
                              PELEM_EDGEWIDTH,
                              PELEM_TEXT_COLR_IND,
                              PELEM_CHAR_HT,
                              PELEM_CHAR_UP_VEC,
                              PELEM_TEXT_PATH,
                              PELEM_TEXT_FONT,
                              PELEM_TEXT_PREC,
                              PELEM_CHAR_EXPAN,
                              PELEM_CHAR_SPACE,
                              PELEM_TEXT_ALIGN,
                              PELEM_ANNO_CHAR_HT,
                              PELEM_ANNO_CHAR_UP_VEC,
                              PELEM_ANNO_PATH,
                              PELEM_ANNO_ALIGN,
                              PELEM_ANNO_STYLE,
                              PELEM_ADD_NAMES_SET,
                              PELEM_REMOVE_NAMES_SET,
                              PELEM_PICK_ID,
                              PELEM_VIEW_IND,
                              PELEM_LINE_IND,
                              PELEM_MARKER_IND,
                              PELEM_TEXT_IND,
                              PELEM_INT_IND,
                              PELEM_EDGE_IND,
                              PELEM_INDIV_ASF,
                              PELEM_HLHSR_ID};
  ASSERT_EQ(structure(1).size(), std::size(types));
  Pint error;
  Pstore store;
  pcreate_store(&error, &store);
  std::vector<Pelem_data> c;  // the records (pointers into the store are not kept)
  for (std::size_t i = 0; i < std::size(types); ++i) {
    Pelem_type type;
    size_t size;
    const Pint n = static_cast<Pint>(i + 1);
    pinq_elem_type_size(1, n, &error, &type, &size);
    EXPECT_EQ(type, types[i]) << "element " << n;
    Pelem_data* d = nullptr;
    pinq_elem_content(1, n, store, &error, &d);
    ASSERT_EQ(error, 0);
    switch (n) {  // one value of each content, read while the store holds it
      case 1:
        EXPECT_EQ(d->local_tran3.matrix[0][3], 8.0f);
        EXPECT_EQ(d->local_tran3.compose_type, PTYPE_PRECONCAT);
        break;
      case 2:
        EXPECT_EQ(d->local_tran.matrix[0][2], 7.0f);
        break;
      case 3:
        EXPECT_EQ(d->global_tran3[0][3], 8.0f);
        break;
      case 4:
        EXPECT_EQ(d->global_tran[0][2], 7.0f);
        break;
      case 5:
        EXPECT_EQ(d->int_data, 2);
        break;
      case 6:
        EXPECT_EQ(d->int_data, 11);
        break;
      case 7:
        ASSERT_EQ(d->appl_data.size, 3u);
        EXPECT_EQ(static_cast<const char*>(d->appl_data.data)[2], 'c');
        break;
      case 8:
      case 10:
      case 12:
        EXPECT_EQ(d->point_list3.points[1].z, 3.0f);
        break;
      case 9:
      case 11:
      case 13:
        EXPECT_EQ(d->point_list.points[1].y, 5.0f);
        break;
      case 14:
        EXPECT_EQ(d->point_list_list3.point_lists[0].points[1].y, 2.0f);
        break;
      case 15:
        EXPECT_EQ(d->point_list_list.point_lists[0].points[1].x, 4.0f);
        break;
      case 16:
        EXPECT_STREQ(d->text3.char_string, "t3");
        EXPECT_EQ(d->text3.dir[1].delta_y, 1.0f);
        break;
      case 17:
        EXPECT_STREQ(d->text.char_string, "t2");
        EXPECT_EQ(d->text.pos.y, 2.0f);
        break;
      case 18:
        EXPECT_STREQ(d->anno_text_rel3.char_string, "a3");
        EXPECT_EQ(d->anno_text_rel3.offset.delta_z, 0.3f);
        break;
      case 19:
        EXPECT_STREQ(d->anno_text_rel.char_string, "a2");
        EXPECT_EQ(d->anno_text_rel.offset.delta_y, 0.2f);
        break;
      case 21:
        EXPECT_EQ(d->int_data, PLINE_DASH);
        break;
      case 22:
        EXPECT_EQ(d->float_data, 2.5f);
        break;
      case 24:
        EXPECT_EQ(d->int_data, PMARKER_CROSS);
        break;
      case 25:
        EXPECT_EQ(d->float_data, 3.5f);
        break;
      case 27:
        EXPECT_EQ(d->int_style, PSTYLE_PAT);
        break;
      case 29:
        EXPECT_EQ(d->pat_size.size_y, 3.0f);
        break;
      case 30:
        EXPECT_EQ(d->pat_ref_point.y, 2.0f);
        break;
      case 31:
        EXPECT_EQ(d->pat_ref_point_vecs.ref_point.z, 3.0f);
        EXPECT_EQ(d->pat_ref_point_vecs.ref_vec[0].delta_x, 1.0f);
        break;
      case 33:
        EXPECT_EQ(d->edge_flag, PEDGE_ON);
        break;
      case 34:
        EXPECT_EQ(d->int_data, 3);
        break;
      case 35:
        EXPECT_EQ(d->float_data, 4.5f);
        break;
      case 37:
        EXPECT_EQ(d->float_data, 0.25f);
        break;
      case 38:
      case 46:
        EXPECT_EQ(d->char_up_vec.delta_x, 0.5f);
        break;
      case 39:
        EXPECT_EQ(d->text_path, PPATH_UP);
        break;
      case 40:
        EXPECT_EQ(d->int_data, 2);
        break;
      case 41:
        EXPECT_EQ(d->text_prec, PPREC_STROKE);
        break;
      case 42:
        EXPECT_EQ(d->float_data, 1.5f);
        break;
      case 43:
        EXPECT_EQ(d->float_data, 0.125f);
        break;
      case 44:
      case 48:
        EXPECT_EQ(d->text_align.hor, PHOR_CTR);
        EXPECT_EQ(d->text_align.vert, PVERT_HALF);
        break;
      case 45:
        EXPECT_EQ(d->float_data, 0.0625f);
        break;
      case 47:
        EXPECT_EQ(d->text_path, PPATH_LEFT);
        break;
      case 49:
        EXPECT_EQ(d->int_data, PANNO_STYLE_LEAD_LINE);
        break;
      case 50:
      case 51:
        ASSERT_EQ(d->names.num_ints, 1);
        EXPECT_EQ(d->names.ints[0], 7);
        break;
      case 59:
        EXPECT_EQ(d->asf.id, PASPECT_EDGE_COLR_IND);
        EXPECT_EQ(d->asf.source, PASF_BUNDLED);
        break;
      default:
        EXPECT_EQ(d->int_data, n) << "element " << n;
        break;  // the colour indices, styles, ids
    }
  }
  pdel_store(store);
}

TEST_F(CBinding, CellArraysAreCreatedAndInquiredWithTheBindingsParallelogramAndColourArray) {
  Pint colours[6] = {1, 2, 3, 4, 5, 6};
  const Ppat_rep array{{3, 2}, colours};
  const Pparal paral{p3(0, 0, 0), p3(3, 0, 0), p3(0, 2, 1)};
  const Prect rect{{1, 2}, {5, 4}};
  popen_struct(1);
  pcell_array3(&paral, &array);
  pcell_array(&rect, &array);
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  const auto& c3 = std::get<phigs::CellArray3>(structure(1).elements()[0]);
  EXPECT_EQ(c3.r, phigs::Point3(0, 2, 1));
  EXPECT_EQ(c3.colours, (phigs::ColourIndexArray{3, 2, {1, 2, 3, 4, 5, 6}}));
  EXPECT_EQ(std::get<phigs::CellArray>(structure(1).elements()[1]).q, phigs::Point2(5, 4));
  Pint error;
  Pstore store;
  pcreate_store(&error, &store);
  Pelem_type type;
  size_t size;
  pinq_elem_type_size(1, 1, &error, &type, &size);
  EXPECT_EQ(type, PELEM_CELL_ARRAY3);
  pinq_elem_type_size(1, 2, &error, &type, &size);
  EXPECT_EQ(type, PELEM_CELL_ARRAY);
  Pelem_data* d = nullptr;
  pinq_elem_content(1, 1, store, &error, &d);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(d->cell_array3.paral.q.x, 3.0f);
  EXPECT_EQ(d->cell_array3.paral.r.z, 1.0f);
  EXPECT_EQ(d->cell_array3.colr_array.dims.size_x, 3);
  EXPECT_EQ(d->cell_array3.colr_array.dims.size_y, 2);
  EXPECT_EQ(d->cell_array3.colr_array.colr_array[5], 6);
  pinq_elem_content(1, 2, store, &error, &d);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(d->cell_array.rect.p.y, 2.0f);
  EXPECT_EQ(d->cell_array.rect.q.x, 5.0f);
  EXPECT_EQ(d->cell_array.colr_array.colr_array[2], 3);
  pdel_store(store);
}

TEST_F(CBinding, CellArrayErrorsAre117And113AndABadListAndAddNothing) {
  Pint colours[2] = {4, -1};
  const Pparal paral{p3(0, 0, 0), p3(1, 0, 0), p3(0, 1, 0)};
  const Prect rect{{0, 0}, {1, 1}};
  const Ppat_rep negative{{-1, 2}, colours};
  const Ppat_rep badIndex{{2, 1}, colours};
  const Ppat_rep missing{{2, 1}, nullptr};
  pcell_array3(&paral, &negative);  // no structure open: 5 comes first
  popen_struct(1);
  pcell_array3(&paral, &negative);
  pcell_array(&rect, &badIndex);
  pcell_array(&rect, &missing);
  pcell_array(nullptr, &badIndex);
  ASSERT_EQ(reported.size(), 5u);
  EXPECT_EQ(reported[0].error, 5);
  EXPECT_EQ(reported[1].error, 117);
  EXPECT_EQ(reported[1].function, Pfn_cell_array3);
  EXPECT_EQ(reported[2].error, 113);
  EXPECT_EQ(reported[2].function, Pfn_cell_array);
  EXPECT_EQ(reported[3].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[4].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(structure(1).size(), 0u);
  EXPECT_EQ(Pfn_cell_array3, 20);
  EXPECT_EQ(Pfn_cell_array, 21);
}

TEST_F(CBinding, GdpsAreCreatedAndInquiredWithTheBindingsDataRecords) {
  Ppoint3 centre3 = p3(1, 2, 3);
  Ppoint ellipse[3] = {{0, 0}, {2, 0}, {0, 1}};
  Pfloat reals[2] = {7, 8};
  const Ppoint_list3 one3{1, &centre3};
  const Ppoint_list three{3, ellipse};
  Pgdp_data3 arc;
  arc.circ_arc_close = {0.5f, 0.0f, 1.5f, PGDP_CLOSE_CHORD};
  Pgdp_data other;
  other.unsupp = {2, reals};
  popen_struct(1);
  pgdp3(&one3, PGDP_CIRC_ARC_CLOSE, &arc);
  pgdp(&three, PGDP_ELLIPSE, nullptr);  // an ellipse takes no data
  pgdp(&three, 77, &other);             // not registered: stored with its reals
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  const auto& g3 = std::get<phigs::GeneralizedDrawingPrimitive3>(structure(1).elements()[0]);
  EXPECT_EQ(g3.identifier, -4);
  EXPECT_EQ(g3.data, (std::vector<double>{0.5, 0.0, 1.5, 1.0}));
  EXPECT_EQ(g3.points, (std::vector<phigs::Point3>{{1, 2, 3}}));
  EXPECT_TRUE(std::get<phigs::GeneralizedDrawingPrimitive>(structure(1).elements()[1]).data.empty());
  EXPECT_EQ(std::get<phigs::GeneralizedDrawingPrimitive>(structure(1).elements()[2]).data, (std::vector<double>{7, 8}));
  Pint error;
  Pstore store;
  pcreate_store(&error, &store);
  Pelem_type type;
  size_t size;
  pinq_elem_type_size(1, 1, &error, &type, &size);
  EXPECT_EQ(type, PELEM_GDP3);
  pinq_elem_type_size(1, 2, &error, &type, &size);
  EXPECT_EQ(type, PELEM_GDP);
  Pelem_data* d = nullptr;
  pinq_elem_content(1, 1, store, &error, &d);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(d->gdp3.id, PGDP_CIRC_ARC_CLOSE);
  EXPECT_EQ(d->gdp3.point_list.num_points, 1);
  EXPECT_EQ(d->gdp3.point_list.points[0].z, 3.0f);
  EXPECT_EQ(d->gdp3.data.circ_arc_close.radius, 0.5f);
  EXPECT_EQ(d->gdp3.data.circ_arc_close.end_ang, 1.5f);
  EXPECT_EQ(d->gdp3.data.circ_arc_close.close, PGDP_CLOSE_CHORD);
  pinq_elem_content(1, 2, store, &error, &d);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(d->gdp.id, PGDP_ELLIPSE);
  EXPECT_EQ(d->gdp.point_list.points[1].x, 2.0f);
  pinq_elem_content(1, 3, store, &error, &d);
  ASSERT_EQ(error, 0);
  ASSERT_EQ(d->gdp.data.unsupp.num_floats, 2);
  EXPECT_EQ(d->gdp.data.unsupp.floats[1], 8.0f);
  pdel_store(store);
}

TEST_F(CBinding, GdpErrorsAreMinus102AndABadListAndAddNothing) {
  Ppoint3 centre = p3(0, 0, 0);
  const Ppoint_list3 one{1, &centre};
  const Ppoint_list3 missingPoints{2, nullptr};
  Pgdp_data3 circle;
  circle.circle.radius = std::numeric_limits<Pfloat>::infinity();
  Pgdp_data3 missingReals;
  missingReals.unsupp = {3, nullptr};
  pgdp3(&one, PGDP_CIRCLE, &circle);  // no structure open: 5 comes first
  popen_struct(1);
  pgdp3(&one, PGDP_CIRCLE, &circle);
  pgdp3(&one, PGDP_CIRCLE, nullptr);
  pgdp3(&missingPoints, PGDP_ELLIPSE, nullptr);
  pgdp3(&one, 5, &missingReals);
  ASSERT_EQ(reported.size(), 5u);
  EXPECT_EQ(reported[0].error, 5);
  EXPECT_EQ(reported[1].error, -102);
  EXPECT_EQ(reported[1].function, Pfn_gdp3);
  EXPECT_EQ(reported[2].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[3].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[4].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(structure(1).size(), 0u);
  EXPECT_EQ(Pfn_gdp3, 22);
  EXPECT_EQ(Pfn_gdp, 23);
}

TEST_F(CBinding, StructureFunctionsEditTheStoreAsTheCppApiDoes) {
  popen_struct(1);
  for (int label : {1, 2, 3, 4, 5}) plabel(label);
  pset_elem_ptr(2);
  poffset_elem_ptr(1);
  pset_edit_mode(PEDIT_REPLACE);
  plabel(30);  // replaces element 3
  pset_edit_mode(PEDIT_INSERT);
  pset_elem_ptr(0);
  pset_elem_ptr_label(4);
  pdel_elem();  // deletes LABEL 4
  pdel_elem_range(1, 1);
  pset_elem_ptr(0);
  pdel_elems_labels(2, 5);  // deletes LABEL 30; EP on LABEL 2
  pexec_struct(2);          // inserted after it
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  std::vector<phigs::Element> expected = {phigs::Label{2}, phigs::ExecuteStructure{phigs::StructureId{2}},
                                          phigs::Label{5}};
  EXPECT_EQ(structure(1).elements(), expected);

  popen_struct(3);
  pcopy_all_elems_struct(1);
  pclose_struct();
  EXPECT_EQ(structure(3).elements(), expected);
  pchange_struct_id(3, 4);  // 3 becomes 4
  EXPECT_FALSE(ph().store().exists(phigs::StructureId{3}));
  pchange_struct_refs(2, 5);  // EXECUTE 2 becomes EXECUTE 5
  EXPECT_EQ(std::get<phigs::ExecuteStructure>(structure(1).elements().at(1)).structure, phigs::StructureId{5});
  pchange_struct_id_refs(5, 6);
  EXPECT_EQ(std::get<phigs::ExecuteStructure>(structure(4).elements().at(1)).structure, phigs::StructureId{6});
  pempty_struct(4);
  EXPECT_EQ(structure(4).size(), 0u);
  pdel_struct(4);
  EXPECT_FALSE(ph().store().exists(phigs::StructureId{4}));
  pdel_struct_net(1, PFLAG_DEL);
  EXPECT_FALSE(ph().store().exists(phigs::StructureId{1}));
  EXPECT_FALSE(ph().store().exists(phigs::StructureId{6}));
  pempty_struct(7);
  pdel_all_structs();
  EXPECT_TRUE(ph().inquireStructureIdentifiers().empty());
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, WorkstationFunctionsChangeTheWorkstationState) {
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  popen_ws(2, nullptr, PHIGS_WS_TYPE_TRACE);
  pempty_struct(1);
  ppost_struct(1, 1, 0.5f);
  ppost_struct(2, 1, 0.5f);
  Pint ids[4];
  Pint_list list{0, ids};
  Pint error, total;
  pinq_wss_posted(1, 4, 0, &error, &list, &total);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(list.num_ints, 2);
  EXPECT_EQ(ids[1], 2);
  pinq_open_wss(4, 0, &error, &list, &total);
  EXPECT_EQ(total, 2);
  punpost_struct(1, 1);
  punpost_all_structs(2);
  pinq_wss_posted(1, 4, 0, &error, &list, &total);
  EXPECT_EQ(total, 0);
  const phigs::Workstation& ws = *ph().workstation(phigs::WorkstationId{1});
  const Plimit3 window{0, 0.5f, 0, 0.5f, 0, 1};
  pset_ws_win3(1, &window);
  EXPECT_EQ(ws.window().xmax, 0.5);
  const Plimit3 viewport{0, 0.5f, 0, 0.25f, 0, 1};
  pset_ws_vp3(1, &viewport);
  EXPECT_EQ(ws.viewport().ymax, 0.25);
  Pint incl[] = {4};
  const Pfilter filter{{1, incl}, {0, nullptr}};
  pset_highl_filter(1, &filter);
  EXPECT_TRUE(ws.highlightingFilter().inclusion.contains(4));
  Pint colours[4] = {1, 2, 3, 4};
  const Ppat_rep pattern{{2, 2}, colours};
  pset_pat_rep(1, 2, &pattern);
  EXPECT_EQ(ws.realizedPattern(2).colours, (std::vector<int>{1, 2, 3, 4}));
  Pstore store;
  pcreate_store(&error, &store);
  Ppat_rep* got = nullptr;
  pinq_pat_rep(1, 2, PINQ_SET, store, &error, &got);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(got->dims.size_x, 2);
  EXPECT_EQ(got->colr_array[3], 4);
  pinq_pat_rep(1, 3, PINQ_SET, store, &error, &got);
  EXPECT_EQ(error, 101);
  pinq_pat_rep(1, 0, PINQ_REALIZED, store, &error, &got);
  EXPECT_EQ(error, 112);
  pdel_store(store);
  const Plimit window2{0.25f, 0.75f, 0, 1};
  pset_ws_win(1, &window2);  // z as it was
  EXPECT_EQ(ws.window().xmin, 0.25);
  EXPECT_EQ(ws.window().zmax, 1.0);
  const Plimit viewport2{0, 0.5f, 0, 0.5f};
  pset_ws_vp(1, &viewport2);
  Plimit3 req_win, cur_win, req_vp, cur_vp;
  Pupd_st upd;
  pinq_ws_tran3(1, &error, &upd, &req_win, &cur_win, &req_vp, &cur_vp);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(upd, PUPD_NOT_PEND);
  EXPECT_EQ(cur_win.x_max, 0.75f);
  EXPECT_EQ(req_vp.y_max, 0.5f);
  pinq_ws_tran3(9, &error, &upd, &req_win, &cur_win, &req_vp, &cur_vp);
  EXPECT_EQ(error, 54);
  Plimit req_win2, cur_win2, req_vp2, cur_vp2;
  pinq_ws_tran(1, &error, &upd, &req_win2, &cur_win2, &req_vp2, &cur_vp2);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(upd, PUPD_NOT_PEND);
  EXPECT_EQ(cur_win2.x_min, 0.25f);
  EXPECT_EQ(req_win2.x_max, 0.75f);
  EXPECT_EQ(cur_vp2.y_max, 0.5f);
  pinq_ws_tran(9, &error, &upd, &req_win2, &cur_win2, &req_vp2, &cur_vp2);
  EXPECT_EQ(error, 54);
  Pint inds[3];
  Pint_list ind_list{0, inds};
  pinq_list_pat_inds(1, 3, 0, &error, &ind_list, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 2);  // pattern 1 (predefined) and 2
  EXPECT_EQ(inds[1], 2);
  pinq_list_colr_inds(1, 3, 254, &error, &ind_list, &total);
  EXPECT_EQ(total, 256);  // the predefined table
  ASSERT_EQ(ind_list.num_ints, 2);
  EXPECT_EQ(inds[1], 255);
  pinq_list_view_inds(1, 3, 0, &error, &ind_list, &total);
  EXPECT_EQ(total, 1);  // view 0
  pcreate_store(&error, &store);
  void* conn = nullptr;
  Pint type = 0;
  pinq_ws_conn_type(1, store, &error, &conn, &type);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(type, PHIGS_WS_TYPE_TRACE);
  EXPECT_STREQ(static_cast<const char*>(conn), "");
  pdel_store(store);
  pset_disp_upd_st(1, PDEFER_WAIT, PMODE_NIVE);
  EXPECT_EQ(ws.deferralMode(), phigs::DeferralMode::Wait);
  pset_disp_upd_st(1, PDEFER_ASAP, static_cast<Pmod_mode>(3));
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 2202);
  EXPECT_EQ(ws.deferralMode(), phigs::DeferralMode::Wait);
  reported.clear();
  const auto& trace = dynamic_cast<const phigs::TraceWorkstation&>(ws);
  pupd_ws(1, PFLAG_POSTPONE);  // nothing is drawn
  EXPECT_EQ(trace.updates(), 0);
  pupd_ws(1, PFLAG_PERFORM);
  EXPECT_EQ(trace.updates(), 1);
  predraw_all_structs(1, PFLAG_COND);
  EXPECT_EQ(trace.updates(), 2);
  const Pfilter pick{{0, nullptr}, {0, nullptr}};
  pset_pick_filter(1, 5, &pick);  // any pick device number: the workstation has one
  EXPECT_TRUE(reported.empty());
  pupd_ws(1, static_cast<Pregen_flag>(5));
  pclose_ws(2);
  pclose_ws(2);
  ASSERT_EQ(reported.size(), 2u);
  EXPECT_EQ(reported[0].error, 2202);
  EXPECT_EQ(reported[1].error, 54);
  EXPECT_EQ(reported[1].function, Pfn_close_ws);
  Pws_st st;
  pinq_ws_st(&st);
  EXPECT_EQ(st, PWS_ST_WSOP);
}

TEST(CBindingMatrix, TheUtilitiesAreTheCppOnes) {
  Pint error = -1;
  Pmatrix3 m;
  Pmatrix m2, n2, r2;
  const Pvec v2{2, 3};
  ptranslate(&v2, &error, m2);
  EXPECT_EQ(m2[0][2], 2.0f);
  EXPECT_EQ(m2[1][2], 3.0f);
  pscale(&v2, &error, n2);
  EXPECT_EQ(n2[1][1], 3.0f);
  pcompose_matrix(m2, n2, &error, r2);  // T.S
  const Ppoint one{1, 1};
  Ppoint out2{};
  ptran_point(&one, r2, &error, &out2);
  EXPECT_FLOAT_EQ(out2.x, 4);
  EXPECT_FLOAT_EQ(out2.y, 6);
  protate(static_cast<Pfloat>(3.14159265358979 / 2), &error, m2);
  EXPECT_NEAR(m2[1][0], 1, 1e-7);  // x axis onto y
  protate_x(0.5f, &error, m);
  EXPECT_FLOAT_EQ(m[2][1], static_cast<float>(std::sin(0.5f)));
  protate_y(0.5f, &error, m);
  EXPECT_FLOAT_EQ(m[0][2], static_cast<float>(std::sin(0.5f)));
  const Ppoint3 fixed{1, 0, 0};
  const Pvec3 shift{0, 0, 1}, unit{1, 1, 1}, twice{2, 2, 2};
  pbuild_tran_matrix3(&fixed, &shift, 0, 0, 0, &twice, &error, m);
  const phigs::Matrix4 expected = phigs::buildTransformationMatrix3({1, 0, 0}, {0, 0, 1}, 0, 0, 0, {2, 2, 2});
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(m[r][c], static_cast<float>(phigs::entry(expected, r, c)));
  Pmatrix3 composed;
  pcompose_tran_matrix3(m, &fixed, &shift, 0, 0, 0, &unit, &error, composed);  // BUILD(shift).m
  EXPECT_FLOAT_EQ(composed[2][3], 2);
  const Ppoint fixed2{0, 0};
  const Pvec zero2{0, 0}, scale2{3, 3};
  pbuild_tran_matrix(&fixed2, &zero2, 0, &scale2, &error, m2);
  EXPECT_EQ(m2[0][0], 3.0f);
  pcompose_tran_matrix(m2, &fixed2, &v2, 0, &scale2, &error, n2);
  EXPECT_EQ(n2[0][0], 9.0f);
  EXPECT_EQ(n2[0][2], 2.0f);
  Pview_map3 map{};
  map.win = {0, 1, 0, 1};
  map.proj_vp = {0, 1, 0, 1, 0, 1};
  map.proj_type = PTYPE_PARAL;
  map.proj_ref_point = {0.5f, 0.5f, 5};
  map.view_plane = 0;
  map.back_plane = 0;
  map.front_plane = 1;
  peval_view_map_matrix3(&map, &error, m);
  EXPECT_EQ(error, 0);
  map.win = {1, 0, 0, 1};
  peval_view_map_matrix3(&map, &error, m);
  EXPECT_EQ(error, 151);
  const Ppoint3 vrp{0, 0, 0};
  const Pvec3 vpn{0, 0, 1}, vup{0, 1, 0};
  peval_view_ori_matrix3(&vrp, &vpn, &vup, &error, m);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(m[0][0], 1.0f);
}

// ---- Workstation description table

TEST_F(CBinding, TheDescriptionTableInquiriesAnswerForTheBindingsTypes) {
  Pint error = -1, total = 0;
  Pint types[4] = {};
  Pint_list list{0, types};
  pinq_list_avail_ws_types(4, 0, &error, &list, &total);
  EXPECT_EQ(error, 0);
#ifdef PHIGS_C_WITH_VTK
  ASSERT_EQ(total, 3);
  EXPECT_EQ(types[0], PHIGS_WS_TYPE_WINDOW);
  EXPECT_EQ(types[1], PHIGS_WS_TYPE_OFFSCREEN);
#else
  ASSERT_EQ(total, 1);
#endif
  EXPECT_EQ(types[total - 1], PHIGS_WS_TYPE_TRACE);
  pinq_list_avail_ws_types(4, total, &error, &list, &total);
  EXPECT_EQ(error, 2201);

  Pws_cat cat = PCAT_MI;
  pinq_ws_cat(PHIGS_WS_TYPE_TRACE, &error, &cat);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(cat, PCAT_OUT);
  Pws_class cls = PCLASS_VEC;
  pinq_ws_class(PHIGS_WS_TYPE_TRACE, &error, &cls);
  EXPECT_EQ(cls, PCLASS_OTHER);
  Pnum_in num{};
  pinq_num_avail_in(PHIGS_WS_TYPE_TRACE, &error, &num);
  EXPECT_EQ(error, 61);  // the trace workstation takes no input
  Pint n = -1;
  pinq_num_disp_pris(PHIGS_WS_TYPE_TRACE, &error, &n);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(n, 0);
  Pdefer_mode def = PDEFER_WAIT;
  Pmod_mode mod = PMODE_NIVE;
  pinq_def_disp_upd_st(PHIGS_WS_TYPE_TRACE, &error, &def, &mod);
  EXPECT_EQ(def, PDEFER_ASAP);
  EXPECT_EQ(mod, PMODE_UQUM);
  Pdyns_ws_attrs attrs{};
  pinq_dyns_ws_attrs(PHIGS_WS_TYPE_TRACE, &error, &attrs);
  EXPECT_EQ(attrs.colr_rep, PDYN_IRG);
  Pdyns_structs dyns{};
  pinq_dyns_structs(PHIGS_WS_TYPE_TRACE, &error, &dyns);
  EXPECT_EQ(dyns.content, PDYN_IRG);

  // The tables are those of a workstation opened with the type.
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  ASSERT_TRUE(reported.empty());
  Pws_st_tables lengths{};
  pinq_ws_st_table(PHIGS_WS_TYPE_TRACE, &error, &lengths);
  EXPECT_EQ(error, 0);
  const auto cxx = ph().inquireWorkstationStateTableLengths("c-trace").value;
  EXPECT_EQ(lengths.colr_reps, cxx.colours);
  EXPECT_EQ(lengths.view_reps, cxx.views);
  EXPECT_EQ(lengths.pat_reps, cxx.patterns);
  EXPECT_EQ(lengths.line_bundles, 20);  // what SET POLYLINE REPRESENTATION takes before 103
  EXPECT_EQ(lengths.mark_bundles, cxx.polymarkerBundles);
  EXPECT_EQ(lengths.text_bundles, cxx.textBundles);
  EXPECT_EQ(lengths.int_bundles, cxx.interiorBundles);
  EXPECT_EQ(lengths.edge_bundles, cxx.edgeBundles);
  Pcolr_facs facs{};
  pinq_colr_facs(PHIGS_WS_TYPE_TRACE, &error, &facs);
  EXPECT_EQ(facs.num_pred_inds, 256);
  EXPECT_EQ(facs.colr_avail, PAVAIL_COLR);
  EXPECT_FLOAT_EQ(facs.prim_colrs[0].cieluv_x, 0.64f);
  Pcolr_rep rep{};
  pinq_pred_colr_rep(PHIGS_WS_TYPE_TRACE, 2, &error, &rep);
  EXPECT_EQ(error, 0);
  Pcolr_rep realized{};
  pinq_colr_rep(1, 2, PINQ_REALIZED, &error, &realized);
  EXPECT_EQ(rep.rgb.red, realized.rgb.red);
  EXPECT_EQ(rep.rgb.green, realized.rgb.green);
  pinq_pred_colr_rep(PHIGS_WS_TYPE_TRACE, 256, &error, &rep);
  EXPECT_EQ(error, 102);
  pinq_pred_colr_rep(PHIGS_WS_TYPE_TRACE, -1, &error, &rep);
  EXPECT_EQ(error, 113);
  pinq_view_facs(PHIGS_WS_TYPE_TRACE, &error, &n);
  EXPECT_EQ(n, 1);
  Pview_rep3 view{};
  pinq_pred_view_rep(PHIGS_WS_TYPE_TRACE, 0, &error, &view);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(view.ori_matrix[0][0], 1.0f);
  EXPECT_EQ(view.xy_clip, PIND_CLIP);
  pinq_pred_view_rep(PHIGS_WS_TYPE_TRACE, 1, &error, &view);
  EXPECT_EQ(error, 101);
  Pstore store = nullptr;
  pcreate_store(&error, &store);
  Ppat_rep* pattern = nullptr;
  pinq_pred_pat_rep(PHIGS_WS_TYPE_TRACE, 1, store, &error, &pattern);
  ASSERT_EQ(error, 0);
  ASSERT_NE(pattern, nullptr);
  EXPECT_EQ(pattern->dims.size_x, 2);
  EXPECT_EQ(pattern->colr_array[0], 1);
  pinq_pred_pat_rep(PHIGS_WS_TYPE_TRACE, 2, store, &error, &pattern);
  EXPECT_EQ(error, 102);
  pinq_pred_pat_rep(PHIGS_WS_TYPE_TRACE, 1, nullptr, &error, &pattern);
  EXPECT_EQ(error, 2203);
  pdel_store(store);
  pinq_pat_facs(PHIGS_WS_TYPE_TRACE, &error, &n);
  EXPECT_EQ(n, 1);
  EXPECT_TRUE(reported.empty());  // inquiries never call the handler
}

TEST_F(CBinding, AnUnknownTypeIsError52ForTheDescriptionInquiries) {
  Pint error = -1, n = 7;
  Pws_cat cat = PCAT_MI;
  pinq_ws_cat(4242, &error, &cat);
  EXPECT_EQ(error, 52);
  EXPECT_EQ(cat, PCAT_MI);  // untouched
  pinq_num_disp_pris(4242, &error, &n);
  EXPECT_EQ(error, 52);
  Pdisp_space_size3 size{};
  pinq_disp_space_size3(4242, &error, &size);
  EXPECT_EQ(error, 52);
  pinq_pat_facs(4242, &error, &n);
  EXPECT_EQ(error, 52);
  EXPECT_EQ(n, 7);
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, PhigsFacilitiesAreTheLimitsTheFunctionsKeep) {
  Pint error = -1, ws = 0, ar = 0, names = 0, total = 0, norm = -1, inv = -1;
  Pint sets[2] = {};
  Pint_list list{0, sets};
  pinq_phigs_facs(2, 0, &error, &ws, &ar, &names, &list, &total, &norm, &inv);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(total, 1);
  EXPECT_EQ(sets[0], PCS_ASCII);
  EXPECT_EQ(norm, std::numeric_limits<Pint>::max());  // INCREMENTAL SPATIAL SEARCH takes lists of any length
  EXPECT_EQ(inv, std::numeric_limits<Pint>::max());
  EXPECT_EQ(names, phigs::NameSet::capacity);
  // ar archive files open; one more is error 401.
  std::vector<std::string> paths;
  for (int i = 0; i <= ar; ++i) {
    paths.push_back(::testing::TempDir() + "phigs_c_facs_" + std::to_string(i) + ".phs");
    std::filesystem::remove(paths.back());
    popen_ar_file(i + 1, paths.back().c_str());
  }
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 401);
  for (int i = 0; i < ar; ++i) pclose_ar_file(i + 1);
  for (const auto& p : paths) std::filesystem::remove(p);
  reported.clear();
  // ws workstations open; one more is error 63.
  for (int i = 0; i <= ws; ++i) popen_ws(i + 1, nullptr, PHIGS_WS_TYPE_TRACE);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 63);
}

TEST_F(CBinding, DisplayUpdateStateKeepsTheModesAndTheVisualState) {
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  pset_disp_upd_st(1, PDEFER_BNIL, PMODE_UWOR);
  Pint error = -1;
  Pdefer_mode def = PDEFER_ASAP;
  Pmod_mode mod = PMODE_UQUM;
  Pdisp_surf_empty empty = PSURF_NOT_EMPTY;
  Pvisual_st visual = PVISUAL_ST_SIMULATED;
  pinq_disp_upd_st(1, &error, &def, &mod, &empty, &visual);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(def, PDEFER_BNIL);
  EXPECT_EQ(mod, PMODE_UWOR);
  EXPECT_EQ(empty, PSURF_EMPTY);  // the trace workstation draws nothing
  EXPECT_EQ(visual, PVISUAL_ST_CORRECT);
  ppost_struct(1, 5, 0.5f);
  pinq_disp_upd_st(1, &error, &def, &mod, &empty, &visual);
  EXPECT_EQ(visual, PVISUAL_ST_DEFER);
  pupd_ws(1, PFLAG_PERFORM);
  pinq_disp_upd_st(1, &error, &def, &mod, &empty, &visual);
  EXPECT_EQ(visual, PVISUAL_ST_CORRECT);
  ASSERT_TRUE(reported.empty());
  pset_disp_upd_st(1, PDEFER_ASAP, static_cast<Pmod_mode>(7));
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 2202);
  EXPECT_EQ(reported[0].function, Pfn_set_disp_upd_st);
  pinq_disp_upd_st(1, &error, &def, &mod, &empty, &visual);
  EXPECT_EQ(def, PDEFER_BNIL);  // unchanged
  EXPECT_EQ(mod, PMODE_UWOR);
  pinq_disp_upd_st(2, &error, &def, &mod, &empty, &visual);
  EXPECT_EQ(error, 54);
}

#ifdef PHIGS_C_WITH_VTK
TEST_F(CBinding, TheGseAndTheGdpAndGseInquiriesFollowTheDescription) {
  Pint error = -1;
  Pint ids[8] = {};
  Pint_list list{0, ids};
  Pint total = 0;
  pinq_list_avail_gdp3(PHIGS_WS_TYPE_OFFSCREEN, 8, 0, &error, &list, &total);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(total, 6);
  EXPECT_EQ(std::vector<Pint>(ids, ids + list.num_ints), (std::vector<Pint>{-2, -3, -4, -8, -9, -10}));
  pinq_list_avail_gdp(PHIGS_WS_TYPE_OFFSCREEN, 2, 4, &error, &list, &total);  // from the fifth, two
  EXPECT_EQ(error, 0);
  EXPECT_EQ(list.num_ints, 2);
  EXPECT_EQ(ids[0], PGDP_ELL_ARC);
  pinq_list_avail_gdp3(PHIGS_WS_TYPE_TRACE, 8, 0, &error, &list, &total);  // the trace type draws none
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 0);
  Pint count = -1;
  Pattrs attrs[5] = {};
  pinq_gdp3(PHIGS_WS_TYPE_OFFSCREEN, PGDP_CIRC_ARC_CLOSE, &error, &count, attrs);
  ASSERT_EQ(error, 0);
  ASSERT_EQ(count, 2);
  EXPECT_EQ(attrs[0], PATTR_INT);
  EXPECT_EQ(attrs[1], PATTR_EDGE);
  pinq_gdp(PHIGS_WS_TYPE_OFFSCREEN, PGDP_CIRC_ARC, &error, &count, attrs);
  EXPECT_EQ(count, 1);
  EXPECT_EQ(attrs[0], PATTR_LINE);
  count = -1;
  pinq_gdp3(PHIGS_WS_TYPE_TRACE, PGDP_CIRCLE, &error, &count, attrs);
  EXPECT_EQ(error, 64);
  EXPECT_EQ(count, -1);  // nothing written
  pinq_gdp3(PHIGS_WS_TYPE_OFFSCREEN, 7, &error, &count, attrs);
  EXPECT_EQ(error, 64);
  pinq_list_avail_gse(PHIGS_WS_TYPE_OFFSCREEN, 8, 0, &error, &list, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 0);
  pinq_list_avail_gse(99, 8, 0, &error, &list, &total);
  EXPECT_EQ(error, 52);
  Pgse_id_dep facs[2] = {};
  Pgse_id_dep_list gses{-1, facs};
  pinq_gse_facs(2, 0, &error, &gses, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 0);
  EXPECT_EQ(gses.num_id_facs, 0);
  // The element: stored with its bytes, given back as unsupp.
  char bytes[3] = {'a', '\0', 'b'};
  Pgse_data record;
  record.unsupp = {3, bytes};
  popen_struct(1);
  pgse(-1, &record);
  Pgse_data broken;
  broken.unsupp = {2, nullptr};
  pgse(-1, &broken);
  pclose_struct();
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[0].function, Pfn_gse);
  ASSERT_EQ(structure(1).size(), 1u);
  EXPECT_EQ(std::get<phigs::GeneralizedStructureElement>(structure(1).elements()[0]),
            (phigs::GeneralizedStructureElement{-1, std::string("a\0b", 3)}));
  Pstore store;
  pcreate_store(&error, &store);
  Pelem_type type;
  size_t size;
  pinq_elem_type_size(1, 1, &error, &type, &size);
  EXPECT_EQ(type, PELEM_GSE);
  Pelem_data* d = nullptr;
  pinq_elem_content(1, 1, store, &error, &d);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(d->gse.id, -1);
  ASSERT_EQ(d->gse.data.unsupp.size, 3u);
  EXPECT_EQ(static_cast<const char*>(d->gse.data.unsupp.data)[2], 'b');
  pdel_store(store);
  EXPECT_EQ(Pfn_gse, 95);
}

TEST_F(CBinding, TheOffscreenTypesDescriptionIsItsSurfaceAndDevices) {
  Pint error = -1;
  Pdisp_space_size3 size{};
  pinq_disp_space_size3(PHIGS_WS_TYPE_OFFSCREEN, &error, &size);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(size.dc_units, PDC_OTHER);
  EXPECT_EQ(size.size_dc.size_x, 1.0f);
  Pdisp_space_size size2{};
  pinq_disp_space_size(PHIGS_WS_TYPE_OFFSCREEN, &error, &size2);
  EXPECT_EQ(size2.size_raster.size_x, size.size_raster.size_x);
  popen_ws(1, "", PHIGS_WS_TYPE_OFFSCREEN);
  ASSERT_TRUE(reported.empty());
  auto& ws = dynamic_cast<phigs::vtk::VtkWorkstation&>(*ph().workstation(phigs::WorkstationId{1}));
  EXPECT_EQ(size.size_raster.size_x, ws.width());
  EXPECT_EQ(size.size_raster.size_y, ws.height());
  Pws_cat cat = PCAT_MI;
  pinq_ws_cat(PHIGS_WS_TYPE_OFFSCREEN, &error, &cat);
  EXPECT_EQ(cat, PCAT_OUTIN);
  Pnum_in num{};
  pinq_num_avail_in(PHIGS_WS_TYPE_OFFSCREEN, &error, &num);
  EXPECT_EQ(error, 0);
  const auto counts = ws.inputDeviceCounts();
  EXPECT_EQ(num.loc, counts[0]);
  EXPECT_EQ(num.pick, counts[4]);
  EXPECT_EQ(num.string, counts[5]);
  Pint styles[4] = {};
  Pint_list list{0, styles};
  Pint total = 0, heights = -1;
  Pfloat low = -1, high = -1;
  pinq_anno_facs(PHIGS_WS_TYPE_OFFSCREEN, 4, 0, &error, &list, &total, &heights, &low, &high);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(list.num_ints, 2);
  EXPECT_EQ(styles[0], PANNO_STYLE_UNCONNECTED);
  EXPECT_EQ(styles[1], PANNO_STYLE_LEAD_LINE);
  EXPECT_EQ(heights, 0);
}

TEST_F(CBinding, HlhsrModeIsRequestedThenCurrentAtTheUpdateAndUnavailableModesAreIgnored) {
  Pint error = -1, ids[2] = {}, modes[2] = {}, totalIds = 0, totalModes = 0;
  Pint_list idList{0, ids}, modeList{0, modes};
  pinq_hlhsr_facs(PHIGS_WS_TYPE_OFFSCREEN, 2, 0, &error, &idList, &totalIds, &modeList, &totalModes);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(idList.num_ints, 2);
  EXPECT_EQ(ids[0], PHIGS_HLHSR_ID_OFF);
  EXPECT_EQ(ids[1], PHIGS_HLHSR_ID_ON);
  ASSERT_EQ(modeList.num_ints, 2);
  EXPECT_EQ(modes[0], PHIGS_HLHSR_MODE_NONE);
  EXPECT_EQ(modes[1], PHIGS_HLHSR_MODE_ZBUFF);
  pinq_hlhsr_facs(PHIGS_WS_TYPE_TRACE, 1, 1, &error, &idList, &totalIds, &modeList, &totalModes);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(totalModes, 2);  // the trace workstation keeps either mode (it hides nothing)
  ASSERT_EQ(modeList.num_ints, 1);
  EXPECT_EQ(modes[0], PHIGS_HLHSR_MODE_ZBUFF);
  popen_ws(1, "", PHIGS_WS_TYPE_OFFSCREEN);
  Pupd_st state = PUPD_PEND;
  Pint current = -1, requested = -1;
  pinq_hlhsr_mode(1, &error, &state, &current, &requested);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(state, PUPD_NOT_PEND);
  EXPECT_EQ(current, PHIGS_HLHSR_MODE_NONE);
  pset_hlhsr_mode(1, PHIGS_HLHSR_MODE_ZBUFF);
  pinq_hlhsr_mode(1, &error, &state, &current, &requested);
  EXPECT_EQ(state, PUPD_PEND);
  EXPECT_EQ(current, PHIGS_HLHSR_MODE_NONE);
  EXPECT_EQ(requested, PHIGS_HLHSR_MODE_ZBUFF);
  pupd_ws(1, PFLAG_PERFORM);
  pinq_hlhsr_mode(1, &error, &state, &current, &requested);
  EXPECT_EQ(state, PUPD_NOT_PEND);
  EXPECT_EQ(current, PHIGS_HLHSR_MODE_ZBUFF);
  ASSERT_TRUE(reported.empty());
  pset_hlhsr_mode(1, 7);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 111);
  EXPECT_EQ(reported[0].function, Pfn_set_hlhsr_mode);
  pinq_hlhsr_mode(1, &error, &state, &current, &requested);
  EXPECT_EQ(requested, PHIGS_HLHSR_MODE_ZBUFF);  // unchanged
  EXPECT_EQ(state, PUPD_NOT_PEND);
  pset_hlhsr_mode(2, PHIGS_HLHSR_MODE_NONE);
  EXPECT_EQ(reported.back().error, 54);
  pinq_hlhsr_mode(2, &error, &state, &current, &requested);
  EXPECT_EQ(error, 54);
}
#endif

TEST_F(CBinding, TheColourModelSaysHowTheTableIsReadAndUnavailableModelsAreIgnored) {
  Pint error = -1, models[4] = {}, total = 0, def = 0;
  Pint_list list{0, models};
  pinq_colr_model_facs(PHIGS_WS_TYPE_TRACE, 4, 0, &error, &list, &total, &def);
  EXPECT_EQ(error, 0);
  ASSERT_EQ(list.num_ints, 4);
  EXPECT_EQ(total, 4);
  EXPECT_EQ(models[0], PMODEL_RGB);
  EXPECT_EQ(models[1], PMODEL_CIELUV);
  EXPECT_EQ(models[2], PMODEL_HSV);
  EXPECT_EQ(models[3], PMODEL_HLS);
  EXPECT_EQ(def, PMODEL_RGB);
  Pint model = -1;
  pinq_colr_model(1, &error, &model);
  EXPECT_EQ(error, 3);  // no workstation open
  popen_ws(1, "", PHIGS_WS_TYPE_TRACE);
  pinq_colr_model(1, &error, &model);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(model, PMODEL_RGB);
  pset_colr_model(1, PMODEL_HSV);
  pinq_colr_model(1, &error, &model);
  EXPECT_EQ(model, PMODEL_HSV);
  Pcolr_rep rep{};
  rep.hsv = {0.5f, 1.0f, 0.8f};
  pset_colr_rep(1, 20, &rep);
  Pcolr_rep back{};
  pinq_colr_rep(1, 20, PINQ_SET, &error, &back);
  EXPECT_EQ(error, 0);
  EXPECT_NEAR(back.hsv.hue, 0.5, 1e-6);
  EXPECT_NEAR(back.hsv.satur, 1.0, 1e-6);
  EXPECT_NEAR(back.hsv.value, 0.8, 1e-6);
  pset_colr_model(1, PMODEL_RGB);
  pinq_colr_rep(1, 20, PINQ_REALIZED, &error, &back);
  EXPECT_NEAR(back.rgb.red, 0.0, 1e-6);
  EXPECT_NEAR(back.rgb.green, 0.8, 1e-6);
  EXPECT_NEAR(back.rgb.blue, 0.8, 1e-6);
  ASSERT_TRUE(reported.empty());
  pset_colr_model(1, 9);
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 110);
  EXPECT_EQ(reported[0].function, Pfn_set_colr_model);
  pinq_colr_model(1, &error, &model);
  EXPECT_EQ(model, PMODEL_RGB);  // unchanged
  pset_colr_model(2, PMODEL_HSV);
  EXPECT_EQ(reported.back().error, 54);
}

}  // namespace

// ---- Modelling clipping

TEST_F(CBinding, ModellingClippingElementsKeepTheirContent) {
  Phalf_space3 spaces3[2] = {{p3(0.5f, 0, 0), {-1, 0, 0}}, {p3(0, 0, 2), {0, 0.5f, 1}}};
  const Phalf_space_list3 list3{2, spaces3};
  Phalf_space spaces[1] = {{{0.25f, 1}, {0, -1}}};
  const Phalf_space_list list{1, spaces};
  popen_struct(1);
  pset_model_clip_vol3(PMC_INTERSECT, &list3);
  pset_model_clip_vol(PMC_REPLACE, &list);
  pset_model_clip_ind(PIND_CLIP);
  prestore_model_clip_vol();
  pclose_struct();
  ASSERT_TRUE(reported.empty());
  using namespace phigs;
  const auto& e = structure(1).elements();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0], Element(SetModellingClippingVolume3{ModellingClippingOperator::Intersect,
                                                      {{{0.5, 0, 0}, {-1, 0, 0}}, {{0, 0, 2}, {0, 0.5, 1}}}}));
  EXPECT_EQ(e[1], Element(SetModellingClippingVolume{ModellingClippingOperator::Replace, {{{0.25, 1}, {0, -1}}}}));
  EXPECT_EQ(e[2], Element(SetModellingClippingIndicator{ClippingIndicator::Clip}));
  EXPECT_EQ(e[3], Element(RestoreModellingClippingVolume{}));
  const Pelem_type expected[] = {PELEM_MODEL_CLIP_VOL3, PELEM_MODEL_CLIP_VOL, PELEM_MODEL_CLIP_IND,
                                 PELEM_RESTORE_MODEL_CLIP_VOL};
  Pstore store;
  Pint error;
  pcreate_store(&error, &store);
  for (int i = 0; i < 4; ++i) {
    Pelem_type type;
    size_t size;
    pinq_elem_type_size(1, i + 1, &error, &type, &size);
    EXPECT_EQ(type, expected[i]) << "element " << i + 1;
  }
  Pelem_data* d = nullptr;
  pinq_elem_content(1, 1, store, &error, &d);
  ASSERT_EQ(error, 0);
  EXPECT_EQ(d->model_clip3.op, PMC_INTERSECT);
  ASSERT_EQ(d->model_clip3.half_spaces.num_half_spaces, 2);
  EXPECT_EQ(d->model_clip3.half_spaces.half_spaces[0].point.x, 0.5f);
  EXPECT_EQ(d->model_clip3.half_spaces.half_spaces[1].norm.delta_y, 0.5f);
  pinq_elem_content(1, 2, store, &error, &d);
  EXPECT_EQ(d->model_clip.op, PMC_REPLACE);
  ASSERT_EQ(d->model_clip.half_spaces.num_half_spaces, 1);
  EXPECT_EQ(d->model_clip.half_spaces.half_spaces[0].point.x, 0.25f);
  EXPECT_EQ(d->model_clip.half_spaces.half_spaces[0].norm.delta_y, -1.0f);
  pinq_elem_content(1, 3, store, &error, &d);
  EXPECT_EQ(d->clip_ind, PIND_CLIP);
  pinq_elem_content(1, 4, store, &error, &d);
  EXPECT_EQ(error, 0);
  pdel_store(store);
}

TEST_F(CBinding, ModellingClippingErrorsAreReportedAndAddNothing) {
  Phalf_space3 space{p3(0, 0, 0), {1, 0, 0}};
  const Phalf_space_list3 list3{1, &space};
  pset_model_clip_vol3(PMC_REPLACE, &list3);  // no structure open
  prestore_model_clip_vol();
  popen_struct(1);
  pset_model_clip_vol3(3, &list3);  // neither PMC_REPLACE nor PMC_INTERSECT
  pset_model_clip_vol3(0, &list3);
  pset_model_clip_ind(static_cast<Pclip_ind>(2));
  pset_model_clip_vol3(PMC_REPLACE, nullptr);
  const Phalf_space_list bad{2, nullptr};
  pset_model_clip_vol(PMC_REPLACE, &bad);
  ASSERT_EQ(reported.size(), 7u);
  EXPECT_EQ(reported[0].error, 5);
  EXPECT_EQ(reported[0].function, Pfn_set_model_clip_vol3);
  EXPECT_EQ(reported[1].error, 5);
  EXPECT_EQ(reported[1].function, Pfn_restore_model_clip_vol);
  EXPECT_EQ(reported[2].error, 2202);
  EXPECT_EQ(reported[3].error, 2202);
  EXPECT_EQ(reported[4].error, 2202);
  EXPECT_EQ(reported[4].function, Pfn_set_model_clip_ind);
  EXPECT_EQ(reported[5].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[6].error, PHIGS_ERR_BAD_LIST);
  EXPECT_EQ(reported[6].function, Pfn_set_model_clip_vol);
  EXPECT_EQ(structure(1).size(), 0u);
}

TEST_F(CBinding, ModellingClippingFacilitiesFollowTheListConvention) {
  Pint ops[2] = {0, 0};
  Pint_list list{0, ops};
  Pint error = -1, planes = 0, total = 0;
  pinq_model_clip_facs(2, 0, &error, &planes, &list, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(planes, 64);
  EXPECT_EQ(total, 2);
  ASSERT_EQ(list.num_ints, 2);
  EXPECT_EQ(ops[0], PMC_REPLACE);
  EXPECT_EQ(ops[1], PMC_INTERSECT);
  pinq_model_clip_facs(1, 1, &error, &planes, &list, &total);
  ASSERT_EQ(list.num_ints, 1);
  EXPECT_EQ(ops[0], PMC_INTERSECT);
  pinq_model_clip_facs(1, 2, &error, &planes, &list, &total);
  EXPECT_EQ(error, 2201);
  EXPECT_TRUE(reported.empty());  // an inquiry never calls the handler
}

TEST_F(CBinding, IncrementalSpatialSearchReturnsTheFoundPathInTheApplicationsList) {
  // Structure 1: a marker at (0,0,0), T(10,0,0), EXECUTE 2; structure 2: a marker at (1,1,0)
  // (WC (11,1,0)) with names {1}.
  Ppoint3 origin = p3(0, 0, 0), near = p3(1, 1, 0);
  const Ppoint_list3 m1{1, &origin}, m2{1, &near};
  Pmatrix3 t = {{1, 0, 0, 10}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  Pint one = 1;
  const Pint_list names{1, &one};
  popen_struct(1);
  ppolymarker3(&m1);
  pset_local_tran3(t, PTYPE_REPLACE);
  pexec_struct(2);
  pclose_struct();
  popen_struct(2);
  padd_names_set(&names);
  ppolymarker3(&m2);
  pclose_struct();
  Pelem_ref startRefs[1] = {{1, 0}};
  const Pelem_ref_list startPath{1, startRefs};
  Pelem_ref refs[4] = {};
  Pelem_ref_list found{0, refs};
  Pint error = -1, total = -1;
  const Ppoint3 ref = p3(11, 1, 0.5f);
  pincr_spa_search3(&ref, 1, &startPath, PIND_NO_CLIP, 1, nullptr, nullptr, 4, 0, &error, &found, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 2);
  ASSERT_EQ(found.num_elem_refs, 2);
  EXPECT_EQ(refs[0].struct_id, 1);
  EXPECT_EQ(refs[0].elem_pos, 3);
  EXPECT_EQ(refs[1].struct_id, 2);
  EXPECT_EQ(refs[1].elem_pos, 2);
  pincr_spa_search3(&ref, 1, &startPath, PIND_NO_CLIP, 1, nullptr, nullptr, 1, 1, &error, &found, &total);
  ASSERT_EQ(found.num_elem_refs, 1);  // from index 1 on, one entry
  EXPECT_EQ(refs[0].struct_id, 2);
  // The inverted filter {1} rejects the marker: nothing found.
  Pfilter filter{names, {0, nullptr}};
  const Pfilter_list inverted{1, &filter};
  pincr_spa_search3(&ref, 1, &startPath, PIND_NO_CLIP, 1, nullptr, &inverted, 4, 0, &error, &found, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 0);
  EXPECT_EQ(found.num_elem_refs, 0);
  const Ppoint ref2{0, 0.5f};  // the 2D search looks from z = 0: the first marker
  pincr_spa_search(&ref2, 1, &startPath, PIND_CLIP, 1, nullptr, nullptr, 4, 0, &error, &found, &total);
  EXPECT_EQ(total, 1);
  EXPECT_EQ(refs[0].elem_pos, 1);
  // Errors go to error_ind only.
  Pelem_ref missing[1] = {{9, 0}};
  const Pelem_ref_list bad{1, missing};
  pincr_spa_search3(&ref, 1, &bad, PIND_NO_CLIP, 1, nullptr, nullptr, 4, 0, &error, &found, &total);
  EXPECT_EQ(error, 203);
  pincr_spa_search3(&ref, 1, &startPath, PIND_NO_CLIP, 2, nullptr, nullptr, 4, 0, &error, &found, &total);
  EXPECT_EQ(error, 204);
  pincr_spa_search3(&ref, 1, &startPath, static_cast<Pclip_ind>(5), 1, nullptr, nullptr, 4, 0, &error, &found, &total);
  EXPECT_EQ(error, 2202);
  pincr_spa_search3(&ref, 1, nullptr, PIND_NO_CLIP, 1, nullptr, nullptr, 4, 0, &error, &found, &total);
  EXPECT_EQ(error, PHIGS_ERR_BAD_LIST);
  pincr_spa_search3(&ref, 1, &startPath, PIND_NO_CLIP, 1, nullptr, nullptr, 4, 5, &error, &found, &total);
  EXPECT_EQ(error, 2201);
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, BundleRepresentationsAreSetListedAndInquiredSetOrRealized) {
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  const Pline_bundle line{PLINE_DOT, 2.5f, 6};
  pset_line_rep(1, 8, &line);
  const Pmarker_bundle marker{PMARKER_CIRCLE, 3, 2};
  pset_marker_rep(1, 1, &marker);
  const Ptext_bundle text{3, PPREC_STROKE, 1.5f, 0.25f, 4};
  pset_text_rep(1, 2, &text);
  const Pint_bundle interior{PSTYLE_HATCH, 2, 5};
  pset_int_rep(1, 7, &interior);
  const Pedge_bundle edge{PEDGE_ON, 4, 2, 3};
  pset_edge_rep(1, 3, &edge);
  ASSERT_TRUE(reported.empty());
  Pint error = -1;
  Pline_bundle l{};
  pinq_line_rep(1, 8, PINQ_SET, &error, &l);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(l.type, PLINE_DOT);
  EXPECT_EQ(l.width, 2.5f);
  EXPECT_EQ(l.colr_ind, 6);
  pinq_line_rep(1, 9, PINQ_SET, &error, &l);
  EXPECT_EQ(error, 101);
  pinq_line_rep(1, 9, PINQ_REALIZED, &error, &l);  // undefined: bundle 1
  EXPECT_EQ(error, 0);
  EXPECT_EQ(l.type, PLINE_SOLID);
  EXPECT_EQ(l.colr_ind, 1);
  pinq_line_rep(1, 1, static_cast<Pinq_type>(2), &error, &l);
  EXPECT_EQ(error, 2202);
  pinq_line_rep(1, 0, PINQ_SET, &error, &l);
  EXPECT_EQ(error, 100);
  pinq_line_rep(5, 1, PINQ_SET, &error, &l);
  EXPECT_EQ(error, 54);
  Pmarker_bundle m{};
  pinq_marker_rep(1, 1, PINQ_REALIZED, &error, &m);
  EXPECT_EQ(m.type, PMARKER_CIRCLE);
  EXPECT_EQ(m.size, 3.0f);
  Ptext_bundle t{};
  pinq_text_rep(1, 2, PINQ_SET, &error, &t);
  EXPECT_EQ(t.font, 3);
  EXPECT_EQ(t.prec, PPREC_STROKE);
  EXPECT_EQ(t.char_space, 0.25f);
  Pint_bundle i{};
  pinq_int_rep(1, 7, PINQ_SET, &error, &i);
  EXPECT_EQ(i.style, PSTYLE_HATCH);
  EXPECT_EQ(i.style_ind, 2);
  Pedge_bundle e{};
  pinq_edge_rep(1, 3, PINQ_SET, &error, &e);
  EXPECT_EQ(e.flag, PEDGE_ON);
  EXPECT_EQ(e.type, 4);
  EXPECT_EQ(e.colr_ind, 3);
  // The lists, with the binding's (length, start) convention.
  Pint inds[2];
  Pint_list list{0, inds};
  Pint total = 0;
  pinq_list_line_inds(1, 2, 4, &error, &list, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 6);  // predefined 1-5 and 8
  ASSERT_EQ(list.num_ints, 2);
  EXPECT_EQ(inds[0], 5);
  EXPECT_EQ(inds[1], 8);
  pinq_list_marker_inds(1, 2, 0, &error, &list, &total);
  EXPECT_EQ(total, 5);
  pinq_list_text_inds(1, 2, 0, &error, &list, &total);
  EXPECT_EQ(total, 3);
  pinq_list_int_inds(1, 2, 0, &error, &list, &total);
  EXPECT_EQ(total, 6);
  pinq_list_edge_inds(1, 2, 0, &error, &list, &total);
  EXPECT_EQ(total, 3);
  pinq_list_edge_inds(1, 2, 9, &error, &list, &total);
  EXPECT_EQ(error, 2201);
}

TEST_F(CBinding, InvalidBundleRepresentationsReportTheirErrorsAndChangeNothing) {
  const Pline_bundle line{PLINE_SOLID, 1, 1};
  pset_line_rep(1, 1, &line);
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  pset_line_rep(2, 1, &line);
  pset_line_rep(1, 0, &line);
  const Pline_bundle badType{7, 1, 1};
  pset_line_rep(1, 2, &badType);
  const Pmarker_bundle badMarker{0, 1, 1};
  pset_marker_rep(1, 2, &badMarker);
  const Ptext_bundle badFont{9, PPREC_STRING, 1, 0, 1};
  pset_text_rep(1, 2, &badFont);
  const Pint_bundle badStyle{static_cast<Pint_style>(9), 1, 1};
  pset_int_rep(1, 2, &badStyle);
  const Pedge_bundle badEdge{PEDGE_ON, 1, 1, -1};
  pset_edge_rep(1, 2, &badEdge);
  pset_edge_rep(1, 2, nullptr);
  ASSERT_EQ(reported.size(), 9u);
  const int expected[] = {3, 54, 100, 104, 105, 106, 2202, 113, PHIGS_ERR_BAD_LIST};
  for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(reported[k].error, expected[k]) << k;
  EXPECT_EQ(reported[0].function, Pfn_set_line_rep);
  EXPECT_EQ(reported[6].function, Pfn_set_int_rep);
  EXPECT_EQ(ph().workstation(phigs::WorkstationId{1})->bundleTables(), phigs::predefinedBundles());
}

TEST_F(CBinding, BundleFacilitiesAndPredefinedBundlesFollowTheListConventionAndTheirErrors) {
  Pint error = -1, total = 0;
  Pint types[8] = {};
  Pline_facs line{{0, types}, -1, 0, 0, 0, 0};
  pinq_line_facs(PHIGS_WS_TYPE_TRACE, 2, 1, &error, &line, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 4);
  ASSERT_EQ(line.types.num_ints, 2);
  EXPECT_EQ(types[0], 2);
  EXPECT_EQ(types[1], 3);
  EXPECT_EQ(line.num_widths, 0);
  EXPECT_EQ(line.nom_width, 1.0f);
  EXPECT_EQ(line.num_pred_inds, 5);
  pinq_line_facs(PHIGS_WS_TYPE_TRACE, 2, 4, &error, &line, &total);
  EXPECT_EQ(error, 2201);
  pinq_line_facs(999, 2, 0, &error, &line, &total);
  EXPECT_EQ(error, 52);
  Pmarker_facs marker{{0, types}, -1, 0, 0, 0, 0};
  pinq_marker_facs(PHIGS_WS_TYPE_TRACE, 8, 0, &error, &marker, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(marker.types.num_ints, 5);
  EXPECT_EQ(marker.num_pred_inds, 5);
  Pedge_facs edge{{0, types}, -1, 0, 0, 0, 0};
  pinq_edge_facs(PHIGS_WS_TYPE_TRACE, 8, 0, &error, &edge, &total);
  EXPECT_EQ(edge.types.num_ints, 4);
  EXPECT_EQ(edge.num_pred_inds, 3);
  Ptext_font_prec pairs[4] = {};
  Ptext_facs text{};
  text.font_precs = pairs;
  pinq_text_facs(PHIGS_WS_TYPE_TRACE, 4, 0, &error, &text, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(total, 9);
  EXPECT_EQ(text.num_font_precs, 4);
  EXPECT_EQ(pairs[3].font, 2);
  EXPECT_EQ(pairs[3].prec, PPREC_STRING);
  EXPECT_EQ(text.num_pred_inds, 3);
  Pint_facs interior{};
  interior.hatch_styles.ints = types;
  pinq_int_facs(PHIGS_WS_TYPE_TRACE, 8, 0, &error, &interior, &total);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(interior.num_int_styles, 5);
  EXPECT_EQ(interior.int_styles[4], PSTYLE_EMPTY);
  EXPECT_EQ(interior.hatch_styles.num_ints, 6);
  EXPECT_EQ(interior.num_pred_inds, 5);

  Pline_bundle l{};
  pinq_pred_line_rep(PHIGS_WS_TYPE_TRACE, 5, &error, &l);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(l.type, 1);
  EXPECT_EQ(l.width, 3.0f);
  EXPECT_EQ(l.colr_ind, 5);
  pinq_pred_line_rep(PHIGS_WS_TYPE_TRACE, 0, &error, &l);
  EXPECT_EQ(error, 100);
  pinq_pred_line_rep(PHIGS_WS_TYPE_TRACE, 6, &error, &l);
  EXPECT_EQ(error, 102);
  Pmarker_bundle m{};
  pinq_pred_marker_rep(PHIGS_WS_TYPE_TRACE, 2, &error, &m);
  EXPECT_EQ(m.type, 2);
  Ptext_bundle t{};
  pinq_pred_text_rep(PHIGS_WS_TYPE_TRACE, 3, &error, &t);
  EXPECT_EQ(t.font, 3);
  Pint_bundle i{};
  pinq_pred_int_rep(PHIGS_WS_TYPE_TRACE, 4, &error, &i);
  EXPECT_EQ(i.style, PSTYLE_HATCH);
  Pedge_bundle e{};
  pinq_pred_edge_rep(PHIGS_WS_TYPE_TRACE, 3, &error, &e);
  EXPECT_EQ(e.flag, PEDGE_ON);
  EXPECT_EQ(e.type, 2);
  pinq_pred_edge_rep(PHIGS_WS_TYPE_TRACE, 4, &error, &e);
  EXPECT_EQ(error, 102);
  EXPECT_TRUE(reported.empty());  // inquiries never call the handler
}

TEST_F(CBinding, TextExtentIsTheDrawingTypesAndItsErrorsAreTheStandards) {
  Pint error = -1;
  Prect rect{{9, 9}, {9, 9}};
  Ppoint offset{9, 9};
  pinq_text_extent(PHIGS_WS_TYPE_TRACE, 1, 1, 0, 0.1f, PPATH_RIGHT, PHOR_NORM, PVERT_NORM, "AB", &error, &rect,
                   &offset);
  EXPECT_EQ(error, -103);  // the trace type draws no text
  pinq_text_extent(PHIGS_WS_TYPE_TRACE, 7, 1, 0, 0.1f, PPATH_RIGHT, PHOR_NORM, PVERT_NORM, "AB", &error, &rect,
                   &offset);
  EXPECT_EQ(error, 106);
  pinq_text_extent(PHIGS_WS_TYPE_TRACE, 1, 1, 0, 0.1f, static_cast<Ptext_path>(9), PHOR_NORM, PVERT_NORM, "AB", &error,
                   &rect, &offset);
  EXPECT_EQ(error, 2202);
  pinq_text_extent(PHIGS_WS_TYPE_TRACE, 1, 1, 0, 0.1f, PPATH_RIGHT, PHOR_NORM, PVERT_NORM, "", &error, &rect, &offset);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(rect.q.x, 0.0f);
  EXPECT_EQ(offset.x, 0.0f);
  pinq_text_extent(999, 1, 1, 0, 0.1f, PPATH_RIGHT, PHOR_NORM, PVERT_NORM, "AB", &error, &rect, &offset);
  EXPECT_EQ(error, 52);
#ifdef PHIGS_C_WITH_VTK
  pinq_text_extent(PHIGS_WS_TYPE_OFFSCREEN, 3, 1, 0.5f, 0.1f, PPATH_UP, PHOR_CTR, PVERT_BOTTOM, "AB", &error, &rect,
                   &offset);
  EXPECT_EQ(error, 0);
  phigs::TextExtentRequest request;
  request.font = 3;
  request.spacing = 0.5f;
  request.height = 0.1f;
  request.path = phigs::TextPath::Up;
  request.alignment = {phigs::HorizontalAlignment::Centre, phigs::VerticalAlignment::Bottom};
  request.text = "AB";
  const auto cxx = ph().inquireTextExtent("vtk-offscreen", request).value;
  EXPECT_FLOAT_EQ(rect.p.x, static_cast<float>(cxx.lower.x));
  EXPECT_FLOAT_EQ(rect.q.y, static_cast<float>(cxx.upper.y));
  EXPECT_FLOAT_EQ(offset.y, static_cast<float>(cxx.concatenationOffset.y));
  EXPECT_FLOAT_EQ(rect.p.y, 0.0f);  // BOTTOM: the extent starts at the text position
#endif
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, MoreSimultaneousEventsNeedsAnOpenWorkstation) {
  Pint error = -1;
  Pmore_simult_events more = PSIMULT_MORE;
  pinq_more_simult_events(&error, &more);
  EXPECT_EQ(error, 3);
  EXPECT_EQ(more, PSIMULT_MORE);  // unchanged
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  pinq_more_simult_events(&error, &more);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(more, PSIMULT_NO_MORE);
  EXPECT_TRUE(reported.empty());
}

TEST_F(CBinding, MessageReachesTheWorkstationWithItsErrors) {
  pmessage(1, "hello");
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 3);
  EXPECT_EQ(reported[0].function, Pfn_message);
  popen_ws(1, nullptr, PHIGS_WS_TYPE_TRACE);
  reported.clear();
  pmessage(2, "hello");
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0].error, 54);
  EXPECT_TRUE(ph().workstation(phigs::WorkstationId{1})->messages().empty());
  reported.clear();
  pmessage(1, "hello");
  pmessage(1, nullptr);
  EXPECT_TRUE(reported.empty());
  EXPECT_EQ(ph().workstation(phigs::WorkstationId{1})->messages(), (std::vector<std::string>{"hello", ""}));
}

// Textbook example 19.1 (the seed's table): structures 4, 6, 7 and the executed structure 10.
#include <phigs/trace.hpp>

#include <gtest/gtest.h>

#include <sstream>

using namespace phigs;

namespace {

constexpr StructureId S4{4}, S6{6}, S7{7}, S10{10};

/// Builds the network of example 19.1 with the given matrices (identity when symbolic only).
struct Example191 {
  Matrix4 L41{1.0}, G41{1.0}, L42{1.0}, L61{1.0}, G61{1.0}, L71{1.0}, L72{1.0};

  void build(Phigs& ph) const {
    ph.openStructure(S4);
    ph.setLocalTransformation3(L41, ComposeType::Replace, "L41");
    ph.setGlobalTransformation3(G41, "G41");
    ph.executeStructure(S6);
    ph.setLocalTransformation3(L42, ComposeType::Postconcatenate, "L42");
    ph.executeStructure(S7);
    ph.closeStructure();
    ph.openStructure(S6);
    ph.setLocalTransformation3(L61, ComposeType::Replace, "L61");
    ph.setGlobalTransformation3(G61, "G61");
    ph.closeStructure();
    ph.openStructure(S7);
    ph.setLocalTransformation3(L71, ComposeType::Replace, "L71");
    ph.setLocalTransformation3(L72, ComposeType::Preconcatenate, "L72");
    ph.executeStructure(S10);
    ph.closeStructure();
  }
};

struct SymbolicRow {
  const char *label, *local, *global, *composite;
};

// The seed's table, row for row.
const SymbolicRow expected191[] = {
    {"post(4)", "I", "I", "I"},
    {"local(L41,REPLACE)", "L41", "I", "L41"},
    {"global(G41)", "L41", "G41", "G41*L41"},
    {"execute(6)", "I", "G41*L41", "G41*L41"},
    {"local(L61,REPLACE)", "L61", "G41*L41", "G41*L41*L61"},
    {"global(G61)", "L61", "G61", "G61*L61"},
    {"return(6->4)", "L41", "G41", "G41*L41"},
    {"local(L42,POSTCONCATENATE)", "L42*L41", "G41", "G41*L42*L41"},
    {"execute(7)", "I", "G41*L42*L41", "G41*L42*L41"},
    {"local(L71,REPLACE)", "L71", "G41*L42*L41", "G41*L42*L41*L71"},
    {"local(L72,PRECONCATENATE)", "L71*L72", "G41*L42*L41", "G41*L42*L41*L71*L72"},
    {"execute(10)", "I", "G41*L42*L41*L71*L72", "G41*L42*L41*L71*L72"},
    {"return(10->7)", "L71*L72", "G41*L42*L41", "G41*L42*L41*L71*L72"},
    {"return(7->4)", "L42*L41", "G41", "G41*L42*L41"},
};

void expectNear(const Matrix4& actual, const Matrix4& expected, const std::string& where) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(entry(actual, r, c), entry(expected, r, c), 1e-12) << where << " [" << r << "][" << c << "]";
}

}  // namespace

TEST(Example191, SymbolicTraceEqualsTheTextbookTableRowForRow) {
  Phigs ph;
  Example191{}.build(ph);
  const auto rows = traceStructure(ph.store(), S4);
  ASSERT_EQ(rows.size(), std::size(expected191));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    EXPECT_EQ(rows[i].label, expected191[i].label);
    EXPECT_EQ(rows[i].symbolicLocal.toString(), expected191[i].local);
    EXPECT_EQ(rows[i].symbolicGlobal.toString(), expected191[i].global);
    EXPECT_EQ(rows[i].symbolicComposite.toString(), expected191[i].composite);
  }
}

TEST(Example191, RowsRecordStructureElementAndDepth) {
  Phigs ph;
  Example191{}.build(ph);
  const auto rows = traceStructure(ph.store(), S4);
  EXPECT_EQ(rows[0].op, "post");
  EXPECT_EQ(rows[3].op, "execute");
  EXPECT_EQ(rows[3].structure, S4);
  EXPECT_EQ(rows[3].element, 3);
  EXPECT_EQ(rows[3].depth, 0);
  EXPECT_EQ(rows[4].structure, S6);
  EXPECT_EQ(rows[4].element, 1);
  EXPECT_EQ(rows[4].depth, 1);
  EXPECT_EQ(rows[6].op, "return");
  EXPECT_EQ(rows[6].structure, S4);
  EXPECT_EQ(rows[6].element, 3);
  EXPECT_EQ(rows[12].depth, 1);  // return(10->7) happens in 7
}

TEST(TraceRecorder, OnlyOutputPrimitiveRowsAreMarkedPrimitive) {
  Phigs ph;
  ph.openStructure(StructureId{1});
  ph.setPolylineColourIndex(2);
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.executeStructure(StructureId{2});
  ph.text({0, 0}, "t");
  ph.closeStructure();
  ph.openStructure(StructureId{2});
  ph.polymarker3({{0, 0, 0}});
  ph.closeStructure();
  std::vector<std::pair<std::string, bool>> rows;
  for (const TraceRow& r : traceStructure(ph.store(), StructureId{1})) rows.emplace_back(r.op, r.primitive);
  EXPECT_EQ(rows, (std::vector<std::pair<std::string, bool>>{{"post", false},
                                                             {"polyline_colour_index", false},
                                                             {"polyline3", true},
                                                             {"execute", false},
                                                             {"polymarker3", true},
                                                             {"return", false},
                                                             {"text", true}}));
  // The row a limit stops at is no primitive row.
  const std::vector<TraceRow> cut = traceStructure(ph.store(), StructureId{1}, 2);
  ASSERT_EQ(cut.size(), 3u);
  EXPECT_EQ(cut.back().op, "truncated");
  EXPECT_FALSE(cut.back().primitive);
}

TEST(Example191, NumericTraceMatchesProductsComputedDirectly) {
  Example191 ex;
  ex.L41 = translate3({1, 2, 0}) * rotateZ(0.5);
  ex.G41 = scale3({2, 2, 2});
  ex.L42 = rotateX(0.3) * translate3({0, 0, 4});
  ex.L61 = translate3({-1, 0, 0});
  ex.G61 = rotateY(1.1);
  ex.L71 = scale3({1, 3, 1});
  ex.L72 = buildTransformationMatrix3({1, 1, 1}, {0.5, 0, 0}, 0.1, 0.2, 0.3, {1, 2, 3});
  Phigs ph;
  ex.build(ph);
  const auto rows = traceStructure(ph.store(), S4);
  ASSERT_EQ(rows.size(), 14u);
  const Matrix4 I(1.0);
  const Matrix4 G41L42L41 = ex.G41 * ex.L42 * ex.L41;
  const Matrix4 expected[14][3] = {
      {I, I, I},
      {ex.L41, I, ex.L41},
      {ex.L41, ex.G41, ex.G41 * ex.L41},
      {I, ex.G41 * ex.L41, ex.G41 * ex.L41},
      {ex.L61, ex.G41 * ex.L41, ex.G41 * ex.L41 * ex.L61},
      {ex.L61, ex.G61, ex.G61 * ex.L61},
      {ex.L41, ex.G41, ex.G41 * ex.L41},
      {ex.L42 * ex.L41, ex.G41, G41L42L41},
      {I, G41L42L41, G41L42L41},
      {ex.L71, G41L42L41, G41L42L41 * ex.L71},
      {ex.L71 * ex.L72, G41L42L41, G41L42L41 * ex.L71 * ex.L72},
      {I, G41L42L41 * ex.L71 * ex.L72, G41L42L41 * ex.L71 * ex.L72},
      {ex.L71 * ex.L72, G41L42L41, G41L42L41 * ex.L71 * ex.L72},
      {ex.L42 * ex.L41, ex.G41, G41L42L41},
  };
  for (std::size_t i = 0; i < 14; ++i) {
    const std::string where = "row " + std::to_string(i) + " " + rows[i].label;
    expectNear(rows[i].local, expected[i][0], where + " L");
    expectNear(rows[i].global, expected[i][1], where + " G");
    expectNear(rows[i].composite, expected[i][2], where + " C");
  }
}

TEST(TraceFormat, TableHasTheTextbookColumns) {
  Phigs ph;
  Example191{}.build(ph);
  std::ostringstream out;
  writeTable(out, traceStructure(ph.store(), S4), MatrixMode::Symbolic);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, text.find('\n')).find("Operation"), 0u);
  EXPECT_NE(text.find("local(L72,PRECONCATENATE)  | L71*L72 | G41*L42*L41         | G41*L42*L41*L71*L72"),
            std::string::npos)
      << text;
}

TEST(TraceFormat, JsonCarriesMatricesRowMajorInNumericMode) {
  Phigs ph;
  ph.openStructure(S4);
  ph.setLocalTransformation3(translate3({1, 2, 3}), ComposeType::Replace, "T");
  ph.closeStructure();
  std::ostringstream out;
  writeJson(out, traceStructure(ph.store(), S4), MatrixMode::Numeric);
  const std::string text = out.str();
  EXPECT_NE(text.find("\"label\": \"local(T,REPLACE)\""), std::string::npos) << text;
  // Row-major: the translation is at indices 3, 7, 11.
  EXPECT_NE(text.find("1.0,\n        0.0,\n        0.0,\n        1.0,"), std::string::npos) << text;
}

TEST(TraceFormat, CsvQuotesLabelsWithCommas) {
  Phigs ph;
  ph.openStructure(S4);
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace, "A");
  ph.closeStructure();
  std::ostringstream out;
  writeCsv(out, traceStructure(ph.store(), S4), MatrixMode::Symbolic);
  EXPECT_EQ(out.str(),
            "op,label,structure,element,depth,local,global,composite\n"
            "post,post(4),4,0,0,I,I,I\n"
            "local,\"local(A,REPLACE)\",4,1,0,A,I,A\n");
}

TEST(TraceFormat, MatrixPrintsRowMajor) {
  EXPECT_EQ(formatMatrix(translate3({1, 2, 3})), "[1 0 0 1; 0 1 0 2; 0 0 1 3; 0 0 0 1]");
}

TEST(TraceWorkstation, UpdateTracesPostedStructuresInPriorityOrder) {
  Phigs ph;
  registerTraceWorkstation(ph);
  ASSERT_EQ(ph.openWorkstation(WorkstationId{1}, "trace"), ErrorCode::None);
  ph.postStructure(WorkstationId{1}, StructureId{2}, 0.9);
  ph.postStructure(WorkstationId{1}, StructureId{1}, 0.1);
  ph.updateWorkstation(WorkstationId{1});
  auto* ws = dynamic_cast<TraceWorkstation*>(ph.workstation(WorkstationId{1}));
  ASSERT_NE(ws, nullptr);
  ASSERT_EQ(ws->lastTrace().size(), 2u);
  EXPECT_EQ(ws->lastTrace()[0].label, "post(1)");
  EXPECT_EQ(ws->lastTrace()[1].label, "post(2)");
}

TEST(TraceWorkstation, AMessageIsTheFirstRowOfTheNextTraceOnly) {
  Phigs ph;
  registerTraceWorkstation(ph);
  ASSERT_EQ(ph.openWorkstation(WorkstationId{1}, "trace"), ErrorCode::None);
  ph.postStructure(WorkstationId{1}, StructureId{1}, 0.5);
  ASSERT_EQ(ph.message(WorkstationId{1}, "rotate the arm"), ErrorCode::None);
  ph.updateWorkstation(WorkstationId{1});
  auto* ws = dynamic_cast<TraceWorkstation*>(ph.workstation(WorkstationId{1}));
  ASSERT_NE(ws, nullptr);
  ASSERT_EQ(ws->lastTrace().size(), 2u);
  EXPECT_EQ(ws->lastTrace()[0].op, "message");
  EXPECT_EQ(ws->lastTrace()[0].label, "rotate the arm");
  EXPECT_EQ(ws->lastTrace()[1].label, "post(1)");
  std::ostringstream table;
  writeTable(table, ws->lastTrace(), MatrixMode::Numeric);
  EXPECT_NE(table.str().find("rotate the arm"), std::string::npos);
  ph.updateWorkstation(WorkstationId{1});
  ASSERT_EQ(ws->lastTrace().size(), 1u);  // shown once
  EXPECT_EQ(ws->messages(), std::vector<std::string>{"rotate the arm"});
}

TEST(SymbolicMatrix, DropsIdentitiesAndConcatenatesFactors) {
  const SymbolicMatrix a("A"), b("B"), i;
  EXPECT_EQ((a * i * b).toString(), "A*B");
  EXPECT_EQ((i * i).toString(), "I");
  EXPECT_EQ(SymbolicMatrix("I").toString(), "I");
}

TEST(SymbolicMatrix, ProductsUpToSixteenFactorsAreExact) {
  SymbolicMatrix m;
  std::string expected;
  for (int i = 1; i <= 16; ++i) {
    m = m * SymbolicMatrix("L" + std::to_string(i));
    expected += (i > 1 ? "*L" : "L") + std::to_string(i);
    EXPECT_EQ(m.toString(), expected);
    EXPECT_FALSE(m.isElided());
  }
}

TEST(SymbolicMatrix, LongProductsKeepBothEndsAndTheirCount) {
  // Built from the left, from the right and from two long halves: the same text.
  std::vector<SymbolicMatrix> factors;
  for (int i = 1; i <= 10000; ++i) factors.emplace_back("F" + std::to_string(i));
  SymbolicMatrix left, right, firstHalf, secondHalf;
  for (const SymbolicMatrix& f : factors) left = left * f;
  for (auto it = factors.rbegin(); it != factors.rend(); ++it) right = *it * right;
  for (std::size_t i = 0; i < 5000; ++i) firstHalf = firstHalf * factors[i];
  for (std::size_t i = 5000; i < 10000; ++i) secondHalf = secondHalf * factors[i];
  const std::string expected =
      "F1*F2*F3*F4*F5*F6*F7*F8*...(10000 factors)...*F9993*F9994*F9995*F9996*F9997*F9998*F9999*F10000";
  EXPECT_EQ(left.toString(), expected);
  EXPECT_EQ(right.toString(), expected);
  EXPECT_EQ((firstHalf * secondHalf).toString(), expected);
  EXPECT_EQ(left.factorCount(), 10000u);
  EXPECT_EQ(left.factors().size(), 16u);
  // Seventeen: one dropped, with an exact operand on each side.
  SymbolicMatrix a, b;
  for (int i = 1; i <= 9; ++i) a = a * factors[static_cast<std::size_t>(i - 1)];
  for (int i = 10; i <= 17; ++i) b = b * factors[static_cast<std::size_t>(i - 1)];
  EXPECT_EQ((a * b).toString(), "F1*F2*F3*F4*F5*F6*F7*F8*...(17 factors)...*F10*F11*F12*F13*F14*F15*F16*F17");
}

TEST(SymbolicMatrix, LongNamesAreShortenedAtCharacterBoundaries) {
  const std::string name = std::string(40, 'a') + "\u00e9\u00e9\u00e9" + std::string(40, 'b');
  const std::string shown = SymbolicMatrix(name).toString();
  EXPECT_LE(shown.size(), SymbolicMatrix::maxNameBytes);
  EXPECT_EQ(shown.substr(0, 30), std::string(30, 'a'));
  EXPECT_NE(shown.find("..."), std::string::npos);
  EXPECT_EQ(shown.substr(shown.size() - 30), std::string(30, 'b'));
  const std::string exact(SymbolicMatrix::maxNameBytes, 'x');
  EXPECT_EQ(SymbolicMatrix(exact).toString(), exact);
}

TEST(TraceRecorder, SymbolicTracesOfManyConcatenationsStayLinearInSize) {
  // 20,000 named PRECONCATENATEs: exact products would hold 2*10^8 factor names.
  Phigs ph;
  ph.openStructure(StructureId{1});
  for (int i = 0; i < 20000; ++i)
    ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Preconcatenate, "L" + std::to_string(i));
  ph.closeStructure();
  const std::vector<TraceRow> rows = traceStructure(ph.store(), StructureId{1});
  ASSERT_EQ(rows.size(), 20001u);
  std::size_t factorsKept = 0;
  for (const TraceRow& row : rows)
    factorsKept += row.symbolicLocal.factors().size() + row.symbolicComposite.factors().size();
  EXPECT_LE(factorsKept, 2 * 16 * rows.size());
  EXPECT_EQ(rows.back().symbolicLocal.factorCount(), 20000u);
  EXPECT_EQ(rows.back().symbolicLocal.toString().substr(0, 12), "L0*L1*L2*L3*");
  EXPECT_NE(rows.back().symbolicLocal.toString().find("...(20000 factors)...*L19992*"), std::string::npos);
  EXPECT_EQ(rows[3].symbolicLocal.toString(), "L0*L1*L2");
}

TEST(TraceWorkstation, CloseSkipsTheImplicitTraceThatNobodyCouldRead) {
  Phigs ph;
  registerTraceWorkstation(ph);
  ph.openWorkstation(WorkstationId{1}, "trace");
  ph.openStructure(StructureId{1});
  ph.closeStructure();
  ph.postStructure(WorkstationId{1}, StructureId{1}, 0.5);
  auto* ws = dynamic_cast<TraceWorkstation*>(ph.workstation(WorkstationId{1}));
  ASSERT_NE(ws, nullptr);
  ws->close(ph);
  EXPECT_EQ(ws->updates(), 0);
  ph.updateWorkstation(WorkstationId{1});
  EXPECT_EQ(ws->updates(), 1);
}

TEST(TraceRecorder, TextAttributeRowsPrintTheirArguments) {
  Phigs ph;
  ph.openStructure(StructureId{1});
  ph.setTextFont(2);
  ph.setTextPrecision(TextPrecision::Char);
  ph.setCharacterExpansionFactor(1.5);
  ph.setCharacterSpacing(-0.25);
  ph.setTextAlignment({HorizontalAlignment::Centre, VerticalAlignment::Half});
  ph.setTextPath(TextPath::Down);
  ph.text({0, 0}, "Príklad");
  ph.setAnnotationTextCharacterHeight(0.02);
  ph.setAnnotationTextCharacterUpVector({1, 0});
  ph.setAnnotationTextPath(TextPath::Up);
  ph.setAnnotationTextAlignment({HorizontalAlignment::Right, VerticalAlignment::Top});
  ph.setAnnotationStyle(2);
  ph.annotationTextRelative3({0, 0, 0}, {0.1, 0, 0}, "a");
  ph.closeStructure();
  const std::vector<TraceRow> rows = traceStructure(ph.store(), StructureId{1});
  std::vector<std::string> labels;
  for (const TraceRow& r : rows) labels.push_back(r.label);
  EXPECT_EQ(labels,
            (std::vector<std::string>{
                "post(1)", "text_font(2)", "text_precision(CHAR)", "character_expansion_factor(1.5)",
                "character_spacing(-0.25)", "text_alignment(CENTRE,HALF)", "text_path(DOWN)", "text(\"Príklad\")",
                "annotation_text_character_height(0.02)", "annotation_text_character_up_vector(1,0)",
                "annotation_text_path(UP)", "annotation_text_alignment(RIGHT,TOP)", "annotation_style(2)",
                "annotation_text_relative3(\"a\")"}));
}

TEST(TraceRecorder, InteriorStyleIndexAndPatternRowsPrintTheirArguments) {
  Phigs ph;
  ph.openStructure(StructureId{1});
  ph.setInteriorStyleIndex(5);
  ph.setPatternSize({0.5, 2});
  ph.setPatternReferencePoint({1, -2});
  ph.setPatternReferencePointAndVectors({1, 2, 3}, {Vector3(0, 1, 0), Vector3(0, 0, 1)});
  ph.closeStructure();
  const std::vector<TraceRow> rows = traceStructure(ph.store(), StructureId{1});
  std::vector<std::string> labels;
  for (const TraceRow& r : rows) labels.push_back(r.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"post(1)", "interior_style_index(5)", "pattern_size(0.5,2)",
                                              "pattern_reference_point(1,-2)",
                                              "pattern_reference_point_and_vectors(1,2,3;0,1,0;0,0,1)"}));
}

TEST(Trace, ModellingClippingRowsShowTheElementAndTheCurrentWorldVolume) {
  Phigs ph;
  ph.openStructure(S4);
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace, "T");
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0.5, 0, 0}, {-1, 0, 0}}});
  ph.setModellingClippingVolume(ModellingClippingOperator::Intersect, {{{0, 2}, {0, 1}}});
  ph.setModellingClippingIndicator(ClippingIndicator::Clip);
  ph.restoreModellingClippingVolume();
  ph.closeStructure();
  const std::vector<TraceRow> rows = traceStructure(ph.store(), S4);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[2].op, "modelling_clipping_volume3");
  EXPECT_EQ(rows[2].label, "modelling_clipping_volume3(REPLACE;1 half-spaces;wc (1.5,0,0)/(-1,0,0))");
  EXPECT_EQ(rows[3].label, "modelling_clipping_volume(INTERSECT;1 half-spaces;wc (1.5,0,0)/(-1,0,0) (1,2,0)/(0,1,0))");
  EXPECT_EQ(rows[4].label, "modelling_clipping_indicator(CLIP)");
  EXPECT_EQ(rows[5].label, "restore_modelling_clipping_volume(wc all)");
}

// The interpreter: statements reach the core, arguments are checked, errors are located.
#include "script_test_support.hpp"

#include <phigs/script/statements.hpp>

#include <gtest/gtest.h>

#include <numbers>

using namespace phigs;
using namespace phigs::script;
using phigs::script::test::failure;
using phigs::script::test::ScriptRun;

namespace {

ScriptOptions symbolic() {
  ScriptOptions o;
  o.symbolic = true;
  return o;
}

const Element& elementAt(const Phigs& ph, int structure, std::size_t index) {
  return ph.store().find(StructureId{structure})->elements().at(index);
}

void expectMatrixNear(const Matrix4& actual, const Matrix4& expected) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(entry(actual, r, c), entry(expected, r, c), 1e-12) << r << "," << c;
}

}  // namespace

// ---- coverage of the core

TEST(StatementTable, EveryElementTypeHasAStatementNamedAfterItsPhigsFunction) {
  for (int t = 2; t < elementTypeCount; ++t) {
    const std::string name(functionName(static_cast<ElementType>(t)));
    EXPECT_TRUE(statementTable().contains(name)) << name;
  }
}

TEST(StatementTable, EditingWorkstationAndInquiryFunctionsAreReachable) {
  for (const char* name : {"OPEN STRUCTURE",
                           "CLOSE STRUCTURE",
                           "SET EDIT MODE",
                           "SET ELEMENT POINTER",
                           "OFFSET ELEMENT POINTER",
                           "SET ELEMENT POINTER AT LABEL",
                           "DELETE ELEMENT",
                           "DELETE ELEMENT RANGE",
                           "DELETE ELEMENTS BETWEEN LABELS",
                           "EMPTY STRUCTURE",
                           "DELETE STRUCTURE",
                           "DELETE STRUCTURE NETWORK",
                           "DELETE ALL STRUCTURES",
                           "COPY ALL ELEMENTS FROM STRUCTURE",
                           "CHANGE STRUCTURE IDENTIFIER",
                           "CHANGE STRUCTURE REFERENCES",
                           "CHANGE STRUCTURE IDENTIFIER AND REFERENCES",
                           "OPEN WORKSTATION",
                           "CLOSE WORKSTATION",
                           "POST STRUCTURE",
                           "UNPOST STRUCTURE",
                           "UNPOST ALL STRUCTURES",
                           "UPDATE WORKSTATION",
                           "REDRAW ALL STRUCTURES",
                           "SET DISPLAY UPDATE STATE",
                           "SET COLOUR REPRESENTATION",
                           "SET HLHSR MODE",
                           "SET VIEW REPRESENTATION 3",
                           "SET WORKSTATION WINDOW 3",
                           "SET WORKSTATION VIEWPORT 3",
                           "SET INVISIBILITY FILTER",
                           "SET HIGHLIGHTING FILTER",
                           "SET PICK FILTER",
                           "PICK",
                           "INQUIRE ELEMENT POINTER",
                           "INQUIRE OPEN STRUCTURE",
                           "INQUIRE EDIT MODE",
                           "INQUIRE CURRENT ELEMENT TYPE",
                           "INQUIRE CURRENT ELEMENT CONTENT",
                           "INQUIRE ELEMENT TYPE",
                           "INQUIRE ELEMENT CONTENT",
                           "INQUIRE STRUCTURE STATUS",
                           "INQUIRE STRUCTURE IDENTIFIERS",
                           "INQUIRE PATHS TO ANCESTORS",
                           "INQUIRE PATHS TO DESCENDANTS",
                           "ELEMENT SEARCH",
                           "INQUIRE POSTED STRUCTURES",
                           "INQUIRE SET OF WORKSTATIONS TO WHICH POSTED",
                           "INQUIRE COLOUR REPRESENTATION",
                           "INQUIRE OPEN WORKSTATIONS",
                           "TRANSFORM POINT 3",
                           "TRANSFORM POINT",
                           "SET ERROR HANDLING MODE",
                           "SLEEP"})
    EXPECT_TRUE(statementTable().contains(name)) << name;
}

TEST(StatementTable, TheTourProgramUsesEveryStatementAndMatrixFunction) {
  const std::string tour = test::sourceFile("structures/tour.phs");
  ASSERT_FALSE(tour.empty());
  for (const auto& [name, info] : statementTable())
    EXPECT_TRUE(tour.find("\n" + name + " (") != std::string::npos ||
                tour.find("\n" + name + "\n") != std::string::npos ||
                tour.find("  " + name + " (") != std::string::npos)
        << name;
  for (const auto& [name, info] : matrixFunctionTable())
    EXPECT_NE(tour.find(" " + name + " ("), std::string::npos) << name;
}

TEST(MatrixFunctionTable, EveryMatrixUtilityIsAFunction) {
  for (const char* name : {"TRANSLATE 3", "SCALE 3", "ROTATE X", "ROTATE Y", "ROTATE Z", "COMPOSE MATRIX 3",
                           "BUILD TRANSFORMATION MATRIX 3", "COMPOSE TRANSFORMATION MATRIX 3", "TRANSLATE", "SCALE",
                           "ROTATE", "COMPOSE MATRIX", "BUILD TRANSFORMATION MATRIX", "COMPOSE TRANSFORMATION MATRIX",
                           "EVALUATE VIEW ORIENTATION MATRIX 3", "EVALUATE VIEW MAPPING MATRIX 3"})
    EXPECT_TRUE(matrixFunctionTable().contains(name)) << name;
}

// ---- matrices

TEST(Interpreter, MatrixProductIsTheOrdinaryProductWithDegrees) {
  ScriptRun run;
  run("MATRIX L41 = TRANSLATE 3 (1, 2, 0) * ROTATE Z (30)\n"
      "OPEN STRUCTURE (4)\nSET LOCAL TRANSFORMATION 3 (L41, REPLACE)\nCLOSE STRUCTURE\n");
  const auto& e = std::get<SetLocalTransformation3>(elementAt(run.phigs, 4, 0));
  expectMatrixNear(e.matrix, translate3({1, 2, 0}) * rotateZ(std::numbers::pi / 6));
  EXPECT_EQ(e.name, "L41");
  EXPECT_EQ(e.compose, ComposeType::Replace);
}

TEST(Interpreter, RadSuffixGivesRadians) {
  ScriptRun run;
  run("MATRIX A = ROTATE X (0.25 rad) * ROTATE Y (0.5rad)\n");
  const Matrix4 m = run.interpreter.matrices().at("A").matrix3D;
  expectMatrixNear(m, rotateX(0.25) * rotateY(0.5));
}

TEST(Interpreter, ASignBeforeANumberWithAUnitNegatesTheAngle) {
  ScriptRun run;
  run("MATRIX A = ROTATE Z (-0.5 rad)\nMATRIX B = ROTATE Z (-30 deg)\nMATRIX C = ROTATE Z (+30 deg)\n"
      "MATRIX D = ROTATE Z (-(-30))\n");
  expectMatrixNear(run.interpreter.matrices().at("A").matrix3D, rotateZ(-0.5));
  expectMatrixNear(run.interpreter.matrices().at("B").matrix3D, rotateZ(-std::numbers::pi / 6));
  expectMatrixNear(run.interpreter.matrices().at("C").matrix3D, rotateZ(std::numbers::pi / 6));
  expectMatrixNear(run.interpreter.matrices().at("D").matrix3D, rotateZ(std::numbers::pi / 6));
}

TEST(Interpreter, RowMajorLiteralPutsTheTranslationInTheLastColumn) {
  ScriptRun run;
  run("MATRIX T = [1 0 0 5; 0 1 0 6; 0 0 1 7; 0 0 0 1]\n");
  expectMatrixNear(run.interpreter.matrices().at("T").matrix3D, translate3({5, 6, 7}));
}

TEST(Interpreter, BuildAndComposeTransformationMatrixMatchTheCore) {
  ScriptRun run;
  run("MATRIX B = BUILD TRANSFORMATION MATRIX 3 ((1, 1, 1), (0.5, 0, 0), 10, 20, 30, (1, 2, 3))\n"
      "MATRIX C = COMPOSE TRANSFORMATION MATRIX 3 (B, (0, 0, 0), (1, 0, 0), 0, 0, 90, (1, 1, 1))\n"
      "MATRIX D = COMPOSE MATRIX 3 (B, C)\n");
  const double d = std::numbers::pi / 180;
  const Matrix4 b = buildTransformationMatrix3({1, 1, 1}, {0.5, 0, 0}, 10 * d, 20 * d, 30 * d, {1, 2, 3});
  const Matrix4 c = composeTransformationMatrix3(b, {0, 0, 0}, {1, 0, 0}, 0, 0, 90 * d, {1, 1, 1});
  expectMatrixNear(run.interpreter.matrices().at("B").matrix3D, b);
  expectMatrixNear(run.interpreter.matrices().at("C").matrix3D, c);
  expectMatrixNear(run.interpreter.matrices().at("D").matrix3D, composeMatrix3(b, c));
}

TEST(Interpreter, TwoDimensionalTransformationsUse3x3Matrices) {
  ScriptRun run;
  run("MATRIX M = TRANSLATE (1, 2) * ROTATE (90) * SCALE (2, 2)\n"
      "OPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION (M, PRE)\nSET GLOBAL TRANSFORMATION ([1 0 3; 0 1 4; 0 0 1])\n"
      "CLOSE STRUCTURE\n");
  const auto& local = std::get<SetLocalTransformation>(elementAt(run.phigs, 1, 0));
  const Matrix3 expected = translate({1, 2}) * rotate(std::numbers::pi / 2) * scale({2, 2});
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(local.matrix[c][r], expected[c][r], 1e-12);
  EXPECT_EQ(local.compose, ComposeType::Preconcatenate);
  const auto& global = std::get<SetGlobalTransformation>(elementAt(run.phigs, 1, 1));
  EXPECT_EQ(global.matrix, translate({3, 4}));
  EXPECT_EQ(global.name, "");
}

TEST(Interpreter, UndefinedMatrixIsASymbolInSymbolicMode) {
  ScriptRun run(symbolic());
  run("OPEN STRUCTURE (4)\nSET GLOBAL TRANSFORMATION 3 (G41)\nCLOSE STRUCTURE\n");
  const auto& e = std::get<SetGlobalTransformation3>(elementAt(run.phigs, 4, 0));
  EXPECT_EQ(e.matrix, Matrix4(1.0));
  EXPECT_EQ(e.name, "G41");
}

TEST(InterpreterError, UndefinedMatrixIsALocatedErrorInNumericMode) {
  EXPECT_EQ(failure("OPEN STRUCTURE (4)\nSET GLOBAL TRANSFORMATION 3 (G41)\n"),
            "test.phs:2:30: error: matrix 'G41' is not defined (define it with MATRIX G41 = ..., or trace with "
            "--symbolic to use it as a symbol)\n"
            "SET GLOBAL TRANSFORMATION 3 (G41)\n"
            "                             ^\n");
}

TEST(InterpreterError, MatrixLiteralNeeds16Or9Numbers) {
  EXPECT_EQ(failure("MATRIX M = [1 2 3]\n"),
            "test.phs:1:12: error: a matrix needs 16 numbers (4x4, row-major) or 9 (3x3), found 3\n"
            "MATRIX M = [1 2 3]\n"
            "           ^\n");
}

TEST(InterpreterError, MixingMatrixSizesIsAnError) {
  EXPECT_EQ(failure("MATRIX M = TRANSLATE (1, 2) * TRANSLATE 3 (1, 2, 3)\n"),
            "test.phs:1:29: error: cannot multiply a 3x3 matrix by a 4x4 matrix\n"
            "MATRIX M = TRANSLATE (1, 2) * TRANSLATE 3 (1, 2, 3)\n"
            "                            ^\n");
}

TEST(InterpreterError, ThreeDimensionalStatementRejectsA3x3Matrix) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (ROTATE (5), REPLACE)\n"),
            "test.phs:2:29: error: expected a 4x4 matrix, found a 3x3 one\n"
            "SET LOCAL TRANSFORMATION 3 (ROTATE (5), REPLACE)\n"
            "                            ^\n");
}

TEST(InterpreterError, UnknownMatrixFunctionSuggestsTheClosestName) {
  EXPECT_EQ(failure("MATRIX M = ROTATE W (5)\n"),
            "test.phs:1:12: error: unknown matrix function 'ROTATE W' (did you mean 'ROTATE X'?)\n"
            "MATRIX M = ROTATE W (5)\n"
            "           ^\n");
}

TEST(InterpreterError, MatrixFunctionArgumentCountIsChecked) {
  EXPECT_EQ(failure("MATRIX M = TRANSLATE 3 (1, 2)\n"),
            "test.phs:1:12: error: TRANSLATE 3 takes 3 arguments (dx, dy, dz), 2 given\n"
            "MATRIX M = TRANSLATE 3 (1, 2)\n"
            "           ^\n");
}

TEST(InterpreterError, ViewUtilityErrorsAreReportedAsPhigsErrorsAndTheStatementIsIgnored) {
  ScriptRun run;
  run("MATRIX V = EVALUATE VIEW ORIENTATION MATRIX 3 ((0, 0, 0), (0, 0, 0), (0, 1, 0))\n");
  EXPECT_EQ(run.err.str(), "test.phs:1:1: error 159 in EVALUATE VIEW ORIENTATION MATRIX 3: " +
                               std::string(errorText(ErrorCode::ViewPlaneNormalZero)) + "\n");
  EXPECT_FALSE(run.interpreter.matrices().contains("V"));
}

// ---- statements and arguments

TEST(Interpreter, ComposeTypesHaveLongAndShortSpellings) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\n"
      "SET LOCAL TRANSFORMATION 3 (SCALE 3 (1, 1, 1), REPLACE)\nSET LOCAL TRANSFORMATION 3 (SCALE 3 (1, 1, 1), rep)\n"
      "SET LOCAL TRANSFORMATION 3 (SCALE 3 (1, 1, 1), PRECONCATENATE)\nSET LOCAL TRANSFORMATION 3 (SCALE 3 (1, 1, 1), "
      "Pre)\n"
      "SET LOCAL TRANSFORMATION 3 (SCALE 3 (1, 1, 1), POSTCONCATENATE)\nSET LOCAL TRANSFORMATION 3 (SCALE 3 (1, 1, 1), "
      "POST)\n");
  const ComposeType expected[] = {ComposeType::Replace,         ComposeType::Replace,
                                  ComposeType::Preconcatenate,  ComposeType::Preconcatenate,
                                  ComposeType::Postconcatenate, ComposeType::Postconcatenate};
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(std::get<SetLocalTransformation3>(elementAt(run.phigs, 1, i)).compose, expected[i]) << i;
}

TEST(InterpreterError, UnknownComposeTypeListsTheChoices) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (IDENTITY 3 (), AFTER)\n"),
            "test.phs:2:44: error: unknown compose type 'AFTER' (expected REPLACE, PRECONCATENATE, POSTCONCATENATE)\n"
            "SET LOCAL TRANSFORMATION 3 (IDENTITY 3 (), AFTER)\n"
            "                                           ^\n");
}

TEST(Interpreter, PrimitivesTakeOnePointPerArgument) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nPOLYLINE 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\nPOLYMARKER ((1, 2))\n"
      "FILL AREA SET 3 (((0, 0, 0), (1, 0, 0), (0, 1, 0)), ((2, 2, 2), (3, 2, 2), (2, 3, 2)))\n"
      "TEXT 3 ((1, 2, 3), ((1, 0, 0), (0, 0, 1)), \"Ahoj, svet\")\nCLOSE STRUCTURE\n");
  EXPECT_EQ(std::get<Polyline3>(elementAt(run.phigs, 1, 0)).points,
            (std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}));
  EXPECT_EQ(std::get<Polymarker>(elementAt(run.phigs, 1, 1)).points, (std::vector<Point2>{{1, 2}}));
  EXPECT_EQ(std::get<FillAreaSet3>(elementAt(run.phigs, 1, 2)).sets.size(), 2u);
  const auto& text = std::get<Text3>(elementAt(run.phigs, 1, 3));
  EXPECT_EQ(text.text, "Ahoj, svet");
  EXPECT_EQ(text.directions[1], Vector3(0, 0, 1));
}

TEST(Interpreter, AttributesAndNameSetsBecomeElements) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nSET INTERIOR STYLE (SOLID)\nSET EDGE FLAG (ON)\nSET TEXT PATH (UP)\n"
      "ADD NAMES TO SET ((1, 5, 7))\nREMOVE NAMES FROM SET (5)\nSET CHARACTER UP VECTOR ((1, 1))\n"
      "SET LINEWIDTH SCALE FACTOR (2.5)\nCLOSE STRUCTURE\n");
  EXPECT_EQ(std::get<SetInteriorStyle>(elementAt(run.phigs, 1, 0)).style, InteriorStyle::Solid);
  EXPECT_EQ(std::get<SetEdgeFlag>(elementAt(run.phigs, 1, 1)).flag, EdgeFlag::On);
  EXPECT_EQ(std::get<SetTextPath>(elementAt(run.phigs, 1, 2)).path, TextPath::Up);
  EXPECT_EQ(std::get<AddNamesToSet>(elementAt(run.phigs, 1, 3)).names, (std::vector<int>{1, 5, 7}));
  EXPECT_EQ(std::get<RemoveNamesFromSet>(elementAt(run.phigs, 1, 4)).names, (std::vector<int>{5}));
  EXPECT_EQ(std::get<SetCharacterUpVector>(elementAt(run.phigs, 1, 5)).up, Vector2(1, 1));
  EXPECT_EQ(std::get<SetLinewidthScaleFactor>(elementAt(run.phigs, 1, 6)).factor, 2.5);
}

TEST(Interpreter, TextAttributesBecomeElements) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nSET TEXT FONT (2)\nSET TEXT PRECISION (STROKE)\nSET CHARACTER EXPANSION FACTOR (1.5)\n"
      "SET CHARACTER SPACING (-0.1)\nSET TEXT ALIGNMENT (CENTRE, HALF)\nSET TEXT ALIGNMENT (center, normal)\n"
      "CLOSE STRUCTURE\n");
  EXPECT_EQ(std::get<SetTextFont>(elementAt(run.phigs, 1, 0)).font, 2);
  EXPECT_EQ(std::get<SetTextPrecision>(elementAt(run.phigs, 1, 1)).precision, TextPrecision::Stroke);
  EXPECT_EQ(std::get<SetCharacterExpansionFactor>(elementAt(run.phigs, 1, 2)).factor, 1.5);
  EXPECT_EQ(std::get<SetCharacterSpacing>(elementAt(run.phigs, 1, 3)).spacing, -0.1);
  EXPECT_EQ(std::get<SetTextAlignment>(elementAt(run.phigs, 1, 4)).alignment,
            (TextAlignment{HorizontalAlignment::Centre, VerticalAlignment::Half}));
  EXPECT_EQ(std::get<SetTextAlignment>(elementAt(run.phigs, 1, 5)).alignment,
            (TextAlignment{HorizontalAlignment::Centre, VerticalAlignment::Normal}));
}

TEST(Interpreter, AnnotationTextAndItsAttributesBecomeElements) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nANNOTATION TEXT RELATIVE 3 ((1, 2, 3), (0.1, 0, 0), \"a\")\n"
      "ANNOTATION TEXT RELATIVE ((1, 2), (0, -0.1), \"b\")\nSET ANNOTATION TEXT CHARACTER HEIGHT (0.02)\n"
      "SET ANNOTATION TEXT CHARACTER UP VECTOR ((-1, 0))\nSET ANNOTATION TEXT PATH (DOWN)\n"
      "SET ANNOTATION TEXT ALIGNMENT (RIGHT, TOP)\nSET ANNOTATION STYLE (2)\nCLOSE STRUCTURE\n");
  const auto& a = std::get<AnnotationText3>(elementAt(run.phigs, 1, 0));
  EXPECT_EQ(a.referencePoint, Point3(1, 2, 3));
  EXPECT_EQ(a.offset, Vector3(0.1, 0, 0));
  EXPECT_EQ(a.text, "a");
  EXPECT_EQ(std::get<AnnotationText>(elementAt(run.phigs, 1, 1)).offset, Vector2(0, -0.1));
  EXPECT_EQ(std::get<SetAnnotationTextCharacterHeight>(elementAt(run.phigs, 1, 2)).height, 0.02);
  EXPECT_EQ(std::get<SetAnnotationTextCharacterUpVector>(elementAt(run.phigs, 1, 3)).up, Vector2(-1, 0));
  EXPECT_EQ(std::get<SetAnnotationTextPath>(elementAt(run.phigs, 1, 4)).path, TextPath::Down);
  EXPECT_EQ(std::get<SetAnnotationTextAlignment>(elementAt(run.phigs, 1, 5)).alignment,
            (TextAlignment{HorizontalAlignment::Right, VerticalAlignment::Top}));
  EXPECT_EQ(std::get<SetAnnotationStyle>(elementAt(run.phigs, 1, 6)).style, 2);
}

TEST(Interpreter, ModellingClippingStatementsBecomeElements) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nSET MODELLING CLIPPING VOLUME 3 (INTERSECT, ((0.5, 0, 0), (-1, 0, 0)), ((0, 0, 1), (0, 0, "
      "1)))\n"
      "SET MODELLING CLIPPING VOLUME (REPLACE, ((1, 2), (0, -1)))\nSET MODELLING CLIPPING VOLUME 3 (REPLACE)\n"
      "SET MODELLING CLIPPING INDICATOR (CLIP)\nRESTORE MODELLING CLIPPING VOLUME\nRESTORE MODELLING CLIPPING VOLUME "
      "()\n"
      "CLOSE STRUCTURE\n");
  EXPECT_EQ(run.err.str(), "");
  EXPECT_EQ(elementAt(run.phigs, 1, 0),
            Element(SetModellingClippingVolume3{ModellingClippingOperator::Intersect,
                                                {{{0.5, 0, 0}, {-1, 0, 0}}, {{0, 0, 1}, {0, 0, 1}}}}));
  EXPECT_EQ(elementAt(run.phigs, 1, 1),
            Element(SetModellingClippingVolume{ModellingClippingOperator::Replace, {{{1, 2}, {0, -1}}}}));
  EXPECT_EQ(elementAt(run.phigs, 1, 2), Element(SetModellingClippingVolume3{ModellingClippingOperator::Replace, {}}));
  EXPECT_EQ(elementAt(run.phigs, 1, 3), Element(SetModellingClippingIndicator{ClippingIndicator::Clip}));
  EXPECT_EQ(elementAt(run.phigs, 1, 4), Element(RestoreModellingClippingVolume{}));
  EXPECT_EQ(elementAt(run.phigs, 1, 5), Element(RestoreModellingClippingVolume{}));
}

TEST(InterpreterError, AHalfSpaceIsAPointAndANormal) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nSET MODELLING CLIPPING VOLUME 3 (REPLACE, (0, 0, 1))\n"),
            "test.phs:2:43: error: expected a half-space (point, normal)\n"
            "SET MODELLING CLIPPING VOLUME 3 (REPLACE, (0, 0, 1))\n"
            "                                          ^\n");
}

TEST(InterpreterError, TextAttributeKeywordsAreCheckedWithTheirNames) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nSET TEXT PRECISION (EXACT)\n"),
            "test.phs:2:21: error: unknown text precision 'EXACT' (expected STRING, CHAR, STROKE)\n"
            "SET TEXT PRECISION (EXACT)\n"
            "                    ^\n");
  EXPECT_EQ(
      failure("OPEN STRUCTURE (1)\nSET TEXT ALIGNMENT (LEFT, MIDDLE)\n"),
      "test.phs:2:27: error: unknown vertical text alignment 'MIDDLE' (expected NORMAL, TOP, CAP, HALF, BASE, BOTTOM)\n"
      "SET TEXT ALIGNMENT (LEFT, MIDDLE)\n"
      "                          ^\n");
}

TEST(InterpreterError, UnknownStatementSuggestsTheClosestName) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nEXECUTE STRUCTUR (2)\n"),
            "test.phs:2:1: error: unknown statement 'EXECUTE STRUCTUR' (did you mean 'EXECUTE STRUCTURE'?)\n"
            "EXECUTE STRUCTUR (2)\n"
            "^\n");
}

TEST(InterpreterError, SemanticErrorsAreFoundBeforeAnythingRuns) {
  ScriptRun run;
  try {
    run("OPEN STRUCTURE (1)\nLABEL (1, 2)\n");
    FAIL() << "expected an error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.message(), "LABEL takes 1 argument (label), 2 given");
  }
  EXPECT_FALSE(run.phigs.inquireOpenStructure().has_value());
}

TEST(InterpreterError, IntegersMustBeWholeNumbersInRange) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1.5)\n"),
            "test.phs:1:17: error: expected an integer in [-2147483648, 2147483647]\nOPEN STRUCTURE (1.5)\n            "
            "    ^\n");
  EXPECT_EQ(failure("OPEN STRUCTURE (3e10)\n").substr(0, 64),
            "test.phs:1:17: error: expected an integer in [-2147483648, 21474");
}

TEST(InterpreterError, NonFiniteArithmeticIsAnError) {
  EXPECT_EQ(failure("MATRIX M = SCALE 3 (1e308 * 10, 1, 1)\n"),
            "test.phs:1:27: error: the value is not a finite number\nMATRIX M = SCALE 3 (1e308 * 10, 1, 1)\n"
            "                          ^\n");
  EXPECT_EQ(failure("MATRIX M = SCALE 3 (1 / 0, 1, 1)\n").substr(0, 39), "test.phs:1:23: error: division by zero\n");
}

TEST(InterpreterError, NanIsNotANumberLiteral) {
  EXPECT_EQ(failure("MATRIX M = SCALE 3 (NaN, 1, 1)\n"),
            "test.phs:1:21: error: unknown variable 'NaN' (numbers are literals, PI, or FOR loop variables)\n"
            "MATRIX M = SCALE 3 (NaN, 1, 1)\n"
            "                    ^\n");
}

TEST(InterpreterError, WrongArgumentKindNamesWhatWasExpected) {
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nPOLYLINE 3 ((0, 0), (1, 1))\n"),
            "test.phs:2:13: error: expected a list of 3 numbers, found a list of 2\nPOLYLINE 3 ((0, 0), (1, 1))\n"
            "            ^\n");
  EXPECT_EQ(failure("OPEN STRUCTURE (1)\nTEXT ((0, 0), hello)\n"),
            "test.phs:2:15: error: expected a string in double quotes, found the name 'hello'\nTEXT ((0, 0), hello)\n"
            "              ^\n");
}

TEST(InterpreterError, UnitOnlyWhereAnAngleIsExpected) {
  EXPECT_EQ(failure("MATRIX M = TRANSLATE 3 (1 rad, 0, 0)\n"),
            "test.phs:1:27: error: the unit 'rad' is only allowed where an angle is expected\n"
            "MATRIX M = TRANSLATE 3 (1 rad, 0, 0)\n"
            "                          ^\n");
}

// ---- PHIGS errors

TEST(Interpreter, PhigsErrorIsReportedWithTheStatementLocationAndTheRunContinues) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nLABEL (1)\nSET ELEMENT POINTER AT LABEL (7)\nLABEL (2)\nCLOSE STRUCTURE\n");
  EXPECT_EQ(run.err.str(), "test.phs:3:1: error 205 in SET ELEMENT POINTER AT LABEL: " +
                               std::string(errorText(ErrorCode::LabelNotFound)) + "\n");
  EXPECT_EQ(run.phigs.store().find(StructureId{1})->size(), 2u);
  EXPECT_EQ(run.interpreter.phigsErrorCount(), 1);
}

TEST(Interpreter, StrictModeMakesThePhigsErrorFatal) {
  ScriptOptions strict;
  strict.strict = true;
  ScriptRun run(strict);
  try {
    run("OPEN STRUCTURE (1)\nSET ELEMENT POINTER AT LABEL (7)\nLABEL (2)\n");
    FAIL() << "expected an error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Phigs);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.diagnostic(), "test.phs:2:1: error 205 in SET ELEMENT POINTER AT LABEL: " +
                                  std::string(errorText(ErrorCode::LabelNotFound)) + "\n");
  }
  EXPECT_TRUE(run.phigs.store().find(StructureId{1})->empty());
}

TEST(Interpreter, ErrorHandlingModeOffSilencesPhigsErrors) {
  ScriptRun run;
  run("SET ERROR HANDLING MODE (OFF)\nCLOSE STRUCTURE\n");
  EXPECT_EQ(run.err.str(), "");
}

// ---- workstations and hooks

TEST(Interpreter, PostStructureWithOneArgumentOpensWorkstationOneWithTheDefaultType) {
  ScriptRun run;
  run("OPEN STRUCTURE (4)\nCLOSE STRUCTURE\nPOST STRUCTURE (4)\n");
  const Workstation* ws = run.phigs.workstation(WorkstationId{1});
  ASSERT_NE(ws, nullptr);
  EXPECT_EQ(ws->type(), "trace");
  ASSERT_EQ(ws->postedStructures().size(), 1u);
  EXPECT_EQ(ws->postedStructures().begin()->priority, 0.5);
}

TEST(Interpreter, HostChoosesTheDefaultWorkstationType) {
  ScriptOptions options;
  options.defaultWorkstationType = "recorder";
  ScriptRun run(options);
  run.phigs.registerWorkstationType(
      "recorder", [](WorkstationId id, const std::string&) { return std::make_unique<TraceWorkstation>(id); });
  run("POST STRUCTURE (4)\n");
  EXPECT_NE(run.phigs.workstation(WorkstationId{1}), nullptr);
}

TEST(Interpreter, PostingWithNoWorkstationOpenIsPhigsError3) {
  ScriptRun run;
  run("POST STRUCTURE (2, 4, 0.5)\n");
  EXPECT_EQ(run.err.str(), "test.phs:1:1: error 3 in POST STRUCTURE: " +
                               std::string(errorText(ErrorCode::RequiresWorkstationOpen)) + "\n");
}

TEST(Interpreter, PostingToAClosedWorkstationIsPhigsError54) {
  ScriptRun run;
  run("POST STRUCTURE (4)\nPOST STRUCTURE (2, 4, 0.5)\n");  // the first opens workstation 1
  EXPECT_EQ(run.err.str(), "test.phs:2:1: error 54 in POST STRUCTURE: " +
                               std::string(errorText(ErrorCode::WorkstationNotOpen)) + "\n");
}

TEST(InterpreterError, PostStructureTakesOneOrThreeArguments) {
  EXPECT_EQ(failure("POST STRUCTURE (1, 4)\n"),
            "test.phs:1:20: error: POST STRUCTURE takes (structure) or (workstation, structure, priority)\n"
            "POST STRUCTURE (1, 4)\n"
            "                   ^\n");
}

TEST(Interpreter, UpdateWorkstationAndSleepCallTheHostHooks) {
  std::vector<std::string> calls;
  ScriptHooks hooks;
  hooks.sleep = [&](double ms) { calls.push_back("sleep " + std::to_string(static_cast<int>(ms))); };
  hooks.workstationUpdated = [&](WorkstationId ws) { calls.push_back("update " + std::to_string(toInt(ws))); };
  ScriptRun run({}, hooks);
  run("OPEN WORKSTATION (1, \"trace\")\nFOR i = 1 TO 2\nUPDATE WORKSTATION (1)\nSLEEP (i * 10)\nEND FOR\n"
      "UPDATE WORKSTATION (3)\n");
  EXPECT_EQ(calls, (std::vector<std::string>{"update 1", "sleep 10", "update 1", "sleep 20"}));
}

TEST(Interpreter, WorkstationTablesAndFilters) {
  ScriptRun run;
  run("OPEN WORKSTATION (1)\nSET COLOUR REPRESENTATION (1, 2, (1, 0.5, 0))\n"
      "SET WORKSTATION WINDOW 3 (1, (0, 0.5, 0, 0.5, 0, 1))\nSET PICK FILTER (1, (1, 2), ())\n"
      "SET VIEW REPRESENTATION 3 (1, 1, SCALE 3 (2, 2, 2), IDENTITY 3 (), (0, 1, 0, 1, 0, 1), NOCLIP, CLIP, CLIP)\n"
      "INQUIRE COLOUR REPRESENTATION (1, 2)\n");
  const Workstation& ws = *run.phigs.workstation(WorkstationId{1});
  EXPECT_EQ(ws.realizedColour(2), (Colour{1, 0.5, 0}));
  EXPECT_EQ(ws.window(), (Limit3{0, 0.5, 0, 0.5, 0, 1}));
  EXPECT_TRUE(ws.pickFilter().inclusion.contains(2));
  EXPECT_EQ(ws.view(1).orientation, scale3({2, 2, 2}));
  EXPECT_FALSE(ws.view(1).xyClip);
  EXPECT_EQ(run.out.str(), "COLOUR REPRESENTATION 1 2: 1 0.5 0\n");
}

TEST(Interpreter, PickPrintsNoneOrThePath) {
  ScriptRun run;
  run("OPEN WORKSTATION (1)\nPICK (1, 0.5, 0.5)\n");
  EXPECT_EQ(run.err.str(),
            "test.phs:2:1: error 60 in PICK: " + std::string(errorText(ErrorCode::WorkstationNotOutin)) + "\n");
}

// ---- inquiries print

TEST(Interpreter, InquiriesPrintTheirResults) {
  ScriptRun run;
  run("OPEN STRUCTURE (4)\nLABEL (1)\nEXECUTE STRUCTURE (6)\nINQUIRE ELEMENT POINTER\nINQUIRE OPEN STRUCTURE\n"
      "INQUIRE CURRENT ELEMENT TYPE\nINQUIRE CURRENT ELEMENT CONTENT\nINQUIRE EDIT MODE\nCLOSE STRUCTURE\n"
      "INQUIRE OPEN STRUCTURE\nINQUIRE STRUCTURE IDENTIFIERS\nINQUIRE STRUCTURE STATUS (6)\n"
      "INQUIRE ELEMENT TYPE (4, 1)\nINQUIRE PATHS TO ANCESTORS (6, TOP_FIRST, 0)\n"
      "ELEMENT SEARCH (4, 0, FORWARD, (execute_structure), ())\nELEMENT SEARCH (4, 0, FORWARD, polyline3, ())\n"
      "TRANSFORM POINT 3 ((1, 1, 1), TRANSLATE 3 (1, 2, 3))\nPRINT MATRIX (SCALE 3 (2, 3, 4))\n");
  EXPECT_EQ(run.out.str(),
            "ELEMENT POINTER: 2\n"
            "OPEN STRUCTURE: 4\n"
            "CURRENT ELEMENT TYPE: EXECUTE STRUCTURE\n"
            "CURRENT ELEMENT CONTENT: EXECUTE STRUCTURE (6)\n"
            "EDIT MODE: INSERT\n"
            "OPEN STRUCTURE: NONE\n"
            "STRUCTURE IDENTIFIERS: 4 6\n"
            "STRUCTURE STATUS 6: EMPTY\n"
            "ELEMENT TYPE 4 1: LABEL\n"
            "PATHS TO ANCESTORS 6: 1 path\n"
            "  (4, 2) (6, 0)\n"
            "ELEMENT SEARCH: SUCCESS 2\n"
            "ELEMENT SEARCH: FAILURE\n"
            "TRANSFORM POINT 3: 2 3 4\n"
            "MATRIX: [2 0 0 0; 0 3 0 0; 0 0 4 0; 0 0 0 1]\n");
}

TEST(Interpreter, InquiryErrorsAreReportedLikePhigsErrors) {
  ScriptRun run;
  run("INQUIRE ELEMENT POINTER\n");
  EXPECT_EQ(run.out.str(), "");
  EXPECT_EQ(run.err.str(), "test.phs:1:1: error 5 in INQUIRE ELEMENT POINTER: " +
                               std::string(errorText(ErrorCode::RequiresStructureOpen)) + "\n");
}

// ---- loops

TEST(Interpreter, ForLoopRunsInclusiveRangesWithSteps) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nFOR i = 1 TO 3\nLABEL (i)\nEND FOR\nFOR k = 10 TO 0 STEP -5\nLABEL (k + 100)\nEND FOR\n"
      "CLOSE STRUCTURE\n");
  std::vector<int> labels;
  for (const Element& e : run.phigs.store().find(StructureId{1})->elements())
    labels.push_back(std::get<Label>(e).label);
  EXPECT_EQ(labels, (std::vector<int>{1, 2, 3, 110, 105, 100}));
}

TEST(Interpreter, LoopVariableIsScopedToItsLoop) {
  EXPECT_EQ(failure("FOR i = 1 TO 1\nEND FOR\nOPEN STRUCTURE (i)\n"),
            "test.phs:3:17: error: unknown variable 'i' (numbers are literals, PI, or FOR loop variables)\n"
            "OPEN STRUCTURE (i)\n"
            "                ^\n");
}

TEST(InterpreterError, StepZeroIsAnError) {
  EXPECT_EQ(failure("FOR i = 1 TO 2 STEP 0\nEND FOR\n"),
            "test.phs:1:21: error: FOR loop STEP must not be 0\nFOR i = 1 TO 2 STEP 0\n                    ^\n");
}

TEST(InterpreterError, LoopsCannotRunForever) {
  ScriptOptions options;
  options.maxLoopIterations = 1000;
  EXPECT_EQ(failure("FOR i = 1 TO 1e300\nEND FOR\n", options),
            "test.phs:1:1: error: FOR loops ran more than 1000 iterations; stopping (is the range what you meant?)\n"
            "FOR i = 1 TO 1e300\n"
            "^\n");
}

TEST(InterpreterError, SleepNeedsANonNegativeDuration) {
  EXPECT_EQ(failure("SLEEP (-1)\n"),
            "test.phs:1:8: error: SLEEP needs a duration of at least 0 milliseconds\nSLEEP (-1)\n       ^\n");
}

TEST(Interpreter, MatricesAndSessionPersistAcrossRuns) {
  ScriptRun run;
  run("MATRIX A = SCALE 3 (2, 2, 2)\n");
  run("OPEN STRUCTURE (1)\nSET GLOBAL TRANSFORMATION 3 (A)\nCLOSE STRUCTURE\n");
  EXPECT_EQ(std::get<SetGlobalTransformation3>(elementAt(run.phigs, 1, 0)).matrix, scale3({2, 2, 2}));
}

TEST(Interpreter, SeedExampleTracesTheTextbookTable) {
  ScriptRun run(symbolic());
  run(test::sourceFile("structures/example_19_1.phs"));
  const auto rows = traceWorkstation(run.phigs.store(), *run.phigs.workstation(WorkstationId{1}));
  ASSERT_EQ(rows.size(), 14u);
  EXPECT_EQ(rows[10].label, "local(L72,PRECONCATENATE)");
  EXPECT_EQ(rows[10].symbolicComposite.toString(), "G41*L42*L41*L71*L72");
}

// ---- animation statements (docs/animation.md)

TEST(Interpreter, AnimationStatementsBuildRoutesThatApplyAnimationRunsThroughTheEditingModel) {
  ScriptRun run;
  run(R"(OPEN STRUCTURE (1)
LABEL (7)
SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (5, 0, 0), PRECONCATENATE)
CLOSE STRUCTURE
TIME SENSOR (clock, 2, 1)
ANGLE INTERPOLATOR (swing, (0, 1), (0, 90))
TRANSFORMATION TARGET (elbow, 1, 7)
SET TARGET FIELD (elbow, ROTATION_AXIS, (0, 1, 0))
ROUTE (clock, swing)
ROUTE (swing, elbow, ROTATION_ANGLE)
APPLY ANIMATION (2)
PRINT ANIMATION (2)
)");
  const auto& e = std::get<SetLocalTransformation3>(elementAt(run.phigs, 1, 1));
  expectMatrixNear(e.matrix, rotateY(std::numbers::pi / 4));  // half way through 90°, about y
  EXPECT_EQ(e.compose, ComposeType::Preconcatenate);
  EXPECT_EQ(e.name, "elbow");
  EXPECT_EQ(run.out.str(), "ANIMATION AT 2:\n  elbow.rotation angle = 0.7853981633974483\n");
  run("APPLY ANIMATION (0)\n");  // before the clock starts: as the program made it
  run("TIME SENSOR (off, 1, 0, 0, NOLOOP, DISABLED)\nROUTE (off, swing)\nAPPLY ANIMATION (0.5)\n");  // disabled: sends nothing
  expectMatrixNear(std::get<SetLocalTransformation3>(elementAt(run.phigs, 1, 1)).matrix, translate3({5, 0, 0}));
  EXPECT_EQ(run.interpreter.phigsErrorCount(), 0);
}

TEST(Interpreter, AMalformedAnimationStopsTheProgramWithALocatedReason) {
  const std::string base = "TIME SENSOR (clock, 1)\nPOSITION INTERPOLATOR (move, (0, 1), ((0, 0, 0), (1, 0, 0)))\n";
  EXPECT_EQ(failure(base + "ROUTE (move, clock)\n"),
            "test.phs:3:1: error: route move -> clock: a time sensor takes no routes\n"
            "ROUTE (move, clock)\n^\n");
  EXPECT_NE(failure(base + "SCALAR INTERPOLATOR (s, (1, 0), (0, 1))\n")
                .find("test.phs:3:1: error: s: keys must not decrease"),
            std::string::npos);
  EXPECT_NE(
      failure(base + "TRANSFORMATION TARGET (t, 9, 1)\n").find("test.phs:3:1: error: t: structure 9 does not exist"),
      std::string::npos);
  EXPECT_NE(failure("TIME SENSOR (clock, 0)\n").find("the cycle interval must be a positive number of seconds"),
            std::string::npos);
  EXPECT_NE(failure(base + "ROUTE (clock, move, SIDEWAYS)\n").find("transformation field"), std::string::npos);
  EXPECT_NE(failure(base + "ORIENTATION INTERPOLATOR (o, (0), ((0, 0, 1)))\n").find("a tuple of 4 numbers"),
            std::string::npos);
  EXPECT_NE(failure("TIME SENSOR (1, 1)\n").find("expected the name of an animation node"), std::string::npos);
}

TEST(Interpreter, InteriorStyleIndexAndPatternAttributesBecomeElements) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nSET INTERIOR STYLE INDEX (3)\nSET PATTERN SIZE ((0.5, 2))\n"
      "SET PATTERN REFERENCE POINT ((1, -2))\n"
      "SET PATTERN REFERENCE POINT AND VECTORS ((1, 2, 3), ((0, 1, 0), (0, 0, 1)))\nCLOSE STRUCTURE\n");
  EXPECT_EQ(run.err.str(), "");
  EXPECT_EQ(std::get<SetInteriorStyleIndex>(elementAt(run.phigs, 1, 0)).index, 3);
  EXPECT_EQ(std::get<SetPatternSize>(elementAt(run.phigs, 1, 1)).size, Vector2(0.5, 2));
  EXPECT_EQ(std::get<SetPatternReferencePoint>(elementAt(run.phigs, 1, 2)).point, Point2(1, -2));
  const auto& pv = std::get<SetPatternReferencePointAndVectors>(elementAt(run.phigs, 1, 3));
  EXPECT_EQ(pv.point, Point3(1, 2, 3));
  EXPECT_EQ(pv.vectors[0], Vector3(0, 1, 0));
  EXPECT_EQ(pv.vectors[1], Vector3(0, 0, 1));
}

TEST(Interpreter, CellArraysTakeTheirCornersThenDxDyAndTheIndicesRowByRow) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nCELL ARRAY 3 ((0, 0, 0), (2, 0, 0), (0, 1, 1), 3, 2, (1, 2, 3, 4, 5, 6))\n"
      "CELL ARRAY ((1, 1), (3, 2), 1, 1, 9)\nCELL ARRAY ((0, 0), (1, 1), -1, 1, ())\n"
      "CELL ARRAY ((0, 0), (1, 1), 2, 2, (1, 2, 3))\nCELL ARRAY 3 ((0, 0, 0), (1, 0, 0), (0, 1, 0), 1, 1, (-2))\n"
      "CLOSE STRUCTURE\n");
  const auto& c3 = std::get<CellArray3>(elementAt(run.phigs, 1, 0));
  EXPECT_EQ(c3.q, Point3(2, 0, 0));
  EXPECT_EQ(c3.r, Point3(0, 1, 1));
  EXPECT_EQ(c3.colours, (ColourIndexArray{3, 2, {1, 2, 3, 4, 5, 6}}));
  const auto& c = std::get<CellArray>(elementAt(run.phigs, 1, 1));
  EXPECT_EQ(c.p, Point2(1, 1));
  EXPECT_EQ(c.colours, (ColourIndexArray{1, 1, {9}}));
  EXPECT_EQ(run.phigs.store().find(StructureId{1})->elements().size(), 2u);  // the three in error are ignored
  const std::string dims = std::string(errorText(ErrorCode::ColourArrayDimensionsInvalid));
  EXPECT_EQ(run.err.str(), "test.phs:4:1: error 117 in CELL ARRAY: " + dims + "\n" +
                               "test.phs:5:1: error 117 in CELL ARRAY: " + dims + "\n" +
                               "test.phs:6:1: error 113 in CELL ARRAY 3: " +
                               std::string(errorText(ErrorCode::ColourIndexInvalid)) + "\n");
}

TEST(Interpreter, GdpsTakeTheirIdentifierDataRecordAndPointsAndGsesTheirIdentifierAndData) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nGENERALIZED DRAWING PRIMITIVE 3 (-3, (0.5, 0, PI), (1, 2, 3))\n"
      "GENERALIZED DRAWING PRIMITIVE (-8, (), (0, 0), (2, 0), (0, 1))\nGENERALIZED DRAWING PRIMITIVE (-2, 0.25, (1, "
      "1))\n"
      "GENERALIZED STRUCTURE ELEMENT (5, \"abc\")\n"
      "CLOSE STRUCTURE\nINQUIRE ELEMENT CONTENT (1, 1)\n");
  const auto& g3 = std::get<GeneralizedDrawingPrimitive3>(elementAt(run.phigs, 1, 0));
  EXPECT_EQ(g3.identifier, -3);
  EXPECT_EQ(g3.data, (std::vector<double>{0.5, 0, std::numbers::pi}));
  EXPECT_EQ(g3.points, (std::vector<Point3>{{1, 2, 3}}));
  const auto& e = std::get<GeneralizedDrawingPrimitive>(elementAt(run.phigs, 1, 1));
  EXPECT_TRUE(e.data.empty());
  EXPECT_EQ(e.points.size(), 3u);
  EXPECT_EQ(std::get<GeneralizedDrawingPrimitive>(elementAt(run.phigs, 1, 2)).data, std::vector<double>{0.25});
  EXPECT_EQ(std::get<GeneralizedStructureElement>(elementAt(run.phigs, 1, 3)), (GeneralizedStructureElement{5, "abc"}));
  EXPECT_EQ(run.err.str(), "");
  EXPECT_NE(run.out.str().find("GENERALIZED DRAWING PRIMITIVE 3 (-3, (0.5, 0, 3.14159265358979"), std::string::npos)
      << run.out.str();
}

TEST(Interpreter, PatternRepresentationIsSetRowByRowAndInquired) {
  ScriptRun run;
  run("OPEN WORKSTATION (1)\nSET PATTERN REPRESENTATION (1, 2, 3, 2, (2, 3, 4, 5, 6, 7))\n"
      "INQUIRE PATTERN REPRESENTATION (1, 2)\nINQUIRE PATTERN REPRESENTATION (1, 9)\n");
  EXPECT_EQ(run.err.str(), "");
  EXPECT_EQ(run.phigs.workstation(WorkstationId{1})->realizedPattern(2),
            (PatternRepresentation{3, 2, {2, 3, 4, 5, 6, 7}}));
  EXPECT_EQ(run.out.str(),
            "PATTERN REPRESENTATION 1 2: 3 x 2: 2 3 4 / 5 6 7\n"
            "PATTERN REPRESENTATION 1 9: 2 x 2: 1 0 / 0 1\n");
}

TEST(Interpreter, PatternRepresentationErrorsAreReportedWithTheirIsoNumbersAndChangeNothing) {
  ScriptRun run;
  run("OPEN WORKSTATION (1)\nSET PATTERN REPRESENTATION (1, 0, 1, 1, (1))\n"
      "SET PATTERN REPRESENTATION (1, 2, 0, 1, ())\nSET PATTERN REPRESENTATION (1, 2, 2, 1, (1, -4))\n"
      "INQUIRE PATTERN REPRESENTATION (1, 0)\n");
  const std::string fn = " in SET PATTERN REPRESENTATION: ";
  EXPECT_EQ(run.err.str(), "test.phs:2:1: error 112" + fn + std::string(errorText(ErrorCode::PatternIndexInvalid)) +
                               "\n" + "test.phs:3:1: error 116" + fn +
                               std::string(errorText(ErrorCode::PatternDimensionsInvalid)) + "\n" +
                               "test.phs:4:1: error 113" + fn + std::string(errorText(ErrorCode::ColourIndexInvalid)) +
                               "\n" + "test.phs:5:1: error 112 in INQUIRE PATTERN REPRESENTATION: " +
                               std::string(errorText(ErrorCode::PatternIndexInvalid)) + "\n");
  const auto& table = run.phigs.workstation(WorkstationId{1})->patternTable();
  EXPECT_EQ(table.size(), 1u);
  EXPECT_EQ(table.at(1), predefinedPattern());
}

TEST(Interpreter, PatternRepresentationWithTooFewColourIndicesIsError116) {
  ScriptRun run;
  run("OPEN WORKSTATION (1)\nSET PATTERN REPRESENTATION (1, 2, 2, 2, (1, 0, 1))\n");
  EXPECT_EQ(run.err.str(), "test.phs:2:1: error 116 in SET PATTERN REPRESENTATION: " +
                               std::string(errorText(ErrorCode::PatternDimensionsInvalid)) + "\n");
  EXPECT_EQ(run.phigs.workstation(WorkstationId{1})->patternTable().size(), 1u);
}

TEST(Interpreter, BundleRepresentationsAreSetAndInquired) {
  ScriptRun run;
  run("OPEN WORKSTATION (1)\nSET POLYLINE REPRESENTATION (1, 6, 2, 1.5, 7)\n"
      "SET POLYMARKER REPRESENTATION (1, 6, 4, 2, 3)\nSET TEXT REPRESENTATION (1, 6, 2, CHAR, 1.25, 0.5, 2)\n"
      "SET INTERIOR REPRESENTATION (1, 6, HATCH, 2, 5)\nSET EDGE REPRESENTATION (1, 6, ON, 3, 2, 4)\n"
      "INQUIRE POLYLINE REPRESENTATION (1, 6, SET)\nINQUIRE POLYMARKER REPRESENTATION (1, 6, SET)\n"
      "INQUIRE TEXT REPRESENTATION (1, 6, SET)\nINQUIRE INTERIOR REPRESENTATION (1, 6, SET)\n"
      "INQUIRE EDGE REPRESENTATION (1, 6, SET)\nINQUIRE POLYLINE REPRESENTATION (1, 9, REALIZED)\n"
      "INQUIRE EDGE REPRESENTATION (1, 9, SET)\nSET POLYLINE REPRESENTATION (1, 2, 9, 1, 1)\n");
  EXPECT_EQ(run.out.str(),
            "POLYLINE REPRESENTATION 1 6: linetype 2, linewidth 1.5, colour 7\n"
            "POLYMARKER REPRESENTATION 1 6: marker type 4, marker size 2, colour 3\n"
            "TEXT REPRESENTATION 1 6: font 2, CHAR, expansion 1.25, spacing 0.5, colour 2\n"
            "INTERIOR REPRESENTATION 1 6: HATCH, style index 2, colour 5\n"
            "EDGE REPRESENTATION 1 6: edge flag ON, edgetype 3, edgewidth 2, colour 4\n"
            "POLYLINE REPRESENTATION 1 9: linetype 1, linewidth 1, colour 1\n");
  EXPECT_EQ(run.err.str(), "test.phs:13:1: error 101 in INQUIRE EDGE REPRESENTATION: " +
                               std::string(errorText(ErrorCode::RepresentationNotDefined)) + "\n" +
                               "test.phs:14:1: error 104 in SET POLYLINE REPRESENTATION: " +
                               std::string(errorText(ErrorCode::LinetypeNotAvailable)) + "\n");
  EXPECT_EQ(run.phigs.workstation(WorkstationId{1})->bundleTables().polyline.at(2), predefinedBundles().polyline.at(2));
}

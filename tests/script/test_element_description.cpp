// The recipe of docs/architecture.md, "Adding an element type", compiled: a sample element type
// described in this file gets validation, attribute application, trace and archive text and
// its statement's parser and usage from the same templates the library's element types use.
#include "script_test_support.hpp"

#include <phigs/script/element_statements.hpp>
#include <phigs/trace_arguments.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace phigs {
namespace {

// BEGIN sample element
/// SET SAMPLE MARKER SIZE: sets the marker size scale factor (a sample attribute).
struct SetSampleMarkerSize {
  double factor = 1.0;
  static constexpr std::string_view function = "SET SAMPLE MARKER SIZE";
  static constexpr ElementKind kind = ElementKind::Attribute;
  static constexpr auto entries = &TraversalAttributes::markerSizeScaleFactor;
  static constexpr auto arguments() { return std::tuple{arg(&SetSampleMarkerSize::factor, as::number, "factor")}; }
  bool operator==(const SetSampleMarkerSize&) const = default;
};
// END sample element

static_assert(ElementDescription<SetSampleMarkerSize>);

struct StatementInfoCheck {
  const char* name;
  std::size_t min, max;
  const char* parameters;
};

/// An undo log that keeps what applyAttribute saved.
struct RecordingUndo {
  std::vector<double> saved;
  void save(double& entry) { saved.push_back(entry); }
  template <class V>
  void save(V&) {
    ADD_FAILURE() << "an entry the sample does not set was saved";
  }
  void nameChanged(NameSetChange, int) { ADD_FAILURE() << "the sample changes no names"; }
};

TEST(ElementDescription, TheSampleIsValidatedAsElementCreationValidates) {
  EXPECT_EQ(validateArguments(SetSampleMarkerSize{2.5}), ErrorCode::None);
  EXPECT_EQ(validateArguments(SetSampleMarkerSize{std::nan("")}), ErrorCode::ValueNotFinite);
  EXPECT_EQ(validateArguments(SetSampleMarkerSize{std::numeric_limits<double>::infinity()}), ErrorCode::ValueNotFinite);
}

TEST(ElementDescription, TheSampleSetsItsStateEntryAndSavesTheOldValue) {
  TraversalAttributes state;
  state.markerSizeScaleFactor = 0.75;
  RecordingUndo undo;
  applyAttribute(state, SetSampleMarkerSize{2.5}, undo);
  EXPECT_EQ(state.markerSizeScaleFactor, 2.5);
  EXPECT_EQ(undo.saved, std::vector<double>{0.75});
  TraversalAttributes expected;
  expected.markerSizeScaleFactor = 2.5;
  EXPECT_EQ(state, expected);  // nothing else changed
}

TEST(ElementDescription, TheSampleHasTraceAndArchiveText) {
  EXPECT_EQ(traceArguments(SetSampleMarkerSize{1.0 / 3.0}), "0.333333");
  EXPECT_EQ(script::elementStatementText(SetSampleMarkerSize{1.0 / 3.0}, {}),
            "SET SAMPLE MARKER SIZE (0.3333333333333333)");
}

TEST(ElementDescription, TheSampleStatementReadsItsArgumentsAndShowsItsUsage) {
  // The parser only knows shipped statement names: read the arguments of one with the same shape.
  const script::SourceFile source{"test.phs",
                                  "SET MARKER SIZE SCALE FACTOR (1.5 + 1)\nSET MARKER SIZE SCALE FACTOR (ON)\n"};
  const script::Program program = script::parse(source);
  script::test::ScriptRun run;
  EXPECT_EQ(script::readElement<SetSampleMarkerSize>(run.interpreter, program.statements[0].args),
            SetSampleMarkerSize{2.5});
  EXPECT_THROW(script::readElement<SetSampleMarkerSize>(run.interpreter, program.statements[1].args),
               script::ScriptError);
  const script::StatementInfo info = script::elementStatementUsage<SetSampleMarkerSize>();
  EXPECT_EQ(info.minArgs, 1u);
  EXPECT_EQ(info.maxArgs, 1u);
  EXPECT_EQ(info.parameters, "factor");
}

TEST(ElementDescription, TheLibraryStatementsComeFromTheDescriptions) {
  const auto& table = script::statementTable();
  const StatementInfoCheck checks[] = {
      {"SET TEXT ALIGNMENT", 2, 2, "NORMAL | LEFT | CENTRE | RIGHT, NORMAL | TOP | CAP | HALF | BASE | BOTTOM"},
      {"SET INTERIOR STYLE", 1, 1, "HOLLOW | SOLID | PATTERN | HATCH | EMPTY"},
      {"SET EDGE FLAG", 1, 1, "ON | OFF"},
      {"POLYLINE 3", 0, SIZE_MAX, "(x, y, z), ..."},
      {"TEXT 3", 3, 3, "(x, y, z), ((dx1, dy1, dz1), (dx2, dy2, dz2)), \"text\""},
      {"SET LOCAL TRANSFORMATION 3", 2, 2, "matrix, compose type"},
  };
  for (const auto& c : checks) {
    SCOPED_TRACE(c.name);
    const auto it = table.find(c.name);
    ASSERT_NE(it, table.end());
    EXPECT_EQ(it->second.minArgs, c.min);
    EXPECT_EQ(it->second.maxArgs, c.max);
    EXPECT_EQ(it->second.parameters, c.parameters);
  }
}

TEST(ElementDescription, TheArchitectureDocShowsTheSampleOfThisTest) {
  // The doc's example is this file's sample, word for word: the recipe shown is the one compiled.
  const std::string test = script::test::sourceFile("tests/script/test_element_description.cpp");
  const std::string doc = script::test::sourceFile("docs/architecture.md");
  const auto begin = test.find("// BEGIN sample element\n"), end = test.find("// END sample element");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string sample = test.substr(begin + 24, end - begin - 24);
  EXPECT_NE(doc.find("## Adding an element type"), std::string::npos);
  EXPECT_NE(doc.find("```cpp\n" + sample + "```"), std::string::npos) << "docs/architecture.md must show:\n" << sample;
}

}  // namespace
}  // namespace phigs

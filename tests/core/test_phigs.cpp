// The PHIGS editing model and error semantics (after NIST PVT 02.x / 05.03 / 09.x and the
// error table of ISO 9592-1, docs/errors.md). Every error path asserts the ISO number and
// that nothing changed.
#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

#include <map>
#include <sstream>

using namespace phigs;

namespace {

StructureId S(int id) { return StructureId{id}; }
constexpr WorkstationId WS{1};

/// Everything a PHIGS function could change.
struct Snapshot {
  std::map<StructureId, std::vector<Element>> structures;
  std::optional<StructureId> open;
  int elementPointer = -1;
  EditMode editMode{};
  std::map<WorkstationId, std::vector<PostedStructure>> posted;
  std::map<WorkstationId, BundleTables> bundles;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Phigs& ph) {
  Snapshot s;
  for (StructureId id : ph.inquireStructureIdentifiers()) s.structures[id] = ph.store().find(id)->elements();
  s.open = ph.inquireOpenStructure();
  s.elementPointer = ph.inquireElementPointer().value;
  s.editMode = ph.inquireEditMode();
  for (WorkstationId ws : ph.inquireOpenWorkstations()) {
    s.posted[ws] = ph.inquirePostedStructures(ws).value;
    s.bundles[ws] = ph.workstation(ws)->bundleTables();
  }
  return s;
}

/// A session whose errors are recorded instead of logged.
struct Session {
  Phigs ph;
  std::vector<std::pair<ErrorCode, std::string>> errors;
  Session() {
    ph.setErrorHandler([this](ErrorCode c, std::string_view f) { errors.emplace_back(c, std::string(f)); });
    ph.registerWorkstationType(
        "test", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "test"); });
  }
  /// Asserts that `call` fails with `code`, reports it once for `function`, and changes nothing.
  template <class F>
  void expectIgnored(F call, ErrorCode code, const std::string& function) {
    SCOPED_TRACE(function);
    const Snapshot before = snapshot(ph);
    errors.clear();
    EXPECT_EQ(call(), code);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].first, code);
    EXPECT_EQ(errors[0].second, function);
    EXPECT_EQ(snapshot(ph), before) << "an ignored function changed state";
  }
  int ep() const { return ph.inquireElementPointer().value; }
  std::vector<int> labels(StructureId id) const {
    std::vector<int> out;
    for (const Element& e : ph.store().find(id)->elements()) {
      const auto* l = std::get_if<Label>(&e);
      out.push_back(l ? l->label : -1);
    }
    return out;
  }
  void labelStructure(StructureId id, std::vector<int> labels) {
    ph.openStructure(id);
    for (int l : labels) ph.label(l);
  }
};

}  // namespace

// ---------------------------------------------------------------- open / close (PVT 02.02.01)

TEST(OpenStructure, CreatesAMissingStructureWithTheElementPointerAtZero) {
  Session s;
  EXPECT_EQ(s.ph.inquireStructureStatus(S(5)), StructureStatus::NonExistent);
  EXPECT_EQ(s.ph.openStructure(S(5)), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(5)), StructureStatus::Empty);
  EXPECT_EQ(s.ph.inquireOpenStructure(), S(5));
  EXPECT_EQ(s.ep(), 0);
}

TEST(OpenStructure, ReopeningPutsTheElementPointerAtTheLastElement) {
  Session s;
  s.labelStructure(S(5), {1, 2, 3});
  s.ph.setElementPointer(1);
  s.ph.closeStructure();
  s.ph.openStructure(S(5));
  EXPECT_EQ(s.ep(), 3);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(5)), StructureStatus::NotEmpty);
}

TEST(OpenStructure, WhileAnotherIsOpenIsIgnoredWithError6) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.setElementPointer(1);
  s.expectIgnored([&] { return s.ph.openStructure(S(2)); }, ErrorCode::RequiresStructureClosed, "OPEN STRUCTURE");
  EXPECT_FALSE(s.ph.store().exists(S(2)));
}

TEST(CloseStructure, WithNoneOpenIsIgnoredWithError5) {
  Session s;
  s.expectIgnored([&] { return s.ph.closeStructure(); }, ErrorCode::RequiresStructureOpen, "CLOSE STRUCTURE");
  s.ph.openStructure(S(1));
  EXPECT_EQ(s.ph.closeStructure(), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireOpenStructure(), std::nullopt);
  EXPECT_EQ(s.ph.inquireElementPointer().error, ErrorCode::RequiresStructureOpen);
}

TEST(ElementCreation, WithNoStructureOpenIsIgnoredWithError5NamingTheFunction) {
  Session s;
  s.expectIgnored([&] { return s.ph.label(3); }, ErrorCode::RequiresStructureOpen, "LABEL");
  s.expectIgnored([&] { return s.ph.executeStructure(S(3)); }, ErrorCode::RequiresStructureOpen, "EXECUTE STRUCTURE");
  s.expectIgnored([&] { return s.ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace); },
                  ErrorCode::RequiresStructureOpen, "SET LOCAL TRANSFORMATION 3");
  s.expectIgnored([&] { return s.ph.polyline3({}); }, ErrorCode::RequiresStructureOpen, "POLYLINE 3");
  EXPECT_FALSE(s.ph.store().exists(S(3)));  // the EXECUTE did not create its target
}

TEST(ElementPointerFunctions, WithNoStructureOpenAreIgnoredWithError5) {
  Session s;
  s.expectIgnored([&] { return s.ph.setElementPointer(1); }, ErrorCode::RequiresStructureOpen, "SET ELEMENT POINTER");
  s.expectIgnored([&] { return s.ph.offsetElementPointer(1); }, ErrorCode::RequiresStructureOpen,
                  "OFFSET ELEMENT POINTER");
  s.expectIgnored([&] { return s.ph.setElementPointerAtLabel(1); }, ErrorCode::RequiresStructureOpen,
                  "SET ELEMENT POINTER AT LABEL");
  s.expectIgnored([&] { return s.ph.deleteElement(); }, ErrorCode::RequiresStructureOpen, "DELETE ELEMENT");
  s.expectIgnored([&] { return s.ph.deleteElementRange(1, 2); }, ErrorCode::RequiresStructureOpen,
                  "DELETE ELEMENT RANGE");
  s.expectIgnored([&] { return s.ph.deleteElementsBetweenLabels(1, 2); }, ErrorCode::RequiresStructureOpen,
                  "DELETE ELEMENTS BETWEEN LABELS");
  s.expectIgnored([&] { return s.ph.copyAllElementsFromStructure(S(1)); }, ErrorCode::RequiresStructureOpen,
                  "COPY ALL ELEMENTS FROM STRUCTURE");
  EXPECT_EQ(s.ph.inquireCurrentElementType().error, ErrorCode::RequiresStructureOpen);
  EXPECT_EQ(s.ph.inquireCurrentElementContent().error, ErrorCode::RequiresStructureOpen);
}

// ---------------------------------------------------------------- edit mode (PVT 02.02.03)

TEST(EditMode, DefaultsToInsertAndPersistsAcrossOpenAndClose) {
  Session s;
  EXPECT_EQ(s.ph.inquireEditMode(), EditMode::Insert);
  s.ph.setEditMode(EditMode::Replace);
  s.ph.openStructure(S(1));
  s.ph.closeStructure();
  EXPECT_EQ(s.ph.inquireEditMode(), EditMode::Replace);
}

TEST(EditMode, OutOfRangeValueIsIgnoredWithError2202) {
  Session s;
  s.expectIgnored([&] { return s.ph.setEditMode(static_cast<EditMode>(7)); }, ErrorCode::EnumerationOutOfRange,
                  "SET EDIT MODE");
  EXPECT_EQ(s.ph.inquireEditMode(), EditMode::Insert);
}

TEST(EditMode, InsertPutsTheNewElementAfterThePointerAndMovesOntoIt) {
  Session s;
  s.labelStructure(S(35), {11, 12, 13, 14, 15});
  s.ph.setElementPointer(2);
  s.ph.label(14);
  EXPECT_EQ(s.labels(S(35)), (std::vector<int>{11, 12, 14, 13, 14, 15}));
  EXPECT_EQ(s.ep(), 3);
  s.ph.setElementPointer(0);
  s.ph.label(10);
  EXPECT_EQ(s.labels(S(35)).front(), 10);
  EXPECT_EQ(s.ep(), 1);
}

TEST(EditMode, ReplaceOverwritesTheElementAtThePointer) {
  Session s;
  s.labelStructure(S(35), {11, 12, 13});
  s.ph.setEditMode(EditMode::Replace);
  s.ph.setElementPointer(2);
  s.ph.label(99);
  EXPECT_EQ(s.labels(S(35)), (std::vector<int>{11, 99, 13}));
  EXPECT_EQ(s.ep(), 2);
}

TEST(EditMode, ReplaceAtPointerZeroInsertsBeforeTheFirstElement) {
  Session s;
  s.labelStructure(S(35), {11, 12});
  s.ph.setEditMode(EditMode::Replace);
  s.ph.setElementPointer(0);
  s.ph.label(98);
  EXPECT_EQ(s.labels(S(35)), (std::vector<int>{98, 11, 12}));
  EXPECT_EQ(s.ep(), 1);
}

TEST(EditMode, ReplacingAnExecuteUpdatesReferences) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.setEditMode(EditMode::Replace);
  s.ph.executeStructure(S(3));
  EXPECT_FALSE(s.ph.store().isReferenced(S(2)));
  EXPECT_TRUE(s.ph.store().isReferenced(S(3)));
}

// ---------------------------------------------------------------- element pointer

TEST(ElementPointer, SetAndOffsetClampToTheStructure) {
  Session s;
  s.labelStructure(S(35), {11, 12, 13, 14, 15});
  s.ph.setElementPointer(10);
  EXPECT_EQ(s.ep(), 5);
  s.ph.setElementPointer(-3);
  EXPECT_EQ(s.ep(), 0);
  s.ph.offsetElementPointer(100);
  EXPECT_EQ(s.ep(), 5);
  s.ph.offsetElementPointer(-100);
  EXPECT_EQ(s.ep(), 0);
  s.ph.offsetElementPointer(2);
  EXPECT_EQ(s.ep(), 2);
  s.ph.offsetElementPointer(std::numeric_limits<int>::max());
  EXPECT_EQ(s.ep(), 5);
  s.ph.setElementPointer(5);
  s.ph.offsetElementPointer(std::numeric_limits<int>::min());
  EXPECT_EQ(s.ep(), 0);
}

TEST(ElementPointer, PvtSequenceOfSetLabelAndOffset) {
  Session s;
  s.labelStructure(S(35), {11, 12, 13, 14, 15});
  s.ph.setElementPointer(2);
  EXPECT_EQ(s.ep(), 2);
  s.ph.setElementPointerAtLabel(15);
  EXPECT_EQ(s.ep(), 5);
  s.ph.offsetElementPointer(-3);
  EXPECT_EQ(s.ep(), 2);
}

TEST(ElementPointerAtLabel, SearchesForwardFromTheElementAfterThePointer) {
  Session s;
  s.labelStructure(S(1), {7, 8, 7, 9});
  s.ph.setElementPointer(0);
  s.ph.setElementPointerAtLabel(7);
  EXPECT_EQ(s.ep(), 1);
  s.ph.setElementPointerAtLabel(7);  // the current element is not examined
  EXPECT_EQ(s.ep(), 3);
}

TEST(ElementPointerAtLabel, MissingLabelIsIgnoredWithError205) {
  Session s;
  s.labelStructure(S(1), {7, 8, 7, 9});
  s.ph.setElementPointer(3);
  s.expectIgnored([&] { return s.ph.setElementPointerAtLabel(7); }, ErrorCode::LabelNotFound,
                  "SET ELEMENT POINTER AT LABEL");  // no wrap-around
  s.expectIgnored([&] { return s.ph.setElementPointerAtLabel(42); }, ErrorCode::LabelNotFound,
                  "SET ELEMENT POINTER AT LABEL");
  EXPECT_EQ(s.ep(), 3);
}

// ---------------------------------------------------------------- deleting (PVT 02.02.04)

TEST(DeleteElement, DeletesAtThePointerAndMovesItBack) {
  Session s;
  s.labelStructure(S(100), {1, 2, 4, 3, 4, 6, 5, 6, 8, 7, 8, 10, 9, 10});
  s.ph.setElementPointer(0);
  EXPECT_EQ(s.ph.deleteElement(), ErrorCode::None);
  EXPECT_EQ(s.labels(S(100)).size(), 14u);
  EXPECT_EQ(s.ep(), 0);
  s.ph.setElementPointer(1);
  s.ph.deleteElement();
  EXPECT_EQ(s.labels(S(100)), (std::vector<int>{2, 4, 3, 4, 6, 5, 6, 8, 7, 8, 10, 9, 10}));
  EXPECT_EQ(s.ep(), 0);
  s.ph.setElementPointer(3);
  s.ph.deleteElement();
  EXPECT_EQ(s.labels(S(100)), (std::vector<int>{2, 4, 4, 6, 5, 6, 8, 7, 8, 10, 9, 10}));
  EXPECT_EQ(s.ep(), 2);
}

TEST(DeleteElementRange, PvtSequenceInReplaceMode) {
  Session s;
  s.labelStructure(S(100), {1, 2, 4, 3, 4, 6, 5, 6, 8, 7, 8, 10, 9, 10, 2, 1, 2, 4});
  s.ph.setEditMode(EditMode::Replace);
  s.ph.setElementPointer(9);
  s.ph.deleteElement();
  EXPECT_EQ(s.labels(S(100)), (std::vector<int>{1, 2, 4, 3, 4, 6, 5, 6, 7, 8, 10, 9, 10, 2, 1, 2, 4}));
  EXPECT_EQ(s.ep(), 8);
  s.ph.deleteElementRange(2, 6);
  EXPECT_EQ(s.labels(S(100)), (std::vector<int>{1, 5, 6, 7, 8, 10, 9, 10, 2, 1, 2, 4}));
  EXPECT_EQ(s.ep(), 1);
}

TEST(DeleteElementRange, AcceptsBoundsInEitherOrder) {
  Session s;
  s.labelStructure(S(1), {1, 2, 3, 4, 5, 6, 7});
  s.ph.deleteElementRange(6, 2);
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{1, 7}));
  EXPECT_EQ(s.ep(), 1);
}

TEST(DeleteElementRange, ClampsBoundsToTheStructure) {
  Session s;
  s.labelStructure(S(1), {1, 2, 3, 4, 5});
  s.ph.setElementPointer(3);
  s.ph.deleteElementRange(-5, 0);  // nothing deleted: pointer unchanged
  EXPECT_EQ(s.labels(S(1)).size(), 5u);
  EXPECT_EQ(s.ep(), 3);
  s.ph.deleteElementRange(0, 2);
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(s.ep(), 0);
  s.ph.deleteElementRange(8, 12);  // both clamp to N: the last element goes
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{3, 4}));
  EXPECT_EQ(s.ep(), 2);
}

TEST(DeleteElementRange, OnAnEmptyStructureDoesNothing) {
  Session s;
  s.ph.openStructure(S(1));
  EXPECT_EQ(s.ph.deleteElementRange(1, 3), ErrorCode::None);
  EXPECT_EQ(s.ep(), 0);
}

TEST(DeleteElementsBetweenLabels, DeletesStrictlyBetweenAndLeavesThePointerOnTheFirstLabel) {
  Session s;
  s.labelStructure(S(1), {1, 5, 6, 7, 8, 10, 9, 10, 2, 1, 2, 4});
  s.ph.setElementPointer(0);
  s.ph.deleteElementsBetweenLabels(5, 10);
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{1, 5, 10, 9, 10, 2, 1, 2, 4}));
  EXPECT_EQ(s.ep(), 2);
}

TEST(DeleteElementsBetweenLabels, MissingSecondLabelIsIgnoredWithError206) {
  Session s;
  s.labelStructure(S(1), {1, 5, 10, 9, 10, 2, 1, 2, 4});
  s.ph.setElementPointer(0);
  s.expectIgnored([&] { return s.ph.deleteElementsBetweenLabels(2, 10); }, ErrorCode::LabelsNotFound,
                  "DELETE ELEMENTS BETWEEN LABELS");
  s.expectIgnored([&] { return s.ph.deleteElementsBetweenLabels(42, 10); }, ErrorCode::LabelsNotFound,
                  "DELETE ELEMENTS BETWEEN LABELS");
}

TEST(DeleteElementsBetweenLabels, AdjacentLabelsDeleteNothingButMoveThePointer) {
  Session s;
  s.labelStructure(S(1), {1, 2, 3});
  s.ph.setElementPointer(0);
  s.ph.deleteElementsBetweenLabels(1, 2);
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.ep(), 1);
}

TEST(DeleteElementsBetweenLabels, TheSameLabelTwiceFindsTheNextOccurrence) {
  Session s;
  s.labelStructure(S(1), {7, 1, 2, 7, 3});
  s.ph.setElementPointer(0);
  s.ph.deleteElementsBetweenLabels(7, 7);
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{7, 7, 3}));
}

TEST(EmptyStructure, RemovesElementsButKeepsReferencesAndExistence) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.labelStructure(S(2), {1, 2});
  s.ph.emptyStructure(S(2));
  EXPECT_EQ(s.ep(), 0);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(2)), StructureStatus::Empty);
  EXPECT_TRUE(s.ph.store().isReferenced(S(2)));
  s.ph.closeStructure();
  s.ph.emptyStructure(S(777));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(777)), StructureStatus::Empty);
}

// ---------------------------------------------------------------- implicit creation

TEST(ImplicitCreation, ExecutePostAndChangeIdentifierCreateStructures) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(50));
  s.ph.closeStructure();
  EXPECT_EQ(s.ph.inquireStructureStatus(S(50)), StructureStatus::Empty);
  s.ph.openWorkstation(WS, "test");
  s.ph.postStructure(WS, S(51), 0.5);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(51)), StructureStatus::Empty);
  s.ph.changeStructureIdentifier(S(60), S(61));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(61)), StructureStatus::Empty);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(60)), StructureStatus::NonExistent);
}

// ---------------------------------------------------------------- delete structure (PVT 02.01.02)

TEST(DeleteStructure, RemovesItAndEveryExecuteThatReferencesIt) {
  Session s;
  s.ph.openStructure(S(100));
  s.ph.executeStructure(S(105));
  s.ph.executeStructure(S(110));
  s.ph.closeStructure();
  s.ph.deleteStructure(S(105));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(105)), StructureStatus::NonExistent);
  EXPECT_EQ(s.ph.store().find(S(100))->elements(), std::vector<Element>{ExecuteStructure{S(110)}});
  const Snapshot before = snapshot(s.ph);
  EXPECT_EQ(s.ph.deleteStructure(S(25)), ErrorCode::None);  // nonexistent: no effect, no error
  EXPECT_EQ(snapshot(s.ph), before);
}

TEST(DeleteStructure, AdjustsThePointerOfTheOpenParent) {
  for (int pointer : {1, 2}) {
    Session s;
    s.ph.openStructure(S(100));
    s.ph.executeStructure(S(105));
    s.ph.executeStructure(S(110));
    s.ph.setElementPointer(pointer);
    s.ph.deleteStructure(S(105));
    EXPECT_EQ(s.ep(), pointer - 1) << "EP was " << pointer;
    if (pointer == 2) {
      EXPECT_EQ(s.ph.inquireCurrentElementContent().value, Element{ExecuteStructure{S(110)}});
    }
  }
}

TEST(DeleteStructure, OfTheOpenStructureLeavesItOpenEmptyUnreferencedAndUnposted) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.postStructure(WS, S(2), 0.5);
  s.labelStructure(S(2), {1, 2});
  s.ph.deleteStructure(S(2));
  EXPECT_EQ(s.ph.inquireOpenStructure(), S(2));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(2)), StructureStatus::Empty);
  EXPECT_EQ(s.ep(), 0);
  EXPECT_FALSE(s.ph.store().isReferenced(S(2)));
  EXPECT_TRUE(s.ph.inquirePostedStructures(WS).value.empty());
}

TEST(DeleteStructureNetwork, KeepSparesStructuresReferencedFromOutside) {
  Session s;
  s.ph.openStructure(S(1));  // A = [EXEC B, EXEC C]
  s.ph.executeStructure(S(2));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));  // B = [EXEC D]
  s.ph.executeStructure(S(4));
  s.ph.closeStructure();
  s.ph.openStructure(S(5));  // E = [EXEC C]
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.deleteStructureNetwork(S(1), ReferenceFlag::Keep);
  EXPECT_EQ(s.ph.inquireStructureIdentifiers(), (std::vector<StructureId>{S(3), S(5)}));
  EXPECT_EQ(s.ph.store().find(S(5))->elements(), std::vector<Element>{ExecuteStructure{S(3)}});
}

TEST(DeleteStructureNetwork, DeleteRemovesEveryDescendantAndItsReferences) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));
  s.ph.executeStructure(S(4));
  s.ph.closeStructure();
  s.ph.openStructure(S(5));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.deleteStructureNetwork(S(1), ReferenceFlag::Delete);
  EXPECT_EQ(s.ph.inquireStructureIdentifiers(), std::vector<StructureId>{S(5)});
  EXPECT_TRUE(s.ph.store().find(S(5))->empty());
}

TEST(DeleteStructureNetwork, KeptStructuresKeepTheirSubNetworks) {
  Session s;
  s.ph.openStructure(S(1));  // 1 → 2 → 3, and 9 → 2 from outside
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.openStructure(S(9));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.deleteStructureNetwork(S(1), ReferenceFlag::Keep);
  EXPECT_EQ(s.ph.inquireStructureIdentifiers(), (std::vector<StructureId>{S(2), S(3), S(9)}));
}

TEST(DeleteStructureNetwork, BadFlagIsIgnoredWithError2202) {
  Session s;
  s.labelStructure(S(1), {1});
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.deleteStructureNetwork(S(1), static_cast<ReferenceFlag>(4)); },
                  ErrorCode::EnumerationOutOfRange, "DELETE STRUCTURE NETWORK");
}

TEST(DeleteAllStructures, EmptiesTheStoreAndPostingsButKeepsTheOpenStructureOpen) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.ph.postStructure(WS, S(3), 0.2);
  s.labelStructure(S(1), {1, 2});
  s.ph.deleteAllStructures();
  EXPECT_EQ(s.ph.inquireStructureIdentifiers(), std::vector<StructureId>{S(1)});
  EXPECT_EQ(s.ph.inquireOpenStructure(), S(1));
  EXPECT_EQ(s.ep(), 0);
  EXPECT_TRUE(s.ph.inquirePostedStructures(WS).value.empty());
}

// ---------------------------------------------------------------- copy

TEST(CopyAllElements, InsertsAfterThePointerRegardlessOfEditMode) {
  Session s;
  s.labelStructure(S(2), {7, 8});
  s.ph.closeStructure();
  s.labelStructure(S(1), {1, 2, 3});
  s.ph.setEditMode(EditMode::Replace);
  s.ph.setElementPointer(1);
  s.ph.copyAllElementsFromStructure(S(2));
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{1, 7, 8, 2, 3}));
  EXPECT_EQ(s.ep(), 3);
}

TEST(CopyAllElements, IntoItselfCopiesASnapshot) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.copyAllElementsFromStructure(S(1));
  EXPECT_EQ(s.labels(S(1)), (std::vector<int>{1, 2, 1, 2}));
  EXPECT_EQ(s.ep(), 4);
}

TEST(CopyAllElements, FromAMissingOrEmptyStructureDoesNothing) {
  Session s;
  s.labelStructure(S(1), {1});
  const Snapshot before = snapshot(s.ph);
  EXPECT_EQ(s.ph.copyAllElementsFromStructure(S(42)), ErrorCode::None);
  EXPECT_EQ(snapshot(s.ph), before);
}

TEST(CopyAllElements, CopiedExecutesAddReferences) {
  Session s;
  s.ph.openStructure(S(2));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.openStructure(S(1));
  s.ph.copyAllElementsFromStructure(S(2));
  EXPECT_EQ(s.ph.store().parents(S(3)), (std::vector<StructureId>{S(1), S(2)}));
}

// ---------------------------------------------------------------- cycles (implementation-defined -100)

TEST(Cycles, ExecuteThatWouldCloseACycleIsIgnored) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.openStructure(S(3));
  s.expectIgnored([&] { return s.ph.executeStructure(S(1)); }, ErrorCode::NetworkWouldBeCyclic, "EXECUTE STRUCTURE");
  s.expectIgnored([&] { return s.ph.executeStructure(S(3)); }, ErrorCode::NetworkWouldBeCyclic, "EXECUTE STRUCTURE");
  EXPECT_EQ(s.ph.executeStructure(S(4)), ErrorCode::None);
}

TEST(Cycles, CopyThatWouldCloseACycleIsIgnored) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));
  s.expectIgnored([&] { return s.ph.copyAllElementsFromStructure(S(1)); }, ErrorCode::NetworkWouldBeCyclic,
                  "COPY ALL ELEMENTS FROM STRUCTURE");
}

TEST(Cycles, ChangeReferencesThatWouldCloseACycleIsIgnored) {
  Session s;
  s.ph.openStructure(S(1));  // 1 → 2, 3 → 1
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.openStructure(S(3));
  s.ph.executeStructure(S(1));
  s.ph.closeStructure();
  // Redirecting 1's reference to 2 onto 3 would make 1 → 3 → 1.
  s.expectIgnored([&] { return s.ph.changeStructureReferences(S(2), S(3)); }, ErrorCode::NetworkWouldBeCyclic,
                  "CHANGE STRUCTURE REFERENCES");
}

TEST(Cycles, ChangeIdentifierThatWouldCloseACycleIsIgnored) {
  Session s;
  s.ph.openStructure(S(1));  // 1 → 2; giving 2's contents (→ 3) to 3 would make 3 execute itself
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.changeStructureIdentifier(S(2), S(3)); }, ErrorCode::NetworkWouldBeCyclic,
                  "CHANGE STRUCTURE IDENTIFIER");
  s.expectIgnored([&] { return s.ph.changeStructureIdentifierAndReferences(S(2), S(3)); },
                  ErrorCode::NetworkWouldBeCyclic, "CHANGE STRUCTURE IDENTIFIER AND REFERENCES");
}

// ---------------------------------------------------------------- change identifier / references

TEST(ChangeStructureIdentifier, MovesTheContentsOfAnUnreferencedStructure) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.closeStructure();
  s.ph.changeStructureIdentifier(S(1), S(2));
  EXPECT_EQ(s.labels(S(2)), (std::vector<int>{1, 2}));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(1)), StructureStatus::NonExistent);
}

TEST(ChangeStructureIdentifier, LeavesAReferencedOriginalEmptyAndReferencesUnredirected) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.closeStructure();
  s.ph.openStructure(S(9));
  s.ph.executeStructure(S(1));
  s.ph.closeStructure();
  s.ph.changeStructureIdentifier(S(1), S(2));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(1)), StructureStatus::Empty);
  EXPECT_EQ(s.ph.store().find(S(9))->elements(), std::vector<Element>{ExecuteStructure{S(1)}});
  EXPECT_EQ(s.labels(S(2)), (std::vector<int>{1, 2}));
}

TEST(ChangeStructureIdentifier, MissingOriginalEmptiesAPostedResultThatStaysPosted) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.labelStructure(S(2), {5});
  s.ph.closeStructure();
  s.ph.postStructure(WS, S(2), 0.4);
  s.ph.changeStructureIdentifier(S(1), S(2));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(2)), StructureStatus::Empty);
  EXPECT_EQ(s.ph.inquirePostedStructures(WS).value.size(), 1u);
}

TEST(ChangeStructureIdentifier, OfTheOpenStructureLeavesItOpenAndEmpty) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.changeStructureIdentifier(S(1), S(2));
  EXPECT_EQ(s.ph.inquireOpenStructure(), S(1));
  EXPECT_EQ(s.ep(), 0);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(1)), StructureStatus::Empty);
}

TEST(ChangeStructureIdentifier, IntoTheOpenStructurePutsThePointerAtItsEnd) {
  Session s;
  s.labelStructure(S(1), {1, 2, 3});
  s.ph.closeStructure();
  s.labelStructure(S(2), {9});
  s.ph.setElementPointer(0);
  s.ph.changeStructureIdentifier(S(1), S(2));
  EXPECT_EQ(s.labels(S(2)), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.ep(), 3);
}

TEST(ChangeStructureReferences, RedirectsExecutesAndLeavesBothContents) {
  Session s;
  s.labelStructure(S(1), {1});
  s.ph.closeStructure();
  s.ph.openStructure(S(10));
  s.ph.executeStructure(S(1));
  s.ph.closeStructure();
  s.ph.openStructure(S(11));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.changeStructureReferences(S(1), S(2));
  EXPECT_EQ(s.ph.store().find(S(10))->elements(), std::vector<Element>{ExecuteStructure{S(2)}});
  EXPECT_EQ(s.ph.store().find(S(11))->elements(), std::vector<Element>{ExecuteStructure{S(2)}});
  EXPECT_EQ(s.labels(S(1)), std::vector<int>{1});
}

TEST(ChangeStructureReferences, UnreferencedOriginalChangesNothingInTheStore) {
  Session s;
  s.labelStructure(S(1), {1});
  s.ph.closeStructure();
  const Snapshot before = snapshot(s.ph);
  s.ph.changeStructureReferences(S(1), S(2));
  EXPECT_EQ(snapshot(s.ph), before);
}

TEST(ChangeStructureReferences, MovesPostingsWithTheOriginalsPriorityUnlessResultIsPosted) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.ph.postStructure(WS, S(1), 0.3);
  s.ph.changeStructureReferences(S(1), S(2));
  ASSERT_EQ(s.ph.inquirePostedStructures(WS).value.size(), 1u);
  EXPECT_EQ(s.ph.inquirePostedStructures(WS).value[0].structure, S(2));
  EXPECT_EQ(s.ph.inquirePostedStructures(WS).value[0].priority, 0.3);
  s.ph.postStructure(WS, S(3), 0.1);
  s.ph.postStructure(WS, S(4), 0.7);
  s.ph.changeStructureReferences(S(3), S(4));
  const auto posted = s.ph.inquirePostedStructures(WS).value;
  ASSERT_EQ(posted.size(), 2u);
  EXPECT_EQ(posted[1].structure, S(4));
  EXPECT_EQ(posted[1].priority, 0.7);
}

TEST(ChangeStructureIdentifierAndReferences, RedirectsAndMovesContentsThenRemovesTheOriginal) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.closeStructure();
  s.ph.openStructure(S(10));
  s.ph.executeStructure(S(1));
  s.ph.closeStructure();
  s.ph.changeStructureIdentifierAndReferences(S(1), S(2));
  EXPECT_EQ(s.ph.store().find(S(10))->elements(), std::vector<Element>{ExecuteStructure{S(2)}});
  EXPECT_EQ(s.labels(S(2)), (std::vector<int>{1, 2}));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(1)), StructureStatus::NonExistent);
}

TEST(ChangeStructureIdentifierAndReferences, OfTheOpenStructureLeavesItOpenAndEmpty) {
  Session s;
  s.labelStructure(S(1), {1, 2});
  s.ph.changeStructureIdentifierAndReferences(S(1), S(2));
  EXPECT_EQ(s.ph.inquireOpenStructure(), S(1));
  EXPECT_EQ(s.ph.inquireStructureStatus(S(1)), StructureStatus::Empty);
  EXPECT_EQ(s.ep(), 0);
}

TEST(ChangeStructureIdentifier, SameIdentifierChangesNothing) {
  Session s;
  s.labelStructure(S(1), {1});
  s.ph.closeStructure();
  const Snapshot before = snapshot(s.ph);
  s.ph.changeStructureIdentifier(S(1), S(1));
  s.ph.changeStructureReferences(S(1), S(1));
  s.ph.changeStructureIdentifierAndReferences(S(1), S(1));
  EXPECT_EQ(snapshot(s.ph), before);
}

// ---------------------------------------------------------------- inquiries

TEST(Inquiry, ElementTypeAndContentByStructureAndNumber) {
  Session s;
  s.ph.openStructure(S(1));
  s.ph.label(46);
  EXPECT_EQ(s.ph.inquireCurrentElementType().value, elementType<Label>);
  EXPECT_EQ(s.ph.inquireCurrentElementContent().value, Element{Label{46}});
  EXPECT_EQ(s.ph.inquireElementType(S(1), 2).error, ErrorCode::ElementDoesNotExist);
  EXPECT_EQ(s.ph.inquireElementType(S(1), -1).error, ErrorCode::ElementDoesNotExist);
  EXPECT_EQ(s.ph.inquireElementType(S(1), 0).value, ElementType::Nil);
  EXPECT_EQ(s.ph.inquireElementContent(S(1), 0).value, std::nullopt);
  EXPECT_EQ(s.ph.inquireElementType(S(99), 1).error, ErrorCode::StructureDoesNotExist);
  s.ph.setElementPointer(0);
  EXPECT_EQ(s.ph.inquireCurrentElementType().value, ElementType::Nil);
}

TEST(Inquiry, TransformationElementsReturnMatrixAndComposeTypeExactly) {
  Session s;
  const Matrix4 m = translate3({1, 2, 3}) * rotateX(0.25);
  s.ph.openStructure(S(1));
  s.ph.setLocalTransformation3(m, ComposeType::Preconcatenate);
  const Matrix3 m2 = translate({4, 5});
  s.ph.setLocalTransformation(m2, ComposeType::Postconcatenate);
  const auto first = std::get<SetLocalTransformation3>(*s.ph.inquireElementContent(S(1), 1).value);
  EXPECT_EQ(first.matrix, m);
  EXPECT_EQ(first.compose, ComposeType::Preconcatenate);
  const auto second = std::get<SetLocalTransformation>(*s.ph.inquireElementContent(S(1), 2).value);
  EXPECT_EQ(second.matrix, m2);
  EXPECT_EQ(second.compose, ComposeType::Postconcatenate);
}

TEST(Inquiry, InquiriesNeverCallTheErrorHandler) {
  Session s;
  s.errors.clear();
  (void)s.ph.inquireElementPointer();
  (void)s.ph.inquireElementType(S(9), 1);
  (void)s.ph.inquirePathsToAncestors(S(9), PathOrder::TopFirst, 0);
  (void)s.ph.inquirePostedStructures(WS);
  EXPECT_TRUE(s.errors.empty());
}

TEST(Inquiry, PathsToAncestorsAndDescendantsFollowPvtNetwork) {
  Session s;
  s.ph.openStructure(S(1));  // 1 = [EXEC 2, LABEL, EXEC 3]
  s.ph.executeStructure(S(2));
  s.ph.label(0);
  s.ph.executeStructure(S(3));
  s.ph.closeStructure();
  s.ph.openStructure(S(2));  // 2 = [LABEL, EXEC 4]
  s.ph.label(0);
  s.ph.executeStructure(S(4));
  s.ph.closeStructure();
  s.ph.openStructure(S(3));  // 3 = [EXEC 4]
  s.ph.executeStructure(S(4));
  s.ph.closeStructure();
  const std::vector<Path> full{{{S(1), 1}, {S(2), 2}, {S(4), 0}}, {{S(1), 3}, {S(3), 1}, {S(4), 0}}};
  EXPECT_EQ(s.ph.inquirePathsToDescendants(S(1), PathOrder::TopFirst, 0).value, full);
  EXPECT_EQ(s.ph.inquirePathsToAncestors(S(4), PathOrder::TopFirst, 0).value, full);
  EXPECT_EQ(s.ph.inquirePathsToAncestors(S(4), PathOrder::BottomFirst, 1).value, (std::vector<Path>{{{S(4), 0}}}));
  EXPECT_EQ(s.ph.inquirePathsToAncestors(S(4), PathOrder::BottomFirst, 2).value,
            (std::vector<Path>{{{S(2), 2}, {S(4), 0}}, {{S(3), 1}, {S(4), 0}}}));
  EXPECT_EQ(s.ph.inquirePathsToDescendants(S(1), PathOrder::TopFirst, 1).value,
            (std::vector<Path>{{{S(1), 1}}, {{S(1), 3}}}));
  EXPECT_EQ(s.ph.inquirePathsToAncestors(S(1), PathOrder::TopFirst, 0).value, (std::vector<Path>{{{S(1), 0}}}));
  EXPECT_EQ(s.ph.inquirePathsToDescendants(S(4), PathOrder::TopFirst, 0).value, (std::vector<Path>{{{S(4), 0}}}));
  EXPECT_EQ(s.ph.inquirePathsToAncestors(S(4), PathOrder::TopFirst, -1).error, ErrorCode::PathDepthInvalid);
  EXPECT_EQ(s.ph.inquirePathsToDescendants(S(99), PathOrder::TopFirst, 0).error, ErrorCode::StructureDoesNotExist);
}

TEST(Inquiry, ElementSearchFollowsPvtChecks) {
  Session s;
  s.ph.openStructure(S(1));  // [LABEL, POLYLINE, LABEL, EXEC]
  s.ph.label(1);
  s.ph.polyline({{0, 0}, {1, 1}});
  s.ph.label(2);
  s.ph.executeStructure(S(2));
  const int ep = s.ep();
  using T = ElementType;
  auto search = [&](int start, SearchDirection d, std::vector<T> in, std::vector<T> ex = {}) {
    return s.ph.elementSearch(S(1), start, d, in, ex).value;
  };
  EXPECT_EQ(search(0, SearchDirection::Forward, {T::All}), 0);
  EXPECT_EQ(search(0, SearchDirection::Forward, {elementType<Label>}), 1);
  EXPECT_EQ(search(1, SearchDirection::Forward, {elementType<Label>}), 1);
  EXPECT_EQ(search(2, SearchDirection::Forward, {elementType<Label>}), 3);
  EXPECT_EQ(search(99, SearchDirection::Backward, {elementType<Label>}), 3);
  EXPECT_EQ(search(0, SearchDirection::Forward, {T::All}, {T::All}), std::nullopt);
  EXPECT_EQ(search(3, SearchDirection::Backward, {T::Nil}), 0);
  EXPECT_EQ(search(0, SearchDirection::Forward, {}), std::nullopt);
  EXPECT_EQ(search(0, SearchDirection::Forward, {T::All}, {T::Nil, elementType<Label>}), 2);
  EXPECT_EQ(s.ep(), ep);
  EXPECT_EQ(s.ph.elementSearch(S(9), 0, SearchDirection::Forward, {T::All}, {}).error,
            ErrorCode::StructureDoesNotExist);
}

// ---------------------------------------------------------------- element validation at creation

TEST(ElementCreation, InvalidArgumentsAreIgnoredWithTheirIsoNumbers) {
  Session s;
  s.ph.openStructure(S(1));
  s.expectIgnored([&] { return s.ph.setPolylineColourIndex(-1); }, ErrorCode::ColourIndexInvalid,
                  "SET POLYLINE COLOUR INDEX");
  s.expectIgnored([&] { return s.ph.setViewIndex(-2); }, ErrorCode::ViewIndexInvalid, "SET VIEW INDEX");
  s.expectIgnored([&] { return s.ph.setPolylineIndex(0); }, ErrorCode::BundleIndexInvalid, "SET POLYLINE INDEX");
  s.expectIgnored([&] { return s.ph.setPolymarkerIndex(-3); }, ErrorCode::BundleIndexInvalid, "SET POLYMARKER INDEX");
  s.expectIgnored([&] { return s.ph.setTextIndex(0); }, ErrorCode::BundleIndexInvalid, "SET TEXT INDEX");
  s.expectIgnored([&] { return s.ph.setInteriorIndex(0); }, ErrorCode::BundleIndexInvalid, "SET INTERIOR INDEX");
  s.expectIgnored([&] { return s.ph.setEdgeIndex(0); }, ErrorCode::BundleIndexInvalid, "SET EDGE INDEX");
  s.expectIgnored([&] { return s.ph.setIndividualAsf(static_cast<Aspect>(-1), AspectSourceFlag::Bundled); },
                  ErrorCode::EnumerationOutOfRange, "SET INDIVIDUAL ASF");
  s.expectIgnored([&] { return s.ph.setLocalTransformation3(Matrix4(1.0), static_cast<ComposeType>(9)); },
                  ErrorCode::EnumerationOutOfRange, "SET LOCAL TRANSFORMATION 3");
  s.expectIgnored([&] { return s.ph.polyline3({{0, 0, std::nan("")}}); }, ErrorCode::ValueNotFinite, "POLYLINE 3");
}

TEST(ElementCreation, CellArraysWithBadDimensionsOrIndicesAreIgnored) {
  Session s;
  s.ph.openStructure(S(1));
  s.expectIgnored(
      [&] {
        return s.ph.cellArray3({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 2, {}});
      },
      ErrorCode::ColourArrayDimensionsInvalid, "CELL ARRAY 3");
  s.expectIgnored(
      [&] {
        return s.ph.cellArray({0, 0}, {1, 1}, {2, 2, {1, 2, 3}});
      },
      ErrorCode::ColourArrayDimensionsInvalid, "CELL ARRAY");
  s.expectIgnored(
      [&] {
        return s.ph.cellArray({0, 0}, {1, 1}, {2, 1, {4, -3}});
      },
      ErrorCode::ColourIndexInvalid, "CELL ARRAY");
  EXPECT_EQ(s.ph.cellArray({0, 0}, {1, 1}, {2, 1, {4, 3}}), ErrorCode::None);
  EXPECT_EQ(std::get<CellArray>(s.ph.store().find(S(1))->elements().back()).colours.colours, (std::vector<int>{4, 3}));
}

TEST(ElementCreation, GdpsAreStoredWhateverTheirIdentifierAndIgnoredOnlyForValuesNotFinite) {
  Session s;
  s.ph.openStructure(S(1));
  s.expectIgnored(
      [&] {
        return s.ph.generalizedDrawingPrimitive3({{0, 0, 0}}, -2, {std::nan("")});
      },
      ErrorCode::ValueNotFinite, "GENERALIZED DRAWING PRIMITIVE 3");
  s.expectIgnored(
      [&] {
        return s.ph.generalizedDrawingPrimitive({{0, INFINITY}}, -2, {1});
      },
      ErrorCode::ValueNotFinite, "GENERALIZED DRAWING PRIMITIVE");
  // PVT 04.01.08: an identifier no workstation has, and a registered one with a wrong form, are stored.
  EXPECT_EQ(s.ph.generalizedDrawingPrimitive3({{1, 2, 3}}, 12345, {7}), ErrorCode::None);
  EXPECT_EQ(s.ph.generalizedDrawingPrimitive({}, -2, {}), ErrorCode::None);
  EXPECT_EQ(s.ph.generalizedStructureElement(99, "record"), ErrorCode::None);
  const auto& elements = s.ph.store().find(S(1))->elements();
  ASSERT_EQ(elements.size(), 3u);
  EXPECT_EQ(elements[0], Element(GeneralizedDrawingPrimitive3{12345, {7}, {{1, 2, 3}}}));
  EXPECT_EQ(elements[1], Element(GeneralizedDrawingPrimitive{-2, {}, {}}));
  EXPECT_EQ(elements[2], Element(GeneralizedStructureElement{99, "record"}));
}

TEST(ElementCreation, InvalidTextAttributesAreIgnoredWithTheirIsoNumbers) {
  Session s;
  s.ph.openStructure(S(1));
  s.expectIgnored([&] { return s.ph.setTextPrecision(static_cast<TextPrecision>(3)); },
                  ErrorCode::EnumerationOutOfRange, "SET TEXT PRECISION");
  s.expectIgnored(
      [&] {
        return s.ph.setTextAlignment({static_cast<HorizontalAlignment>(4), VerticalAlignment::Top});
      },
      ErrorCode::EnumerationOutOfRange, "SET TEXT ALIGNMENT");
  s.expectIgnored(
      [&] {
        return s.ph.setTextAlignment({HorizontalAlignment::Left, static_cast<VerticalAlignment>(-1)});
      },
      ErrorCode::EnumerationOutOfRange, "SET TEXT ALIGNMENT");
  s.expectIgnored([&] { return s.ph.setCharacterExpansionFactor(INFINITY); }, ErrorCode::ValueNotFinite,
                  "SET CHARACTER EXPANSION FACTOR");
  s.expectIgnored([&] { return s.ph.setCharacterSpacing(std::nan("")); }, ErrorCode::ValueNotFinite,
                  "SET CHARACTER SPACING");
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.setTextFont(2); }, ErrorCode::RequiresStructureOpen, "SET TEXT FONT");
  s.ph.openStructure(S(1));
  EXPECT_EQ(s.ph.setTextFont(2), ErrorCode::None);
  EXPECT_EQ(s.ph.setTextPrecision(TextPrecision::Stroke), ErrorCode::None);
  EXPECT_EQ(s.ph.setCharacterExpansionFactor(0.5), ErrorCode::None);
  EXPECT_EQ(s.ph.setCharacterSpacing(0.2), ErrorCode::None);
  EXPECT_EQ(s.ph.setTextAlignment({HorizontalAlignment::Centre, VerticalAlignment::Half}), ErrorCode::None);
  EXPECT_EQ(s.ph.store().find(S(1))->elements().size(), 5u);
}

TEST(ElementCreation, InvalidAnnotationTextAndItsAttributesAreIgnoredWithTheirIsoNumbers) {
  Session s;
  s.ph.openStructure(S(1));
  s.expectIgnored(
      [&] {
        return s.ph.annotationTextRelative3({0, 0, 0}, {std::nan(""), 0, 0}, "a");
      },
      ErrorCode::ValueNotFinite, "ANNOTATION TEXT RELATIVE 3");
  s.expectIgnored(
      [&] {
        return s.ph.annotationTextRelative({INFINITY, 0}, {0, 0}, "a");
      },
      ErrorCode::ValueNotFinite, "ANNOTATION TEXT RELATIVE");
  s.expectIgnored([&] { return s.ph.setAnnotationTextPath(static_cast<TextPath>(-1)); },
                  ErrorCode::EnumerationOutOfRange, "SET ANNOTATION TEXT PATH");
  s.expectIgnored(
      [&] {
        return s.ph.setAnnotationTextAlignment({static_cast<HorizontalAlignment>(9), VerticalAlignment::Top});
      },
      ErrorCode::EnumerationOutOfRange, "SET ANNOTATION TEXT ALIGNMENT");
  s.expectIgnored([&] { return s.ph.setAnnotationTextCharacterHeight(INFINITY); }, ErrorCode::ValueNotFinite,
                  "SET ANNOTATION TEXT CHARACTER HEIGHT");
  s.expectIgnored(
      [&] {
        return s.ph.setAnnotationTextCharacterUpVector({0, std::nan("")});
      },
      ErrorCode::ValueNotFinite, "SET ANNOTATION TEXT CHARACTER UP VECTOR");
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.setAnnotationStyle(2); }, ErrorCode::RequiresStructureOpen, "SET ANNOTATION STYLE");
}

TEST(ErrorHandling, ModeOffStillIgnoresTheFunctionButCallsNoHandler) {
  Session s;
  s.ph.setErrorHandlingMode(ErrorHandlingMode::Off);
  EXPECT_EQ(s.ph.closeStructure(), ErrorCode::RequiresStructureOpen);
  EXPECT_TRUE(s.errors.empty());
  s.ph.setErrorHandlingMode(ErrorHandlingMode::On);
  s.ph.closeStructure();
  EXPECT_EQ(s.errors.size(), 1u);
}

TEST(ErrorLogging, TheDefaultHandlerWritesOneLinePerErrorToTheErrorFileOfOpenPhigs) {
  std::ostringstream errorFile;
  Phigs ph(errorFile);
  EXPECT_EQ(ph.closeStructure(), ErrorCode::RequiresStructureOpen);
  ph.setErrorHandlingMode(ErrorHandlingMode::Off);
  EXPECT_EQ(ph.setElementPointer(1), ErrorCode::RequiresStructureOpen);  // detected, not logged
  ph.setErrorHandlingMode(ErrorHandlingMode::On);
  EXPECT_EQ(ph.postStructure(WS, S(1), 0.5), ErrorCode::RequiresWorkstationOpen);
  EXPECT_EQ(errorFile.str(),
            "PHIGS error 5 in CLOSE STRUCTURE: " + std::string(errorText(ErrorCode::RequiresStructureOpen)) + "\n" +
                "PHIGS error 3 in POST STRUCTURE: " + std::string(errorText(ErrorCode::RequiresWorkstationOpen)) +
                "\n");
}

TEST(ErrorLogging, AProgramsOwnHandlerMayCallErrorLoggingAndTheDefaultCanBeRestored) {
  std::ostringstream errorFile;
  Phigs ph(errorFile);
  std::vector<std::string> seen;
  ph.setErrorHandler([&](ErrorCode code, std::string_view function) {
    seen.emplace_back(function);
    if (code == ErrorCode::RequiresStructureOpen) ph.errorLogging(code, function);
  });
  ph.deleteElement();  // 5: logged by the handler
  ph.openStructure(S(1));
  ph.openStructure(S(2));  // 6: seen, not logged
  EXPECT_EQ(seen, (std::vector<std::string>{"DELETE ELEMENT", "OPEN STRUCTURE"}));
  EXPECT_EQ(errorFile.str(), errorLogLine(5, "DELETE ELEMENT", errorText(ErrorCode::RequiresStructureOpen)));
  ph.setErrorHandler(ph.errorLoggingHandler());
  ph.openStructure(S(3));
  EXPECT_EQ(errorFile.str(), errorLogLine(5, "DELETE ELEMENT", errorText(ErrorCode::RequiresStructureOpen)) +
                                 errorLogLine(6, "OPEN STRUCTURE", errorText(ErrorCode::RequiresStructureClosed)));
  EXPECT_EQ(seen.size(), 2u);
}

TEST(ErrorText, EveryIsoNumberHasItsText) {
  EXPECT_EQ(errorText(ErrorCode::LabelNotFound),
            "Ignoring function, the label does not exist in the open structure between the element pointer and the end "
            "of the structure");
  EXPECT_EQ(describe(ErrorCode::RequiresStructureOpen),
            "5: Ignoring function, function requires state (PHOP, *, STOP, *)");
  EXPECT_TRUE(isWarning(ErrorCode::ArchiveMissingCreatedEmpty));
  EXPECT_FALSE(isWarning(ErrorCode::LabelNotFound));
}

// ---------------------------------------------------------------- workstations and posting (PVT 05.03)

TEST(Posting, OrdersByPriorityWithLaterPostingsWinningTies) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.ph.postStructure(WS, S(10), 0.5);
  s.ph.postStructure(WS, S(20), 0.5);
  s.ph.postStructure(WS, S(30), 0.1);
  auto order = [&] {
    std::vector<int> ids;
    for (const auto& p : s.ph.inquirePostedStructures(WS).value) ids.push_back(toInt(p.structure));
    return ids;
  };
  EXPECT_EQ(order(), (std::vector<int>{30, 10, 20}));
  s.ph.postStructure(WS, S(10), 0.9);
  EXPECT_EQ(order(), (std::vector<int>{30, 20, 10}));
  EXPECT_EQ(s.ph.unpostStructure(WS, S(99)), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireSetOfWorkstationsToWhichPosted(S(20)).value, std::vector<WorkstationId>{WS});
  s.ph.unpostAllStructures(WS);
  EXPECT_TRUE(order().empty());
  EXPECT_EQ(s.ph.inquireStructureStatus(S(20)), StructureStatus::Empty);  // CSS unaffected
}

TEST(Posting, PriorityOutsideZeroToOneIsIgnoredWithError208) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.expectIgnored([&] { return s.ph.postStructure(WS, S(1), 1.5); }, ErrorCode::DisplayPriorityOutOfRange,
                  "POST STRUCTURE");
  s.expectIgnored([&] { return s.ph.postStructure(WS, S(1), std::nan("")); }, ErrorCode::DisplayPriorityOutOfRange,
                  "POST STRUCTURE");
  EXPECT_FALSE(s.ph.store().exists(S(1)));
}

namespace {
/// Every function addressed to a workstation, called on `ws`, with its PHIGS name.
void expectEveryWorkstationFunctionIgnored(Session& s, WorkstationId ws, ErrorCode code) {
  const Limit3 unit{0, 1, 0, 1, 0, 1};
  s.expectIgnored([&] { return s.ph.postStructure(ws, S(1), 0.5); }, code, "POST STRUCTURE");
  s.expectIgnored([&] { return s.ph.unpostStructure(ws, S(1)); }, code, "UNPOST STRUCTURE");
  s.expectIgnored([&] { return s.ph.unpostAllStructures(ws); }, code, "UNPOST ALL STRUCTURES");
  s.expectIgnored([&] { return s.ph.updateWorkstation(ws); }, code, "UPDATE WORKSTATION");
  s.expectIgnored([&] { return s.ph.redrawAllStructures(ws); }, code, "REDRAW ALL STRUCTURES");
  s.expectIgnored([&] { return s.ph.closeWorkstation(ws); }, code, "CLOSE WORKSTATION");
  s.expectIgnored([&] { return s.ph.setDisplayUpdateState(ws, DeferralMode::Asap); }, code, "SET DISPLAY UPDATE STATE");
  s.expectIgnored([&] { return s.ph.setColourRepresentation(ws, 2, {}); }, code, "SET COLOUR REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(ws, 2, {1, 1, {1}});
      },
      code, "SET PATTERN REPRESENTATION");
  s.expectIgnored([&] { return s.ph.setViewRepresentation3(ws, 1, {}); }, code, "SET VIEW REPRESENTATION 3");
  s.expectIgnored([&] { return s.ph.setWorkstationWindow3(ws, unit); }, code, "SET WORKSTATION WINDOW 3");
  s.expectIgnored([&] { return s.ph.setWorkstationViewport3(ws, unit); }, code, "SET WORKSTATION VIEWPORT 3");
  s.expectIgnored([&] { return s.ph.setInvisibilityFilter(ws, {}); }, code, "SET INVISIBILITY FILTER");
  s.expectIgnored([&] { return s.ph.setHighlightingFilter(ws, {}); }, code, "SET HIGHLIGHTING FILTER");
  s.expectIgnored([&] { return s.ph.setPickFilter(ws, {}); }, code, "SET PICK FILTER");
  // Inquiries return the same error indicator and never call the handler.
  s.errors.clear();
  EXPECT_EQ(s.ph.inquirePostedStructures(ws).error, code);
  EXPECT_EQ(s.ph.pick(ws, 0.5, 0.5).error, code);
  EXPECT_EQ(s.ph.inquireColourRepresentation(ws, 1).error, code);
  EXPECT_EQ(s.ph.inquirePatternRepresentation(ws, 1).error, code);
  EXPECT_TRUE(s.errors.empty());
}
}  // namespace

TEST(Workstation, WithNoWorkstationOpenEveryWorkstationFunctionIsIgnoredWithError3) {
  // ISO: these functions require the operating state (PHOP, WSOP, *, *).
  Session s;
  EXPECT_EQ(static_cast<int>(ErrorCode::RequiresWorkstationOpen), 3);
  expectEveryWorkstationFunctionIgnored(s, WS, ErrorCode::RequiresWorkstationOpen);
  // Closing the last workstation returns to WSCL.
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  ASSERT_EQ(s.ph.closeWorkstation(WS), ErrorCode::None);
  expectEveryWorkstationFunctionIgnored(s, WS, ErrorCode::RequiresWorkstationOpen);
}

TEST(Workstation, FunctionsOnAClosedWorkstationAreIgnoredWithError54) {
  Session s;
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);  // WSOP: another one is open
  expectEveryWorkstationFunctionIgnored(s, WorkstationId{7}, ErrorCode::WorkstationNotOpen);
}

TEST(ViewTable, A2DViewRepresentationSetsTheExpandedEntryWithoutDepthClipping) {
  Session s;
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  ViewRepresentation flat;
  flat.orientation = evaluateViewOrientationMatrix({1, 2}, {1, 1}).value;
  flat.mapping = evaluateViewMappingMatrix({-1, 1, -1, 1, {0, 0.5, 0, 0.5}}).value;
  flat.clipLimits = {0.1, 0.9, 0.2, 0.8};
  flat.xyClip = false;
  ASSERT_EQ(s.ph.setViewRepresentation(WS, 3, flat), ErrorCode::None);
  const ViewRepresentation3& entry = s.ph.workstation(WS)->view(3);
  EXPECT_EQ(entry.orientation, expand2D(flat.orientation));
  EXPECT_EQ(entry.mapping, expand2D(flat.mapping));
  EXPECT_EQ(entry.clipLimits, (Limit3{0.1, 0.9, 0.2, 0.8, 0, 1}));
  EXPECT_FALSE(entry.xyClip);
  EXPECT_FALSE(entry.backClip);
  EXPECT_FALSE(entry.frontClip);
  EXPECT_EQ(entry, expand2D(flat));
}

TEST(ViewTable, A2DViewRepresentationIsIgnoredWithTheErrorsOfTheThreeDOne) {
  Session s;
  const std::string fn = "SET VIEW REPRESENTATION";
  s.expectIgnored([&] { return s.ph.setViewRepresentation(WS, 1, {}); }, ErrorCode::RequiresWorkstationOpen, fn);
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  const auto table = [&] { return s.ph.workstation(WS)->viewTable(); };
  const auto before = table();
  s.expectIgnored([&] { return s.ph.setViewRepresentation(WorkstationId{9}, 1, {}); }, ErrorCode::WorkstationNotOpen,
                  fn);
  s.expectIgnored([&] { return s.ph.setViewRepresentation(WS, 0, {}); }, ErrorCode::ViewIndexNotSettable, fn);
  ViewRepresentation bad;
  bad.clipLimits = {0.5, 0.5, 0, 1};
  s.expectIgnored([&] { return s.ph.setViewRepresentation(WS, 1, bad); }, ErrorCode::ViewClippingLimitsInvalid, fn);
  bad.clipLimits = {0, 1.5, 0, 1};
  s.expectIgnored([&] { return s.ph.setViewRepresentation(WS, 1, bad); }, ErrorCode::ViewClippingLimitsOutsideNpc, fn);
  EXPECT_EQ(table(), before);
}

TEST(WorkstationTransformation, The2DWindowAndViewportSetXAndYAndKeepZ) {
  Session s;
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  ASSERT_EQ(s.ph.setWorkstationWindow3(WS, {0, 1, 0, 1, 0.25, 0.75}), ErrorCode::None);
  ASSERT_EQ(s.ph.setWorkstationWindow(WS, {0.1, 0.6, 0.2, 0.7}), ErrorCode::None);
  EXPECT_EQ(s.ph.workstation(WS)->window(), (Limit3{0.1, 0.6, 0.2, 0.7, 0.25, 0.75}));
  ASSERT_EQ(s.ph.setWorkstationViewport(WS, {0, 0.5, 0, 0.25}), ErrorCode::None);
  EXPECT_EQ(s.ph.workstation(WS)->viewport(), (Limit3{0, 0.5, 0, 0.25, 0, 1}));
  const auto window = s.ph.workstation(WS)->window();
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationWindow(WS, {0.5, 0.5, 0, 1});
      },
      ErrorCode::WindowInvalid, "SET WORKSTATION WINDOW");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationWindow(WS, {0, 2, 0, 1});
      },
      ErrorCode::WorkstationWindowOutsideNpc, "SET WORKSTATION WINDOW");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationViewport(WS, {0, 1, 1, 0});
      },
      ErrorCode::ViewportInvalid, "SET WORKSTATION VIEWPORT");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationViewport(WorkstationId{4}, {0, 1, 0, 1});
      },
      ErrorCode::WorkstationNotOpen, "SET WORKSTATION VIEWPORT");
  EXPECT_EQ(s.ph.workstation(WS)->window(), window);
}

TEST(Workstation, OpenReportsUnknownTypeIdInUseInvalidIdAndTooMany) {
  Session s;
  s.expectIgnored([&] { return s.ph.openWorkstation(WS, "no-such-type"); }, ErrorCode::WorkstationTypeInvalid,
                  "OPEN WORKSTATION");
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  s.expectIgnored([&] { return s.ph.openWorkstation(WS, "test"); }, ErrorCode::WorkstationIdentifierInUse,
                  "OPEN WORKSTATION");
  s.expectIgnored([&] { return s.ph.openWorkstation(WorkstationId{-1}, "test"); },
                  ErrorCode::WorkstationIdentifierInvalid, "OPEN WORKSTATION");
  for (int id = 2; id <= Phigs::maxOpenWorkstations; ++id)
    ASSERT_EQ(s.ph.openWorkstation(WorkstationId{id}, "test"), ErrorCode::None);
  s.expectIgnored([&] { return s.ph.openWorkstation(WorkstationId{100}, "test"); }, ErrorCode::TooManyWorkstations,
                  "OPEN WORKSTATION");
}

TEST(Workstation, ADeviceThatCannotOpenReportsError55) {
  Session s;
  s.ph.registerWorkstationType("broken", [](WorkstationId, const std::string&) -> std::unique_ptr<Workstation> {
    throw std::runtime_error("no device");
  });
  s.expectIgnored([&] { return s.ph.openWorkstation(WS, "broken"); }, ErrorCode::WorkstationCannotOpen,
                  "OPEN WORKSTATION");
}

TEST(Workstation, WithoutAPickDeviceReportsError60) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  EXPECT_EQ(s.ph.pick(WS, 0.5, 0.5).error, ErrorCode::WorkstationNotOutin);
}

TEST(ColourTable, PredefinesDistinctIndicesZeroAndOneAndRealizesUndefinedAsOne) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  const Colour background = s.ph.inquireColourRepresentation(WS, 0).value;
  const Colour foreground = s.ph.inquireColourRepresentation(WS, 1).value;
  EXPECT_NE(background, foreground);
  EXPECT_EQ(s.ph.inquireColourRepresentation(WS, predefinedColourCount).value, foreground);
  EXPECT_EQ(s.ph.inquireColourRepresentation(WS, 100000).value, foreground);
  s.ph.setColourRepresentation(WS, 300, {1, 0, 0});
  EXPECT_EQ(s.ph.inquireColourRepresentation(WS, 300).value, (Colour{1, 0, 0}));
}

TEST(ColourTable, PredefinesTheTraditionalEightThenDarkHalvesACubeAndAGreyRamp) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  const auto at = [&](int i) { return s.ph.inquireColourRepresentation(WS, i).value; };
  const Colour eight[8] = {{0, 0, 0}, {1, 1, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(at(i), eight[i]) << "index " << i;
  EXPECT_EQ(at(8), (Colour{0.5, 0.5, 0.5}));
  EXPECT_EQ(at(10), (Colour{0.5, 0, 0}));    // maroon: the dark half of 2
  EXPECT_EQ(at(15), (Colour{0.5, 0, 0.5}));  // purple: the dark half of 7
  EXPECT_EQ(at(16 + 36 * 5), (Colour{1, 0, 0}));
  EXPECT_EQ(at(16 + 36 * 1 + 6 * 2 + 3), (Colour{0.2, 0.4, 0.6}));
  EXPECT_EQ(at(231), (Colour{1, 1, 1}));
  EXPECT_NEAR(at(232).red, 0.04, 1e-12);
  EXPECT_NEAR(at(255).red, 0.96, 1e-12);
  for (int i = 233; i < 256; ++i) EXPECT_GT(at(i).red, at(i - 1).red);
  for (int i = 0; i < predefinedColourCount; ++i) EXPECT_EQ(at(i), predefinedColour(i));
  EXPECT_EQ(s.ph.workstation(WS)->colourTable().size(), static_cast<std::size_t>(predefinedColourCount));
}

TEST(ColourTable, ContrastRatioIsTheWcagOne) {
  EXPECT_NEAR(contrastRatio({0, 0, 0}, {1, 1, 1}), 21.0, 1e-12);
  EXPECT_NEAR(contrastRatio({1, 1, 1}, {0, 0, 0}), 21.0, 1e-12);
  EXPECT_NEAR(contrastRatio({0.3, 0.3, 0.3}, {0.3, 0.3, 0.3}), 1.0, 1e-12);
  EXPECT_NEAR(luminance({0, 1, 0}), 0.7152, 1e-12);
  EXPECT_NEAR(luminance({0.5, 0.5, 0.5}), 0.2140, 1e-4);  // sRGB 0.5 is a fifth of the light
  EXPECT_NEAR(contrastRatio({0.15, 0.15, 0.15}, {0, 0, 0}), 1.39, 0.01);
}

TEST(ColourTable, InvalidIndexOrComponentIsIgnored) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.expectIgnored(
      [&] {
        return s.ph.setColourRepresentation(WS, -1, {1, 0, 0});
      },
      ErrorCode::ColourIndexInvalid, "SET COLOUR REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setColourRepresentation(WS, 2, {1.5, 0, 0});
      },
      ErrorCode::ColourOutOfRange, "SET COLOUR REPRESENTATION");
  EXPECT_EQ(s.ph.inquireColourRepresentation(WS, 2).value, predefinedColour(2));
}

TEST(ViewTable, IndexZeroIsFixedAndClipLimitsAreChecked) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  ViewRepresentation3 v;
  s.expectIgnored([&] { return s.ph.setViewRepresentation3(WS, 0, v); }, ErrorCode::ViewIndexNotSettable,
                  "SET VIEW REPRESENTATION 3");
  v.clipLimits.xmin = 0.8;
  v.clipLimits.xmax = 0.2;
  s.expectIgnored([&] { return s.ph.setViewRepresentation3(WS, 1, v); }, ErrorCode::ViewClippingLimitsInvalid,
                  "SET VIEW REPRESENTATION 3");
  v.clipLimits = {0, 2, 0, 1, 0, 1};
  s.expectIgnored([&] { return s.ph.setViewRepresentation3(WS, 1, v); }, ErrorCode::ViewClippingLimitsOutsideNpc,
                  "SET VIEW REPRESENTATION 3");
  v.clipLimits = {};
  v.orientation = rotateZ(0.5);
  EXPECT_EQ(s.ph.setViewRepresentation3(WS, 1, v), ErrorCode::None);
  EXPECT_EQ(s.ph.workstation(WS)->view(1), v);
  EXPECT_EQ(s.ph.workstation(WS)->view(5), ViewRepresentation3{});  // undefined → view 0
}

TEST(WorkstationTransformation, WindowAndViewportAreCheckedAgainstNpcAndDisplay) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationWindow3(WS, {0.5, 0.5, 0, 1, 0, 1});
      },
      ErrorCode::WindowInvalid, "SET WORKSTATION WINDOW 3");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationWindow3(WS, {0, 1.5, 0, 1, 0, 1});
      },
      ErrorCode::WorkstationWindowOutsideNpc, "SET WORKSTATION WINDOW 3");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationViewport3(WS, {0, 1, 1, 0, 0, 1});
      },
      ErrorCode::ViewportInvalid, "SET WORKSTATION VIEWPORT 3");
  s.expectIgnored(
      [&] {
        return s.ph.setWorkstationViewport3(WS, {-1, 1, 0, 1, 0, 1});
      },
      ErrorCode::WorkstationViewportOutsideDisplay, "SET WORKSTATION VIEWPORT 3");
  EXPECT_EQ(s.ph.setWorkstationWindow3(WS, {0, 0.5, 0, 0.5, 0, 1}), ErrorCode::None);
  EXPECT_EQ(s.ph.workstation(WS)->window().xmax, 0.5);
}

TEST(Filters, EligibilityNeedsInclusionAndNoExclusion) {
  Filter f;
  const NameSet names = NameSet::of({1, 2});
  EXPECT_FALSE(f.eligible(names));  // empty inclusion selects nothing
  f.inclusion = NameSet::of({2});
  EXPECT_TRUE(f.eligible(names));
  f.exclusion = NameSet::of({1});
  EXPECT_FALSE(f.eligible(names));
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.ph.setInvisibilityFilter(WS, f);
  s.ph.setHighlightingFilter(WS, f);
  s.ph.setPickFilter(WS, f);
  EXPECT_EQ(s.ph.workstation(WS)->pickFilter(), f);
  EXPECT_EQ(s.ph.workstation(WS)->invisibilityFilter(), f);
}

namespace {
/// Opens workstation WS on a new device of type D (registered as type "rec").
template <class D>
D* openDevice(Phigs& ph) {
  D* device = nullptr;
  ph.registerWorkstationType("rec", [&device](WorkstationId id, const std::string&) {
    auto ws = std::make_unique<D>(id, "rec");
    device = ws.get();
    return ws;
  });
  ph.openWorkstation(WS, "rec");
  return device;
}
}  // namespace

TEST(Workstation, DevicesHearAboutEditsOfStructures) {
  struct Recording : Workstation {
    using Workstation::Workstation;
    std::vector<StructureId> changedStructures;
    int postingChanges = 0;
    void structureChanged(StructureId id) override { changedStructures.push_back(id); }
    void postingsChanged() override { ++postingChanges; }
  };
  Phigs ph;
  Recording* device = openDevice<Recording>(ph);
  ph.openStructure(S(1));
  ph.label(1);
  ph.closeStructure();
  ph.postStructure(WS, S(1), 0.5);
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->changedStructures, std::vector<StructureId>{S(1)});
  EXPECT_EQ(device->postingChanges, 1);
}

TEST(Workstation, ATransformationReplacedByATransformationIsReportedAsSuch) {
  // Only then may a device move what it drew (docs/vtk.md); any other edit is a change.
  struct Recording : Workstation {
    using Workstation::Workstation;
    std::vector<std::string> events;
    void structureChanged(StructureId id) override { events.push_back("changed " + std::to_string(toInt(id))); }
    void transformationReplaced(StructureId id) override { events.push_back("moved " + std::to_string(toInt(id))); }
  };
  Phigs ph;
  Recording* device = openDevice<Recording>(ph);
  ph.openStructure(S(1));
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);  // inserted: a change
  ph.setEditMode(EditMode::Replace);
  ph.setLocalTransformation3(Matrix4(2.0), ComposeType::Preconcatenate);  // moved
  ph.setGlobalTransformation(Matrix3(2.0));                               // still a transformation: moved
  ph.label(5);                                                            // a label replaces it: a change
  ph.setLocalTransformation(Matrix3(1.0), ComposeType::Replace);          // a transformation replaces the label
  EXPECT_EQ(ph.setLocalTransformation3(Matrix4(0.0), static_cast<ComposeType>(9)), ErrorCode::EnumerationOutOfRange);
  ph.closeStructure();
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->events, (std::vector<std::string>{"changed 1", "moved 1", "moved 1", "changed 1", "changed 1"}));
  EXPECT_EQ(ph.store().find(S(1))->elements().size(), 1u);
}

TEST(Workstation, ByDefaultAReplacedTransformationIsAChange) {
  struct Recording : Workstation {
    using Workstation::Workstation;
    int changes = 0;
    void structureChanged(StructureId) override { ++changes; }
  };
  Phigs ph;
  Recording* device = openDevice<Recording>(ph);
  ph.openStructure(S(1));
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);
  ph.setEditMode(EditMode::Replace);
  ph.setLocalTransformation3(Matrix4(2.0), ComposeType::Replace);
  ph.closeStructure();
  ASSERT_NE(device, nullptr);
  EXPECT_EQ(device->changes, 2);  // the insert and the replace
}

// ---------------------------------------------------------------- retrieval and conflict resolution (PVT 03.05)

namespace {
ArchivedStructures sampleArchive() { return {{S(1), {Label{11}, ExecuteStructure{S(2)}}}, {S(2), {Label{22}}}}; }
}  // namespace

TEST(ConflictResolution, DefaultsAreArchivalUpdateAndRetrievalAbandon) {
  Session s;
  EXPECT_EQ(s.ph.inquireConflictResolution(), std::make_pair(ConflictResolution::Update, ConflictResolution::Abandon));
  s.expectIgnored(
      [&] { return s.ph.setConflictResolution(ConflictResolution::Maintain, static_cast<ConflictResolution>(3)); },
      ErrorCode::EnumerationOutOfRange, "SET CONFLICT RESOLUTION");
}

TEST(RetrieveStructures, IntoAnEmptyStoreCopiesStructuresAndReferences) {
  Session s;
  EXPECT_EQ(s.ph.retrieveAllStructures(sampleArchive()), ErrorCode::None);
  EXPECT_EQ(s.ph.store().find(S(1))->elements(), sampleArchive().at(S(1)));
  EXPECT_EQ(s.ph.store().parents(S(2)), std::vector<StructureId>{S(1)});
}

TEST(RetrieveStructures, ConflictWithAbandonIsIgnoredWithError405) {
  Session s;
  s.labelStructure(S(2), {99});
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.retrieveAllStructures(sampleArchive()); }, ErrorCode::ArchiveConflictAbandon,
                  "RETRIEVE ALL STRUCTURES");
  EXPECT_FALSE(s.ph.store().exists(S(1)));  // the whole list was abandoned
}

TEST(RetrieveStructures, ConflictWithMaintainKeepsTheStoreCopy) {
  Session s;
  s.labelStructure(S(2), {99});
  s.ph.closeStructure();
  s.ph.setConflictResolution(ConflictResolution::Update, ConflictResolution::Maintain);
  EXPECT_EQ(s.ph.retrieveAllStructures(sampleArchive()), ErrorCode::None);
  EXPECT_EQ(s.labels(S(2)), std::vector<int>{99});
  EXPECT_EQ(s.ph.store().find(S(1))->elements(), sampleArchive().at(S(1)));
}

TEST(RetrieveStructures, ConflictWithUpdateRefillsKeepingReferencesAndPostings) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  s.ph.openStructure(S(9));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.labelStructure(S(2), {99});
  s.ph.closeStructure();
  s.ph.postStructure(WS, S(2), 0.4);
  s.ph.setConflictResolution(ConflictResolution::Update, ConflictResolution::Update);
  EXPECT_EQ(s.ph.retrieveStructures(sampleArchive(), {S(2)}), ErrorCode::None);
  EXPECT_EQ(s.labels(S(2)), std::vector<int>{22});
  EXPECT_EQ(s.ph.store().parents(S(2)), std::vector<StructureId>{S(9)});
  EXPECT_TRUE(s.ph.workstation(WS)->isPosted(S(2)));
  EXPECT_FALSE(s.ph.store().exists(S(1)));  // not requested
}

TEST(RetrieveStructures, MissingIdentifiersWarnWith408AndAreCreatedEmpty) {
  Session s;
  s.errors.clear();
  EXPECT_EQ(s.ph.retrieveStructures(sampleArchive(), {S(2), S(7)}), ErrorCode::ArchiveMissingCreatedEmpty);
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].first, ErrorCode::ArchiveMissingCreatedEmpty);
  EXPECT_EQ(s.ph.inquireStructureStatus(S(7)), StructureStatus::Empty);
  EXPECT_EQ(s.labels(S(2)), std::vector<int>{22});  // the rest was retrieved (a warning)
}

TEST(RetrieveStructures, ThatWouldCloseACycleIsIgnored) {
  Session s;
  s.ph.openStructure(S(2));  // the store has 2 → 1; the archive has 1 → 2
  s.ph.executeStructure(S(1));
  s.ph.closeStructure();
  s.ph.setConflictResolution(ConflictResolution::Update, ConflictResolution::Update);
  s.expectIgnored([&] { return s.ph.retrieveStructures(sampleArchive(), {S(1)}); }, ErrorCode::NetworkWouldBeCyclic,
                  "RETRIEVE STRUCTURES");
}

TEST(RetrieveStructures, KeepsTheOpenStructureOpenWithItsPointerClamped) {
  Session s;
  s.labelStructure(S(2), {1, 2, 3, 4});
  s.ph.setConflictResolution(ConflictResolution::Update, ConflictResolution::Update);
  s.ph.retrieveStructures(sampleArchive(), {S(2)});
  EXPECT_EQ(s.ph.inquireOpenStructure(), S(2));
  EXPECT_EQ(s.ep(), 1);
}

TEST(ElementCreation, InteriorStyleIndexAndPatternAttributesAreElements) {
  Session s;
  s.ph.openStructure(S(1));
  // Any interior style index is an element: hatch styles below 1 are workstation-dependent
  // (ISO), and an unavailable one is drawn as 1 at traversal, never refused here.
  EXPECT_EQ(s.ph.setInteriorStyleIndex(-3), ErrorCode::None);
  EXPECT_EQ(s.ph.setInteriorStyleIndex(6), ErrorCode::None);
  EXPECT_EQ(s.ph.setPatternSize({0.5, 2}), ErrorCode::None);
  EXPECT_EQ(s.ph.setPatternReferencePoint({1, 2}), ErrorCode::None);
  EXPECT_EQ(s.ph.setPatternReferencePointAndVectors({1, 2, 3}, {Vector3(0, 1, 0), Vector3(0, 0, 1)}), ErrorCode::None);
  const auto& elements = s.ph.store().find(S(1))->elements();
  ASSERT_EQ(elements.size(), 5u);
  EXPECT_EQ(std::get<SetInteriorStyleIndex>(elements[0]).index, -3);
  EXPECT_EQ(std::get<SetPatternSize>(elements[2]).size, Vector2(0.5, 2));
  EXPECT_EQ(std::get<SetPatternReferencePoint>(elements[3]).point, Point2(1, 2));
  EXPECT_EQ(std::get<SetPatternReferencePointAndVectors>(elements[4]).vectors[1], Vector3(0, 0, 1));
  s.expectIgnored(
      [&] {
        return s.ph.setPatternSize({std::nan(""), 1});
      },
      ErrorCode::ValueNotFinite, "SET PATTERN SIZE");
  s.expectIgnored(
      [&] {
        return s.ph.setPatternReferencePoint({0, INFINITY});
      },
      ErrorCode::ValueNotFinite, "SET PATTERN REFERENCE POINT");
  s.expectIgnored(
      [&] {
        return s.ph.setPatternReferencePointAndVectors({0, 0, 0}, {Vector3(1, 0, 0), Vector3(0, NAN, 0)});
      },
      ErrorCode::ValueNotFinite, "SET PATTERN REFERENCE POINT AND VECTORS");
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.setInteriorStyleIndex(2); }, ErrorCode::RequiresStructureOpen,
                  "SET INTERIOR STYLE INDEX");
}

TEST(PatternTable, PatternOneIsPredefinedAndUndefinedIndicesRealizeIt) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  const auto one = s.ph.inquirePatternRepresentation(WS, 1);
  ASSERT_EQ(one.error, ErrorCode::None);
  EXPECT_EQ(one.value, predefinedPattern());
  EXPECT_EQ(one.value, (PatternRepresentation{2, 2, {1, 0, 0, 1}}));
  EXPECT_EQ(s.ph.inquirePatternRepresentation(WS, 37).value, predefinedPattern());
  const PatternRepresentation stripes{3, 1, {2, 3, 4}};
  EXPECT_EQ(s.ph.setPatternRepresentation(WS, 5, stripes), ErrorCode::None);
  EXPECT_EQ(s.ph.inquirePatternRepresentation(WS, 5).value, stripes);
  EXPECT_EQ(s.ph.setPatternRepresentation(WS, 1, stripes), ErrorCode::None);  // 1 may be redefined
  EXPECT_EQ(s.ph.inquirePatternRepresentation(WS, 1).value, stripes);
  EXPECT_EQ(s.ph.inquirePatternRepresentation(WS, 0).error, ErrorCode::PatternIndexInvalid);
  EXPECT_EQ(s.ph.inquirePatternRepresentation(WorkstationId{9}, 1).error, ErrorCode::WorkstationNotOpen);
}

TEST(PatternTable, InvalidIndexDimensionsOrColourIndexIsIgnoredWithItsIsoNumber) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  const auto table = [&] { return s.ph.workstation(WS)->patternTable(); };
  const auto before = table();
  const std::string fn = "SET PATTERN REPRESENTATION";
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WorkstationId{9}, 2, {1, 1, {1}});
      },
      ErrorCode::WorkstationNotOpen, fn);
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WS, 0, {1, 1, {1}});
      },
      ErrorCode::PatternIndexInvalid, fn);
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WS, -2, {1, 1, {1}});
      },
      ErrorCode::PatternIndexInvalid, fn);
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WS, 2, {0, 1, {}});
      },
      ErrorCode::PatternDimensionsInvalid, fn);
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WS, 2, {2, -1, {}});
      },
      ErrorCode::PatternDimensionsInvalid, fn);
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WS, 2, {2, 2, {1, 2, 3}});
      },
      ErrorCode::PatternDimensionsInvalid, fn);
  s.expectIgnored(
      [&] {
        return s.ph.setPatternRepresentation(WS, 2, {2, 1, {1, -1}});
      },
      ErrorCode::ColourIndexInvalid, fn);
  EXPECT_EQ(table(), before) << "an ignored SET PATTERN REPRESENTATION changed the pattern table";
  EXPECT_EQ(static_cast<int>(ErrorCode::PatternIndexInvalid), 112);
  EXPECT_EQ(static_cast<int>(ErrorCode::PatternDimensionsInvalid), 116);
}

// ---- Display update state

namespace {
VisualState visualState(const Phigs& ph) { return ph.inquireDisplayUpdateState(WS).value.visualState; }
}  // namespace

TEST(DisplayUpdateState, SetDisplayUpdateStateKeepsBothModes) {
  Session s;
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  const DisplayUpdateState initial = s.ph.inquireDisplayUpdateState(WS).value;
  EXPECT_EQ(initial.deferral, DeferralMode::Asap);  // the description's defaults
  EXPECT_EQ(initial.modification, ModificationMode::Uqum);
  EXPECT_TRUE(initial.displaySurfaceEmpty);  // this device draws nothing
  EXPECT_EQ(initial.visualState, VisualState::Correct);
  ASSERT_EQ(s.ph.setDisplayUpdateState(WS, DeferralMode::Bnil, ModificationMode::Nive), ErrorCode::None);
  const DisplayUpdateState set = s.ph.inquireDisplayUpdateState(WS).value;
  EXPECT_EQ(set.deferral, DeferralMode::Bnil);
  EXPECT_EQ(set.modification, ModificationMode::Nive);
  s.expectIgnored([&] { return s.ph.setDisplayUpdateState(WS, DeferralMode::Asap, static_cast<ModificationMode>(3)); },
                  ErrorCode::EnumerationOutOfRange, "SET DISPLAY UPDATE STATE");
  s.expectIgnored([&] { return s.ph.setDisplayUpdateState(WS, static_cast<DeferralMode>(5)); },
                  ErrorCode::EnumerationOutOfRange, "SET DISPLAY UPDATE STATE");
  EXPECT_EQ(s.ph.inquireDisplayUpdateState(WS).value, set);  // the ignored calls changed nothing
  EXPECT_EQ(s.ph.inquireDisplayUpdateState(WorkstationId{9}).error, ErrorCode::WorkstationNotOpen);
}

TEST(DisplayUpdateState, AHeldBackChangeIsDeferredUntilUpdateOrRedraw) {
  Session s;
  ASSERT_EQ(s.ph.openWorkstation(WS, "test"), ErrorCode::None);
  s.ph.openStructure(S(1));
  s.ph.executeStructure(S(2));
  s.ph.closeStructure();
  s.ph.openStructure(S(3));  // not part of any posted network
  s.ph.label(1);
  s.ph.closeStructure();
  EXPECT_EQ(visualState(s.ph), VisualState::Correct);  // nothing posted: no picture changed

  s.ph.postStructure(WS, S(1), 0.5);
  EXPECT_EQ(visualState(s.ph), VisualState::Deferred);
  s.ph.updateWorkstation(WS);
  EXPECT_EQ(visualState(s.ph), VisualState::Correct);

  s.ph.openStructure(S(3));
  s.ph.label(2);  // an edit outside the posted network
  s.ph.closeStructure();
  EXPECT_EQ(visualState(s.ph), VisualState::Correct);
  s.ph.openStructure(S(2));
  s.ph.label(3);  // an edit of a structure the posted one executes
  s.ph.closeStructure();
  EXPECT_EQ(visualState(s.ph), VisualState::Deferred);
  s.ph.redrawAllStructures(WS);
  EXPECT_EQ(visualState(s.ph), VisualState::Correct);

  s.ph.setColourRepresentation(WS, 2, {0.5, 0.5, 0.5});
  EXPECT_EQ(visualState(s.ph), VisualState::Deferred);
  s.ph.updateWorkstation(WS);
  s.ph.setWorkstationWindow(WS, {0, 0.5, 0, 0.5});
  EXPECT_EQ(visualState(s.ph), VisualState::Deferred);
  s.ph.updateWorkstation(WS);
  s.ph.openStructure(S(2));
  s.ph.setLocalTransformation3(Matrix4{1.0}, ComposeType::Replace);
  s.ph.setEditMode(EditMode::Replace);
  s.ph.setLocalTransformation3(Matrix4{2.0}, ComposeType::Replace);  // a transformation replaced
  s.ph.setEditMode(EditMode::Insert);
  s.ph.closeStructure();
  s.ph.updateWorkstation(WS);
  EXPECT_EQ(visualState(s.ph), VisualState::Correct);
  s.ph.openStructure(S(2));
  s.ph.setEditMode(EditMode::Replace);
  s.ph.setLocalTransformation3(Matrix4{3.0}, ComposeType::Replace);
  s.ph.closeStructure();
  EXPECT_EQ(visualState(s.ph), VisualState::Deferred);
  s.ph.updateWorkstation(WS);
  s.ph.unpostStructure(WS, S(1));
  EXPECT_EQ(visualState(s.ph), VisualState::Deferred);
  s.ph.updateWorkstation(WS);
  EXPECT_EQ(visualState(s.ph), VisualState::Correct);
}

TEST(ElementCreation, InvalidModellingClippingElementsAreIgnoredWithTheirIsoNumbers) {
  // The operator is an enumeration (PMC_REPLACE 1, PMC_INTERSECT 2): anything else is 2202.
  Session s;
  s.ph.openStructure(S(1));
  s.ph.label(1);
  const std::vector<HalfSpace3> one{{{0, 0, 0}, {1, 0, 0}}};
  s.expectIgnored([&] { return s.ph.setModellingClippingVolume3(static_cast<ModellingClippingOperator>(0), one); },
                  ErrorCode::EnumerationOutOfRange, "SET MODELLING CLIPPING VOLUME 3");
  s.expectIgnored(
      [&] {
        return s.ph.setModellingClippingVolume(static_cast<ModellingClippingOperator>(3), {{{0, 0}, {1, 0}}});
      },
      ErrorCode::EnumerationOutOfRange, "SET MODELLING CLIPPING VOLUME");
  s.expectIgnored([&] { return s.ph.setModellingClippingIndicator(static_cast<ClippingIndicator>(2)); },
                  ErrorCode::EnumerationOutOfRange, "SET MODELLING CLIPPING INDICATOR");
  s.expectIgnored(
      [&] {
        return s.ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0, 0, 0}, {NAN, 0, 0}}});
      },
      ErrorCode::ValueNotFinite, "SET MODELLING CLIPPING VOLUME 3");
  s.ph.closeStructure();
  s.expectIgnored([&] { return s.ph.restoreModellingClippingVolume(); }, ErrorCode::RequiresStructureOpen,
                  "RESTORE MODELLING CLIPPING VOLUME");
  s.expectIgnored([&] { return s.ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, one); },
                  ErrorCode::RequiresStructureOpen, "SET MODELLING CLIPPING VOLUME 3");
  s.ph.openStructure(S(1));
  EXPECT_EQ(s.ph.setModellingClippingVolume3(ModellingClippingOperator::Intersect, one), ErrorCode::None);
  EXPECT_EQ(s.ph.setModellingClippingVolume(ModellingClippingOperator::Replace, {}), ErrorCode::None);
  EXPECT_EQ(s.ph.setModellingClippingIndicator(ClippingIndicator::Clip), ErrorCode::None);
  EXPECT_EQ(s.ph.restoreModellingClippingVolume(), ErrorCode::None);
  EXPECT_EQ(s.ph.store().find(S(1))->elements().size(), 5u);
  EXPECT_EQ(s.ph.store().find(S(1))->elements()[1],
            Element(SetModellingClippingVolume3{ModellingClippingOperator::Intersect, one}));
}

TEST(Inquiry, ModellingClippingFacilitiesAre64PlanesAndBothOperators) {
  const ModellingClippingFacilities f = Phigs::inquireModellingClippingFacilities();
  EXPECT_EQ(f.distinctPlanes, 64);
  EXPECT_EQ(f.operators, (std::vector<ModellingClippingOperator>{ModellingClippingOperator::Replace,
                                                                 ModellingClippingOperator::Intersect}));
}

// ---------------------------------------------------------------- bundle tables

TEST(BundleTables, AWorkstationOpensWithThePredefinedBundles) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  const BundleTables& t = s.ph.workstation(WS)->bundleTables();
  EXPECT_EQ(t, predefinedBundles());
  EXPECT_EQ(t.polyline.size(), 5u);
  EXPECT_EQ(t.polyline.at(2), (PolylineBundle{2, 1.0, 2}));
  EXPECT_EQ(t.polymarker.at(1), (PolymarkerBundle{3, 1.0, 1}));
  EXPECT_EQ(t.interior.at(2).style, InteriorStyle::Solid);
  EXPECT_EQ(t.edge.at(3), (EdgeBundle{EdgeFlag::On, 2, 2.0, 2}));
  // Bundle 1 of each type is the ISO initial individual state: BUNDLED index 1 draws as the default.
  const TraversalAttributes initial;
  TraversalAttributes bundled = initial;
  bundled.aspectSourceFlags.fill(AspectSourceFlag::Bundled);
  TraversalAttributes resolved = effectiveAttributes(bundled, t);
  resolved.aspectSourceFlags = initial.aspectSourceFlags;
  EXPECT_EQ(resolved, initial);
}

TEST(BundleTables, RepresentationsAreSetAndInquiredSetOrRealized) {
  Session s;
  s.ph.openWorkstation(WS, "test");
  EXPECT_EQ(s.ph.setPolylineRepresentation(WS, 7, {3, 2.5, 9}), ErrorCode::None);
  EXPECT_EQ(s.ph.inquirePolylineRepresentation(WS, 7, ReturnedValues::Set).value, (PolylineBundle{3, 2.5, 9}));
  EXPECT_EQ(s.ph.setPolymarkerRepresentation(WS, 2, {5, 3, 4}), ErrorCode::None);  // a predefined one is replaced
  EXPECT_EQ(s.ph.inquirePolymarkerRepresentation(WS, 2, ReturnedValues::Realized).value, (PolymarkerBundle{5, 3, 4}));
  EXPECT_EQ(s.ph.setTextRepresentation(WS, 4, {3, TextPrecision::Stroke, 1.5, 0.25, 6}), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireTextRepresentation(WS, 4, ReturnedValues::Set).value,
            (TextBundle{3, TextPrecision::Stroke, 1.5, 0.25, 6}));
  EXPECT_EQ(s.ph.setInteriorRepresentation(WS, 6, {InteriorStyle::Pattern, 2, 0}), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireInteriorRepresentation(WS, 6, ReturnedValues::Set).value,
            (InteriorBundle{InteriorStyle::Pattern, 2, 0}));
  EXPECT_EQ(s.ph.setEdgeRepresentation(WS, 4, {EdgeFlag::On, 4, 3, 7}), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireEdgeRepresentation(WS, 4, ReturnedValues::Set).value, (EdgeBundle{EdgeFlag::On, 4, 3, 7}));
  EXPECT_TRUE(s.errors.empty());
  // An undefined index: SET gives 101, REALIZED gives bundle 1.
  EXPECT_EQ(s.ph.inquirePolylineRepresentation(WS, 8, ReturnedValues::Set).error, ErrorCode::RepresentationNotDefined);
  EXPECT_EQ(s.ph.inquirePolylineRepresentation(WS, 8, ReturnedValues::Realized).value,
            predefinedBundles().polyline.at(1));
  EXPECT_EQ(s.ph.inquireEdgeRepresentation(WS, 9, ReturnedValues::Realized).value, predefinedBundles().edge.at(1));
  EXPECT_EQ(s.ph.inquireTextRepresentation(WS, 0, ReturnedValues::Realized).error, ErrorCode::BundleIndexInvalid);
  EXPECT_EQ(s.ph.inquireInteriorRepresentation(WorkstationId{9}, 1, ReturnedValues::Set).error,
            ErrorCode::WorkstationNotOpen);
  EXPECT_TRUE(s.errors.empty());  // inquiries never call the handler
}

TEST(BundleTables, InvalidRepresentationsAreIgnoredWithTheirIsoNumbers) {
  Session s;
  s.expectIgnored([&] { return s.ph.setPolylineRepresentation(WS, 1, {}); }, ErrorCode::RequiresWorkstationOpen,
                  "SET POLYLINE REPRESENTATION");
  s.ph.openWorkstation(WS, "test");
  s.expectIgnored([&] { return s.ph.setPolylineRepresentation(WorkstationId{9}, 1, {}); },
                  ErrorCode::WorkstationNotOpen, "SET POLYLINE REPRESENTATION");
  s.expectIgnored([&] { return s.ph.setPolylineRepresentation(WS, 0, {}); }, ErrorCode::BundleIndexInvalid,
                  "SET POLYLINE REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setPolylineRepresentation(WS, 2, {5, 1, 1});
      },
      ErrorCode::LinetypeNotAvailable, "SET POLYLINE REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setPolylineRepresentation(WS, 2, {1, 1, -1});
      },
      ErrorCode::ColourIndexInvalid, "SET POLYLINE REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setPolylineRepresentation(WS, 2, {1, std::nan(""), 1});
      },
      ErrorCode::ValueNotFinite, "SET POLYLINE REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setPolymarkerRepresentation(WS, 2, {0, 1, 1});
      },
      ErrorCode::MarkerTypeNotAvailable, "SET POLYMARKER REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setTextRepresentation(WS, 2, {4, TextPrecision::String, 1, 0, 1});
      },
      ErrorCode::FontNotAvailable, "SET TEXT REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setTextRepresentation(WS, 2, {1, static_cast<TextPrecision>(3), 1, 0, 1});
      },
      ErrorCode::EnumerationOutOfRange, "SET TEXT REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setInteriorRepresentation(WS, 2, {InteriorStyle::Pattern, 0, 1});
      },
      ErrorCode::PatternIndexInvalid, "SET INTERIOR REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setInteriorRepresentation(WS, 2, {static_cast<InteriorStyle>(7), 1, 1});
      },
      ErrorCode::EnumerationOutOfRange, "SET INTERIOR REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setEdgeRepresentation(WS, 2, {EdgeFlag::On, 5, 1, 1});
      },
      ErrorCode::EdgetypeNotAvailable, "SET EDGE REPRESENTATION");
  s.expectIgnored(
      [&] {
        return s.ph.setEdgeRepresentation(WS, 2, {EdgeFlag::On, 1, 1, -2});
      },
      ErrorCode::ColourIndexInvalid, "SET EDGE REPRESENTATION");
  // The table holds maxBundleEntries: a new index is refused (103), an existing one may change.
  EXPECT_EQ(maxBundleEntries, 20u);  // docs/script.md and docs/vtk.md say 20
  for (int i = 6; static_cast<std::size_t>(i) <= maxBundleEntries; ++i)
    ASSERT_EQ(s.ph.setPolylineRepresentation(WS, i, {}), ErrorCode::None);
  s.expectIgnored([&] { return s.ph.setPolylineRepresentation(WS, 99, {}); }, ErrorCode::TableFull,
                  "SET POLYLINE REPRESENTATION");
  EXPECT_EQ(s.ph.setPolylineRepresentation(WS, 3, {2, 1, 1}), ErrorCode::None);
}

TEST(Message, ReachesTheOpenWorkstationAndItsErrorsChangeNothing) {
  Session s;
  s.expectIgnored([&] { return s.ph.message(WorkstationId{1}, "hello"); }, ErrorCode::RequiresWorkstationOpen,
                  "MESSAGE");
  ASSERT_EQ(s.ph.openWorkstation(WorkstationId{1}, "test"), ErrorCode::None);
  s.expectIgnored([&] { return s.ph.message(WorkstationId{2}, "hello"); }, ErrorCode::WorkstationNotOpen, "MESSAGE");
  EXPECT_TRUE(s.ph.workstation(WorkstationId{1})->messages().empty());
  EXPECT_EQ(s.ph.message(WorkstationId{1}, "hello"), ErrorCode::None);
  EXPECT_EQ(s.ph.message(WorkstationId{1}, ""), ErrorCode::None);
  EXPECT_EQ(s.ph.workstation(WorkstationId{1})->messages(), (std::vector<std::string>{"hello", ""}));
}

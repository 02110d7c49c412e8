// Focused regression tests for core bugs found by the model-based tests (seed in each comment).
#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

using namespace phigs;

namespace {
constexpr StructureId S(int id) { return StructureId{id}; }
}  // namespace

// Found by EditingModel seed 1304: the cycle check used the result's *current* children, which
// the call discards.
TEST(Regression, ChangeIdentifierAndReferencesIgnoresTheResultsDiscardedChildren) {
  Phigs phigs;
  ErrorCode reported = ErrorCode::None;
  phigs.setErrorHandler([&](ErrorCode code, std::string_view) { reported = code; });
  phigs.openStructure(S(6));  // 6 → 3 → 5: after the change 3 → 6 → (nothing); acyclic
  phigs.executeStructure(S(3));
  phigs.closeStructure();
  phigs.openStructure(S(3));
  phigs.executeStructure(S(5));
  phigs.closeStructure();

  EXPECT_EQ(phigs.changeStructureIdentifierAndReferences(S(5), S(6)), ErrorCode::None);
  EXPECT_EQ(reported, ErrorCode::None);
  EXPECT_EQ(phigs.inquireStructureIdentifiers(), (std::vector<StructureId>{S(3), S(6)}));
  EXPECT_EQ(phigs.store().find(S(3))->elements(), (std::vector<Element>{ExecuteStructure{S(6)}}));
  EXPECT_TRUE(phigs.store().find(S(6))->empty());
}

// Found by EditingModel seed 122 (a model bug, kept as a core test): DELETE STRUCTURE NETWORK
// removing two EXECUTE elements at and before the element pointer moves it past both.
TEST(Regression, DeletingTwoReferencesAtTheElementPointerMovesItBeforeBoth) {
  Phigs phigs;
  phigs.openStructure(S(3));
  phigs.label(1);
  phigs.executeStructure(S(5));
  phigs.executeStructure(S(5));
  ASSERT_EQ(phigs.inquireElementPointer().value, 3);
  EXPECT_EQ(phigs.deleteStructureNetwork(S(5), ReferenceFlag::Keep), ErrorCode::None);
  EXPECT_EQ(phigs.inquireElementPointer().value, 1);
  EXPECT_EQ(phigs.store().find(S(3))->elements(), (std::vector<Element>{Label{1}}));
}

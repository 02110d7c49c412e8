#include <phigs/structure_store.hpp>

#include <gtest/gtest.h>

using namespace phigs;

namespace {
constexpr StructureId A{1}, B{2}, C{3}, D{4};
Element exec(StructureId id) { return ExecuteStructure{id}; }
} // namespace

TEST(StructureStore, ExecuteElementsCreateTheirTargetsAndCountReferences) {
  StructureStore store;
  store.insert(A, 0, exec(B));
  store.insert(A, 1, exec(B));
  EXPECT_TRUE(store.exists(B));
  EXPECT_TRUE(store.isReferenced(B));
  EXPECT_FALSE(store.isReferenced(A));
  EXPECT_EQ(store.children(A), std::vector<StructureId>{B});
  EXPECT_EQ(store.parents(B), std::vector<StructureId>{A});
  store.erase(A, 0, 1);
  EXPECT_TRUE(store.isReferenced(B));  // one EXECUTE left
  store.erase(A, 0, 1);
  EXPECT_FALSE(store.isReferenced(B));
  EXPECT_TRUE(store.children(A).empty());
}

TEST(StructureStore, ReplaceMovesTheReference) {
  StructureStore store;
  store.insert(A, 0, exec(B));
  store.replace(A, 0, exec(C));
  EXPECT_FALSE(store.isReferenced(B));
  EXPECT_TRUE(store.isReferenced(C));
  store.replace(A, 0, exec(C));  // same target: count unchanged
  EXPECT_EQ(store.parents(C), std::vector<StructureId>{A});
  store.replace(A, 0, Label{1});
  EXPECT_FALSE(store.isReferenced(C));
}

TEST(StructureStore, RemoveReferencesToReportsElementNumbersPerParent) {
  StructureStore store;
  store.assign(A, {Label{1}, exec(C), Label{2}, exec(C)});
  store.assign(B, {exec(C)});
  const auto removed = store.removeReferencesTo(C);
  ASSERT_EQ(removed.size(), 2u);
  EXPECT_EQ(removed[0].first, A);
  EXPECT_EQ(removed[0].second, (std::vector<int>{2, 4}));
  EXPECT_EQ(removed[1].first, B);
  EXPECT_EQ(removed[1].second, std::vector<int>{1});
  EXPECT_EQ(store.find(A)->elements(), (std::vector<Element>{Label{1}, Label{2}}));
  EXPECT_TRUE(store.find(B)->empty());
  EXPECT_FALSE(store.isReferenced(C));
}

TEST(StructureStore, RedirectReferencesRetargetsEveryExecute) {
  StructureStore store;
  store.assign(A, {exec(B), exec(B)});
  store.redirectReferences(B, C);
  EXPECT_EQ(store.find(A)->elements(), (std::vector<Element>{exec(C), exec(C)}));
  EXPECT_FALSE(store.isReferenced(B));
  EXPECT_EQ(store.parents(C), std::vector<StructureId>{A});
}

TEST(StructureStore, CycleDetectionFindsSelfAndIndirectCycles) {
  StructureStore store;
  store.assign(A, {exec(B)});
  store.assign(B, {exec(C)});
  EXPECT_TRUE(store.wouldCreateCycle(A, {A}));
  EXPECT_TRUE(store.wouldCreateCycle(C, {A}));
  EXPECT_TRUE(store.wouldCreateCycle(B, {D, A}));
  EXPECT_FALSE(store.wouldCreateCycle(A, {C}));  // a second path is not a cycle
  EXPECT_FALSE(store.wouldCreateCycle(C, {D}));
  EXPECT_FALSE(store.wouldCreateCycle(D, {A}));
}

TEST(StructureStore, NetworkListsRootAndDescendantsOnce) {
  StructureStore store;
  store.assign(A, {exec(B), exec(C)});
  store.assign(B, {exec(C)});
  const auto network = store.network(A);
  EXPECT_EQ(network.size(), 3u);
  EXPECT_EQ(network.front(), A);
  EXPECT_TRUE(store.network(StructureId{99}).empty());
}

TEST(StructureStore, IdentifiersAreSorted) {
  StructureStore store;
  store.create(StructureId{5});
  store.create(StructureId{-2});
  store.create(StructureId{3});
  EXPECT_EQ(store.identifiers(), (std::vector<StructureId>{StructureId{-2}, StructureId{3}, StructureId{5}}));
}

TEST(StructureStore, RemoveDetachesFromChildren) {
  StructureStore store;
  store.assign(A, {exec(B)});
  store.take(A);
  store.remove(A);
  EXPECT_FALSE(store.exists(A));
  EXPECT_FALSE(store.isReferenced(B));
}

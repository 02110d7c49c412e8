#include "structure_steps_check.hpp"

#include <phigs/structure_store.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>

using namespace phigs;

namespace {
constexpr StructureId A{1}, B{2}, C{3}, D{4};
Element exec(StructureId id) { return ExecuteStructure{id}; }
}  // namespace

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

TEST(StructureStore, TraversalStepsMirrorTheElementsThroughEveryKindOfEdit) {
  // Random inserts, replaces, erases, block inserts, assign/take, reference removal and
  // redirection; after each, the steps and matrix slots must be what the elements imply.
  std::mt19937 random(11);
  auto pick = [&](int low, int high) { return std::uniform_int_distribution<int>(low, high)(random); };
  auto randomElement = [&]() -> Element {
    const double v = pick(1, 9);
    switch (pick(0, 7)) {
      case 0:
        return SetLocalTransformation3{translate3({v, 0, 0}), static_cast<ComposeType>(pick(0, 2)), ""};
      case 1:
        return SetLocalTransformation{translate({v, 1}), static_cast<ComposeType>(pick(0, 2)), ""};
      case 2:
        return SetGlobalTransformation3{scale3({v, v, v}), ""};
      case 3:
        return SetGlobalTransformation{scale({v, v}), ""};
      case 4:
        return exec(pick(0, 1) ? C : D);
      case 5:
        return Label{pick(1, 3)};
      case 6:
        return Polymarker3{{Point3(v)}};
      default:
        return SetPolylineColourIndex{pick(1, 4)};
    }
  };
  StructureStore store;
  store.create(A);
  for (int step = 0; step < 3000; ++step) {
    const std::size_t size = store.find(A)->size();
    const auto at = [&] { return static_cast<std::size_t>(pick(0, static_cast<int>(size))); };
    switch (pick(0, 9)) {
      case 0:
      case 1:
      case 2:
        store.insert(A, at(), randomElement());
        break;
      case 3: {
        std::vector<Element> block;
        for (int k = pick(0, 4); k > 0; --k) block.push_back(randomElement());
        store.insert(A, at(), std::move(block));
        break;
      }
      case 4:
      case 5:
        if (size > 0) store.replace(A, static_cast<std::size_t>(pick(0, static_cast<int>(size) - 1)), randomElement());
        break;
      case 6: {
        const std::size_t first = at();
        store.erase(A, first, std::min(size, first + static_cast<std::size_t>(pick(0, 5))));
        break;
      }
      case 7:
        store.removeReferencesTo(pick(0, 1) ? C : D);
        break;
      case 8:
        store.redirectReferences(pick(0, 1) ? C : D, pick(0, 1) ? C : D);
        break;
      default:
        if (pick(0, 9) == 0) {
          std::vector<Element> content = store.take(A);
          ASSERT_EQ(test_support::stepsMismatch(*store.find(A)), "");
          store.assign(A, std::move(content));
        }
        break;
    }
    ASSERT_EQ(test_support::stepsMismatch(*store.find(A)), "") << "after step " << step;
  }
}

namespace {

/// The definition of INQUIRE PATHS, written out: every whole path by recursion, then each
/// truncated at the end `order` keeps, duplicates dropped (first kept).
std::vector<Path> referencePaths(const StructureStore& store, StructureId id, PathOrder order, int depth,
                                 bool ancestors) {
  std::vector<Path> whole;
  std::function<void(StructureId, Path&)> down = [&](StructureId s, Path& prefix) {
    bool leaf = true;
    const auto& elements = store.find(s)->elements();
    for (std::size_t i = 0; i < elements.size(); ++i)
      if (const StructureId* child = executedStructure(elements[i])) {
        leaf = false;
        prefix.push_back({s, static_cast<int>(i) + 1});
        down(*child, prefix);
        prefix.pop_back();
      }
    if (leaf) {
      whole.push_back(prefix);
      whole.back().push_back({s, 0});
    }
  };
  std::function<void(StructureId, Path&)> up = [&](StructureId s, Path& suffix) {  // suffix bottom first
    bool root = true;
    for (StructureId parent : store.parents(s)) {
      const auto& elements = store.find(parent)->elements();
      for (std::size_t i = 0; i < elements.size(); ++i)
        if (const StructureId* target = executedStructure(elements[i]); target && *target == s) {
          root = false;
          suffix.push_back({parent, static_cast<int>(i) + 1});
          up(parent, suffix);
          suffix.pop_back();
        }
    }
    if (root) whole.emplace_back(suffix.rbegin(), suffix.rend());
  };
  Path start;
  if (ancestors) {
    start.push_back({id, 0});
    up(id, start);
  } else {
    down(id, start);
  }
  std::vector<Path> out;
  for (Path p : whole) {
    if (depth > 0 && p.size() > static_cast<std::size_t>(depth)) {
      if (order == PathOrder::TopFirst)
        p.resize(static_cast<std::size_t>(depth));
      else
        p.erase(p.begin(), p.end() - depth);
    }
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

}  // namespace

TEST(StructureStore, BoundedPathInquiriesGiveTheDefinitionsPathsInItsOrder) {
  // Random acyclic networks (children have higher identifiers), every order and depth.
  std::mt19937 random(20261215);
  for (int network = 0; network < 300; ++network) {
    StructureStore store;
    const int n = 2 + static_cast<int>(random() % 7);
    for (int s = 1; s <= n; ++s) {
      store.insert(StructureId{s}, 0, Label{s});
      const int elements = static_cast<int>(random() % 4);
      for (int e = 0; e < elements && s < n; ++e) {
        const int child = s + 1 + static_cast<int>(random() % static_cast<unsigned>(n - s));
        store.insert(StructureId{s}, store.find(StructureId{s})->size(), exec(StructureId{child}));
      }
    }
    for (int id = 1; id <= n; ++id)
      for (PathOrder order : {PathOrder::TopFirst, PathOrder::BottomFirst})
        for (int depth = 0; depth <= n + 1; ++depth)
          for (bool ancestors : {false, true}) {
            SCOPED_TRACE("network " + std::to_string(network) + " id " + std::to_string(id) + " depth " +
                         std::to_string(depth) + (ancestors ? " ancestors" : " descendants") +
                         (order == PathOrder::TopFirst ? " top first" : " bottom first"));
            const std::vector<Path> expected = referencePaths(store, StructureId{id}, order, depth, ancestors);
            const StructureStore::PathList bounded =
                ancestors ? store.pathsToAncestors(StructureId{id}, order, depth, SIZE_MAX)
                          : store.pathsToDescendants(StructureId{id}, order, depth, SIZE_MAX);
            ASSERT_TRUE(bounded.complete);
            ASSERT_EQ(bounded.paths, expected);
            if (expected.size() > 1) {
              const StructureStore::PathList cut =
                  ancestors ? store.pathsToAncestors(StructureId{id}, order, depth, expected.size() - 1)
                            : store.pathsToDescendants(StructureId{id}, order, depth, expected.size() - 1);
              EXPECT_FALSE(cut.complete);
              EXPECT_EQ(cut.paths, std::vector<Path>(expected.begin(), expected.end() - 1));
            }
          }
  }
}

TEST(StructureStore, PathInquiriesOfAnExponentialNetworkCostWhatTheDepthAllows) {
  // 60 structures, each executing the next twice: 2^59 whole paths.
  StructureStore store;
  constexpr int n = 60;
  for (int s = 1; s < n; ++s) {
    store.insert(StructureId{s}, 0, exec(StructureId{s + 1}));
    store.insert(StructureId{s}, 1, exec(StructureId{s + 1}));
  }
  const Path leaf{{StructureId{n}, 0}};
  EXPECT_EQ(store.pathsToDescendants(StructureId{1}, PathOrder::BottomFirst, 1, 10).paths, std::vector<Path>{leaf});
  EXPECT_EQ(store.pathsToAncestors(StructureId{n}, PathOrder::BottomFirst, 1, 10).paths, std::vector<Path>{leaf});
  EXPECT_EQ(store.pathsToAncestors(StructureId{n}, PathOrder::TopFirst, 1, 10).paths,
            (std::vector<Path>{{{StructureId{1}, 1}}, {{StructureId{1}, 2}}}));
  EXPECT_EQ(store.pathsToDescendants(StructureId{1}, PathOrder::TopFirst, 2, 10).paths.size(), 4u);
  EXPECT_EQ(store.pathsToDescendants(StructureId{1}, PathOrder::BottomFirst, 3, 10).paths.size(), 4u);
  EXPECT_EQ(store.pathsToAncestors(StructureId{n}, PathOrder::TopFirst, 3, 10).paths.size(), 8u);
  const StructureStore::PathList whole = store.pathsToDescendants(StructureId{1}, PathOrder::TopFirst, 0, 1000);
  EXPECT_FALSE(whole.complete);
  EXPECT_EQ(whole.paths.size(), 1000u);
  EXPECT_FALSE(store.pathsToAncestors(StructureId{n}, PathOrder::BottomFirst, 0, 1000).complete);
}

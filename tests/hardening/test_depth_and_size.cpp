// Depth and size: deep chains and long structures traverse, archive and retrieve without
// recursion limits; every way of closing a cycle is refused with error -100 and changes nothing.
#include <phigs/phigs.hpp>
#include <phigs/script/archive.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>
#include <phigs/traverser.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

using namespace phigs;

namespace {

constexpr StructureId S(int id) { return StructureId{id}; }

// The full sizes run in optimised builds (the `ci` preset). Unoptimised or sanitized builds
// (`dev`, `ci-sanitize`) run the same tests at a fifth of the size where a size only costs
// time: the script layer is flat, so depth cannot overflow a stack there, and memory errors do
// not need 10^6 repetitions to show. Traversal depth is always the full 100,000.
#if defined(__SANITIZE_ADDRESS__) || !defined(__OPTIMIZE__)
constexpr int sizeDivisor = 5;
#else
constexpr int sizeDivisor = 1;
#endif

/// Counts what a traversal reaches.
class Counter : public TraversalObserver {
 public:
  long long elements = 0, primitives = 0, executes = 0, returns = 0;
  int deepest = 0;
  Matrix4 lastComposite{1.0};
  void element(const TraversalContext&, const Element&, const TraversalState&) override { ++elements; }
  void primitive(const TraversalContext& at, const Element&, const TraversalState& s) override {
    ++primitives;
    deepest = std::max(deepest, at.depth);
    lastComposite = s.composite();
  }
  void execute(const TraversalContext& at, StructureId, const TraversalState&) override {
    ++executes;
    deepest = std::max(deepest, at.depth + 1);
  }
  void returned(const TraversalContext&, StructureId, const TraversalState&) override { ++returns; }
};

/// Structures 1 → 2 → … → depth, the last one translated by (1, 2, 3) holding one polyline.
void buildChain(Phigs& phigs, int depth) {
  for (int id = 1; id < depth; ++id) {
    phigs.openStructure(S(id));
    phigs.executeStructure(S(id + 1));
    phigs.closeStructure();
  }
  phigs.openStructure(S(depth));
  phigs.setLocalTransformation3(translate3(Vector3(1, 2, 3)), ComposeType::Replace);
  phigs.polyline3({Point3(0, 0, 0), Point3(1, 1, 1)});
  phigs.closeStructure();
}

/// The store's content, for equality checks.
std::map<StructureId, std::vector<Element>> contents(const Phigs& phigs) {
  std::map<StructureId, std::vector<Element>> out;
  for (StructureId id : phigs.inquireStructureIdentifiers()) out[id] = phigs.store().find(id)->elements();
  return out;
}

/// Archives `phigs` as a structure program and retrieves it into a fresh session.
void archiveAndRetrieve(const Phigs& phigs, Phigs& into) {
  std::ostringstream text;
  script::writeArchive(text, phigs);
  const script::SourceFile source{"archive.phs", text.str()};
  std::ostringstream out, diagnostics;
  registerTraceWorkstation(into);
  script::Interpreter interpreter(into, {}, {}, out, diagnostics);
  interpreter.run(script::parse(source));
  EXPECT_EQ(diagnostics.str(), "");
}

}  // namespace

/// The 100,000-deep chain, built once for the tests that only read it.
class DeepChain : public ::testing::Test {
 protected:
  static constexpr int depth = 100'000;
  static void SetUpTestSuite() {
    chain_ = new Phigs;
    buildChain(*chain_, depth);
  }
  static void TearDownTestSuite() {
    delete chain_;
    chain_ = nullptr;
  }
  static const Phigs& chain() { return *chain_; }

 private:
  static Phigs* chain_;
};
Phigs* DeepChain::chain_ = nullptr;

TEST_F(DeepChain, TraversesToItsLeafWithoutRecursion) {
  Counter counter;
  Traverser(chain().store()).traverse(S(1), counter);
  EXPECT_EQ(counter.primitives, 1);
  EXPECT_EQ(counter.executes, depth - 1);
  EXPECT_EQ(counter.returns, depth - 1);
  EXPECT_EQ(counter.deepest, depth - 1);
  EXPECT_EQ(counter.lastComposite, translate3(Vector3(1, 2, 3)));
}

TEST(DepthAndSize, AChainOneHundredThousandStructuresDeepSurvivesArchiveAndRetrieve) {
  constexpr int depth = 100'000 / sizeDivisor;
  Phigs phigs;
  buildChain(phigs, depth);
  Phigs retrieved;
  archiveAndRetrieve(phigs, retrieved);
  EXPECT_EQ(contents(retrieved), contents(phigs));
  Counter counter;
  Traverser(retrieved.store()).traverse(S(1), counter);
  EXPECT_EQ(counter.deepest, depth - 1);
}

TEST_F(DeepChain, PathInquiriesDoNotRecurse) {
  const auto down = chain().inquirePathsToDescendants(S(1), PathOrder::TopFirst, 0);
  ASSERT_EQ(down.error, ErrorCode::None);
  ASSERT_EQ(down.value.size(), 1u);
  EXPECT_EQ(down.value[0].size(), static_cast<std::size_t>(depth));
  const auto up = chain().inquirePathsToAncestors(S(depth), PathOrder::BottomFirst, 2);
  ASSERT_EQ(up.error, ErrorCode::None);
  ASSERT_EQ(up.value.size(), 1u);
  EXPECT_EQ(up.value[0], (Path{{S(depth - 1), 1}, {S(depth), 0}}));
}

TEST(DepthAndSize, AStructureOfOneMillionElementsTraversesEveryElement) {
  constexpr int count = 1'000'000 / sizeDivisor;
  Phigs phigs;
  phigs.openStructure(S(1));
  for (int i = 0; i < 1000; ++i) {
    if (i % 1000 == 999)
      phigs.polymarker3({Point3(i, 0, 0)});
    else
      phigs.setPolylineColourIndex(i % 7);
  }
  // Doubling by copying the structure into itself, then cut to `count` elements.
  while (phigs.store().find(S(1))->size() < static_cast<std::size_t>(count)) phigs.copyAllElementsFromStructure(S(1));
  phigs.deleteElementRange(count + 1, 2 * count);
  phigs.closeStructure();
  ASSERT_EQ(phigs.store().find(S(1))->size(), static_cast<std::size_t>(count));
  Counter counter;
  Traverser(phigs.store()).traverse(S(1), counter);
  EXPECT_EQ(counter.primitives, count / 1000);
  EXPECT_EQ(counter.elements, count - count / 1000);
}

TEST(DepthAndSize, AStructureOfOneMillionElementsSurvivesAnArchiveFileAndRetrieve) {
  // 10^6 elements make a 25 MB archive (programs are capped at 64 MiB): written atomically,
  // sealed, opened (seal and checksum verified), run and retrieved into a session that already
  // holds another structure.
  constexpr int count = 1'000'000 / sizeDivisor;
  Phigs phigs;
  phigs.openStructure(S(1));
  for (int i = 0; i < count; ++i) {
    if (i % 3 == 0)
      phigs.label(i);
    else
      phigs.setPolylineColourIndex(i % 7);
  }
  phigs.closeStructure();
  const std::string path =
      (std::filesystem::temp_directory_path() / ("phigs_million_" + std::to_string(::getpid()) + ".phs")).string();
  ASSERT_EQ(script::writeArchiveFile(path, phigs), "");
  Phigs retrieved;
  std::ostringstream out, diagnostics;
  {
    script::Interpreter interpreter(retrieved, {}, {}, out, diagnostics);
    const script::SourceFile program{"retrieve.phs",
                                     "OPEN STRUCTURE (2)\nLABEL (2)\nCLOSE STRUCTURE\n"
                                     "OPEN ARCHIVE FILE (1, " +
                                         script::quoted(path) +
                                         ")\n"
                                         "RETRIEVE ALL STRUCTURES (1)\nCLOSE ARCHIVE FILE (1)\n"};
    interpreter.run(script::parse(program));
  }
  std::filesystem::remove(path);
  EXPECT_EQ(diagnostics.str(), "");
  ASSERT_TRUE(retrieved.store().exists(S(1)));
  EXPECT_EQ(retrieved.store().find(S(1))->elements(), phigs.store().find(S(1))->elements());
  EXPECT_EQ(retrieved.store().find(S(2))->size(), 1u);
}

// ---------------------------------------------------------------- cycles

namespace {

/// 1 → 2 → 3, and 4 (unrelated) open for editing when `openId` names it.
struct CycleFixture {
  Phigs phigs;
  std::vector<std::pair<ErrorCode, std::string>> errors;

  CycleFixture() {
    phigs.setErrorHandler([this](ErrorCode code, std::string_view fn) { errors.emplace_back(code, std::string(fn)); });
    phigs.openStructure(S(1));
    phigs.executeStructure(S(2));
    phigs.closeStructure();
    phigs.openStructure(S(2));
    phigs.label(7);
    phigs.executeStructure(S(3));
    phigs.closeStructure();
  }

  /// Runs `call`, expecting error -100 from `function` and no change at all.
  void expectRefused(const std::function<ErrorCode()>& call, const std::string& function) {
    const auto before = contents(phigs);
    const auto open = phigs.inquireOpenStructure();
    const auto ep = phigs.inquireElementPointer();
    EXPECT_EQ(call(), ErrorCode::NetworkWouldBeCyclic);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0], std::make_pair(ErrorCode::NetworkWouldBeCyclic, function));
    EXPECT_EQ(contents(phigs), before);
    EXPECT_EQ(phigs.inquireOpenStructure(), open);
    EXPECT_EQ(phigs.inquireElementPointer().value, ep.value);
    Counter counter;  // and traversal still terminates
    Traverser(phigs.store()).traverse(S(1), counter);
    EXPECT_EQ(counter.executes, 2);
  }
};

}  // namespace

TEST(Cycles, ExecuteStructureOfAnAncestorIsRefused) {
  CycleFixture f;
  f.phigs.openStructure(S(3));
  f.expectRefused([&] { return f.phigs.executeStructure(S(1)); }, "EXECUTE STRUCTURE");
}

TEST(Cycles, ExecuteStructureOfItselfIsRefused) {
  CycleFixture f;
  f.phigs.openStructure(S(2));
  f.phigs.setElementPointer(1);
  f.expectRefused([&] { return f.phigs.executeStructure(S(2)); }, "EXECUTE STRUCTURE");
}

TEST(Cycles, ExecuteStructureInReplaceModeIsRefusedAndKeepsTheReplacedElement) {
  CycleFixture f;
  f.phigs.setEditMode(EditMode::Replace);
  f.phigs.openStructure(S(3));
  f.phigs.label(1);  // EP = 0: inserted, even in REPLACE mode
  f.errors.clear();
  f.expectRefused([&] { return f.phigs.executeStructure(S(2)); }, "EXECUTE STRUCTURE");
}

TEST(Cycles, CopyAllElementsThatWouldExecuteAnAncestorIsRefused) {
  CycleFixture f;
  f.phigs.openStructure(S(3));  // copying 2's EXECUTE 3 into 3 would make 3 execute itself
  f.expectRefused([&] { return f.phigs.copyAllElementsFromStructure(S(2)); }, "COPY ALL ELEMENTS FROM STRUCTURE");
}

TEST(Cycles, ChangeStructureReferencesOntoAnAncestorIsRefused) {
  CycleFixture f;  // redirecting 2's reference to 3 onto 1 would make 2 → 1 → 2
  f.expectRefused([&] { return f.phigs.changeStructureReferences(S(3), S(1)); }, "CHANGE STRUCTURE REFERENCES");
}

TEST(Cycles, ChangeStructureIdentifierGivingADescendantItsParentsContentsIsRefused) {
  CycleFixture f;  // 3 receiving 2's contents (EXECUTE 3) would execute itself
  f.expectRefused([&] { return f.phigs.changeStructureIdentifier(S(2), S(3)); }, "CHANGE STRUCTURE IDENTIFIER");
}

TEST(Cycles, ChangeStructureIdentifierAndReferencesClosingACycleIsRefused) {
  CycleFixture f;  // 3 receiving 1's contents (EXECUTE 2) would make 2 → 3 → 2
  f.expectRefused([&] { return f.phigs.changeStructureIdentifierAndReferences(S(1), S(3)); },
                  "CHANGE STRUCTURE IDENTIFIER AND REFERENCES");
}

TEST(Cycles, TheDocumentedErrorIsMinus100WithItsIsoStyleText) {
  EXPECT_EQ(describe(ErrorCode::NetworkWouldBeCyclic),
            "-100: Ignoring function, the structure network would become cyclic (a structure would "
            "execute itself or one of its ancestors)");
}

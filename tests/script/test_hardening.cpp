// No input may crash or hang the parser and interpreter: junk, deep nesting, huge inputs,
// unbounded loops, a million nested structures. Big inputs are generated here, bounded.
#include "script_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>

using namespace phigs;
using namespace phigs::script;
using phigs::script::test::ScriptRun;

namespace {

/// Runs `text` in symbolic mode; true if it ran, false if it raised a ScriptError.
bool runs(const std::string& text) {
  ScriptOptions options;
  options.symbolic = true;
  options.maxLoopIterations = 100000;
  try {
    ScriptRun run(options);
    run(text);
    return true;
  } catch (const ScriptError& e) {
    EXPECT_FALSE(e.diagnostic().empty());
    return false;
  }
}

/// Deterministic pseudo-random bytes (no std::random_device: reproducible failures).
std::string junk(std::uint32_t seed, std::size_t size, bool printable) {
  std::string out(size, '\0');
  for (char& c : out) {
    seed = seed * 1664525u + 1013904223u;
    const auto byte = static_cast<unsigned char>(seed >> 24);
    static constexpr std::string_view alphabet = " ()[],;*/+-=\"\n0123456789.eEabcdXYZ_";
    c = printable ? alphabet[byte % alphabet.size()] : static_cast<char>(byte);
  }
  return out;
}

}  // namespace

TEST(Hardening, BinaryJunkIsRejectedWithADiagnostic) {
  for (std::uint32_t seed = 1; seed <= 200; ++seed) EXPECT_FALSE(runs(junk(seed, 512, false))) << seed;
}

TEST(Hardening, TokenSoupNeverCrashes) {
  int ran = 0;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) ran += runs(junk(seed, 300, true)) ? 1 : 0;
  EXPECT_LT(ran, 300);  // the soup is overwhelmingly not a program
}

TEST(Hardening, LongOperatorChainsAreBoundedNotRecursive) {
  std::string chain = "MATRIX M = SCALE 3 (1";
  for (int i = 0; i < 100000; ++i) chain += "+1";
  chain += ", 1, 1)\n";
  EXPECT_FALSE(runs(chain));
  EXPECT_FALSE(runs("MATRIX M = SCALE 3 (" + std::string(100000, '-') + "1, 1, 1)\n"));
  std::string product = "MATRIX M = A";
  for (int i = 0; i < 100000; ++i) product += " * A";
  EXPECT_FALSE(runs(product + "\n"));
}

TEST(Hardening, DeeplyNestedForLoopsAreBounded) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "FOR i = 1 TO 1\n";
  EXPECT_FALSE(runs(text));
}

TEST(Hardening, WideButShallowInputIsFine) {
  std::string points = "OPEN STRUCTURE (1)\nPOLYLINE 3 (";
  for (int i = 0; i < 50000; ++i) points += (i ? ", " : "") + std::string("(1, 2, 3)");
  EXPECT_TRUE(runs(points + ")\n"));
}

TEST(Hardening, NanAndInfinityCannotReachTheStore) {
  EXPECT_FALSE(runs("OPEN STRUCTURE (1)\nPOLYLINE 3 ((1e308 * 1e308, 0, 0))\n"));
  EXPECT_FALSE(runs("OPEN STRUCTURE (1)\nSET CHARACTER HEIGHT (0 / 0)\n"));
  EXPECT_FALSE(runs("OPEN STRUCTURE (1)\nLABEL (nan)\n"));
  EXPECT_FALSE(runs("OPEN STRUCTURE (1)\nLABEL (inf)\n"));
}

#if defined(__SANITIZE_ADDRESS__)
// Sanitizers check memory safety, which the iterative paths show at any depth; a million
// levels would take minutes there (the store's allocations dominate).
constexpr int nestedDepth = 200000;
#else
constexpr int nestedDepth = 1000000;
#endif

TEST(Hardening, AMillionNestedStructuresBuildAndTraverseWithoutRecursion) {
  constexpr int depth = nestedDepth;
  ScriptOptions options;
  options.maxLoopIterations = depth;
  ScriptRun run(options);
  run("FOR i = 1 TO " + std::to_string(depth) +
      "\nOPEN STRUCTURE (i)\nEXECUTE STRUCTURE (i + 1)\nCLOSE STRUCTURE\nEND FOR\n");
  EXPECT_EQ(run.phigs.store().structureCount(), static_cast<std::size_t>(depth) + 1);
  struct Deepest : TraversalObserver {
    int deepest = 0;
    void execute(const TraversalContext& at, StructureId, const TraversalState&) override {
      deepest = std::max(deepest, at.depth);
    }
  } observer;
  Traverser(run.phigs.store()).traverse(StructureId{1}, observer);
  EXPECT_EQ(observer.deepest, depth - 1);
}

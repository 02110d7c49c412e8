// Feeds every checked-in fuzz corpus input through the fuzz property, so the corpus of
// malformed programs runs in every CTest run (and under the sanitizer build in CI).
#include "fuzz_one_input.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryInputRunsArchivesAndRetrievesWithoutCrashing) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  const fs::path corpus = fs::path(root ? root : ".") / "tests" / "fuzz" / "corpus";
  ASSERT_TRUE(fs::is_directory(corpus)) << corpus;
  std::size_t inputs = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().filename().string());
    phigs::fuzz::fuzzOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
    ++inputs;
  }
  EXPECT_GE(inputs, 20u);
  EXPECT_FALSE(fs::exists("fuzz.phs"));  // archive_statements.phs: the harness writes no files
}

TEST(FuzzCorpus, MalformedInputsAreRejectedAndShippedProgramsAreNot) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  const fs::path base = fs::path(root ? root : ".");
  bool rejected = false;
  for (const auto& entry : fs::directory_iterator(base / "tests" / "fuzz" / "corpus")) {
    if (entry.path().filename().string().rfind("bad_", 0) != 0) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    phigs::fuzz::runProgram("x", std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), rejected);
    EXPECT_TRUE(rejected) << entry.path().filename();
  }
  std::ifstream in(base / "structures" / "human_body.phs", std::ios::binary);
  phigs::fuzz::runProgram("x", std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), rejected);
  EXPECT_FALSE(rejected);
}

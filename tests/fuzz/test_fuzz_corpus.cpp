// Feeds every checked-in fuzz corpus input through the fuzz property, so the corpus of
// malformed programs runs in every CTest run (and under the sanitizer build in CI).
#include "fuzz_archive_input.hpp"
#include "fuzz_one_input.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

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
    phigs::fuzz::runProgram("x", std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()),
                            rejected);
    EXPECT_TRUE(rejected) << entry.path().filename();
  }
  std::ifstream in(base / "structures" / "human_body.phs", std::ios::binary);
  phigs::fuzz::runProgram("x", std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()),
                          rejected);
  EXPECT_FALSE(rejected);
}

TEST(FuzzCorpus, EveryInputReadAsAForgedArchiveIsRefusedOrAcceptedAndWritesNothing) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  const fs::path corpus = fs::path(root ? root : ".") / "tests" / "fuzz" / "corpus";
  const fs::path scratch = fs::temp_directory_path() / ("phigs_fuzz_archive_corpus_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const fs::path before = fs::current_path();
  fs::current_path(scratch);  // the harness checks that the working directory stays empty
  std::size_t accepted = 0, inputs = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().filename().string());
    accepted += phigs::fuzz::readArchiveInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
    ++inputs;
  }
  const std::string body = "OPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\n";
  EXPECT_TRUE(phigs::fuzz::readArchiveInput(reinterpret_cast<const std::uint8_t*>(body.data()), body.size()));
  fs::current_path(before);
  fs::remove_all(scratch);
  EXPECT_GE(inputs, 20u);
  // archive_statements.phs opens archive files: as an archive body it is refused.
  EXPECT_LT(accepted, inputs);
}

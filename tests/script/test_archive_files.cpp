// Archive files as shared files: the lock a session holds from OPEN to CLOSE ARCHIVE FILE, one
// file under two identifiers, and the size limit on what ARCHIVE may write.
#include "script_test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using phigs::script::test::ArchiveDir;
using phigs::script::test::ScriptRun;
namespace fs = std::filesystem;

namespace {

std::string open(int id, const std::string& path) {
  return "OPEN ARCHIVE FILE (" + std::to_string(id) + ", \"" + path + "\")\n";
}

std::string cannotOpen(int line, const std::string& detail) {
  return "test.phs:" + std::to_string(line) +
         ":1: error 400 in OPEN ARCHIVE FILE: Ignoring function, the archive file cannot be opened\n  " + detail + "\n";
}

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(ArchiveLocks, ASecondSessionInTheSameProcessIsRefusedUntilTheFirstCloses) {
  ArchiveDir d;
  const std::string path = d.path();
  const std::string locked = "'" + path + "': locked by another process/session (it holds '" + path + ".lock')";
  ScriptRun first;
  first(open(1, path) + "OPEN STRUCTURE (5)\nCLOSE STRUCTURE\nARCHIVE ALL STRUCTURES (1)\n");
  ASSERT_EQ(first.err.str(), "");
  EXPECT_TRUE(fs::exists(path + ".lock"));
  {
    // The ARCHIVE renamed a new file over the path: the lock is on the lock file, so it holds.
    ScriptRun second;
    second(open(1, path) + "RETRIEVE STRUCTURE IDENTIFIERS (1)\n");
    EXPECT_EQ(second.err.str(), cannotOpen(1, locked) +
                                    "test.phs:2:1: error 7 in RETRIEVE STRUCTURE IDENTIFIERS: Ignoring function, "
                                    "function requires state (PHOP, *, *, AROP)\n");
    first("CLOSE ARCHIVE FILE (1)\n");
    EXPECT_FALSE(fs::exists(path + ".lock"));  // created by the first session, removed on close
    second.err.str("");
    second(open(1, path) + "RETRIEVE STRUCTURE IDENTIFIERS (1)\n");
    EXPECT_EQ(second.err.str(), "");
    EXPECT_EQ(second.out.str(), "ARCHIVE 1 STRUCTURE IDENTIFIERS: 5\n");
    EXPECT_TRUE(fs::exists(path + ".lock"));
  }
  EXPECT_FALSE(fs::exists(path + ".lock"));  // the end of a session closes its archives
  EXPECT_EQ(std::distance(fs::directory_iterator(d.dir), fs::directory_iterator()), 1);
}

TEST(ArchiveLocks, TheSameFileUnderTwoIdentifiersIsRefused) {
  ArchiveDir d;
  fs::create_symlink("a.phs", d.dir / "link.phs");
  ScriptRun run;
  run(open(1, d.path()) + open(2, (d.dir / "." / "a.phs").string()) + open(3, d.path("link.phs")) +
      open(4, d.path("b.phs")) + "INQUIRE ARCHIVE FILES\n");
  EXPECT_EQ(run.err.str(),
            cannotOpen(2, "'" + (d.dir / "." / "a.phs").string() + "' is already open as archive 1 (the same file)") +
                cannotOpen(3, "'" + d.path("link.phs") + "' is already open as archive 1 (the same file)"));
  EXPECT_EQ(run.out.str(), "ARCHIVE FILES: (1, \"" + d.path() + "\") (4, \"" + d.path("b.phs") + "\")\n");
}

TEST(ArchiveLimits, AnArchiveLargerThanTheReaderLimitIsNotWrittenAndNothingChanges) {
  ArchiveDir d;
  ScriptRun run;
  run(open(1, d.path()));
  const std::string empty = contents(d.path());
  // 1100 TEXT elements of 64 KiB: some 70 MiB of archive, over the 64 MiB OPEN ARCHIVE FILE reads.
  run("OPEN STRUCTURE (1)\nFOR i = 1 TO 1100\nTEXT ((0, 0), \"" + std::string(65536, 'x') +
      "\")\nEND FOR\nCLOSE STRUCTURE\nARCHIVE ALL STRUCTURES (1)\nRETRIEVE STRUCTURE IDENTIFIERS (1)\n");
  EXPECT_EQ(run.err.str(),
            "test.phs:6:1: error 400 in ARCHIVE ALL STRUCTURES: Ignoring function, the archive file cannot be "
            "opened\n  cannot write '" +
                d.path() +
                "': it would be larger than the limit of 64 MiB of "
                "files phigs reads back; nothing was written\n");
  EXPECT_EQ(run.out.str(), "ARCHIVE 1 STRUCTURE IDENTIFIERS:\n");
  EXPECT_EQ(contents(d.path()), empty);
  EXPECT_EQ(std::distance(fs::directory_iterator(d.dir), fs::directory_iterator()), 2);  // a.phs and its lock
}

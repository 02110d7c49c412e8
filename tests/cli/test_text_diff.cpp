// The line diff `phigs check` prints.
#include <phigs/cli/text_diff.hpp>

#include <gtest/gtest.h>

using phigs::cli::unifiedDiff;

TEST(TextDiff, EqualTextsHaveNoDiff) { EXPECT_EQ(unifiedDiff("a\nb\n", "a\nb\n"), ""); }

TEST(TextDiff, ChangedLineShowsBothVersionsWithContext) {
  EXPECT_EQ(unifiedDiff("1\n2\n3\n4\n5\n6\n", "1\n2\n3\nfour\n5\n6\n"), "@@ line 2 @@\n 2\n 3\n-4\n+four\n 5\n 6\n");
}

TEST(TextDiff, InsertionsAndDeletions) {
  EXPECT_EQ(unifiedDiff("a\nb\n", "a\nx\nb\n"), "@@ line 1 @@\n a\n+x\n b\n");
  EXPECT_EQ(unifiedDiff("a\nb\nc\n", "a\nc\n"), "@@ line 1 @@\n a\n-b\n c\n");
}

TEST(TextDiff, DistantChangesGetSeparateHunks) {
  const std::string diff = unifiedDiff("1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n", "x\n2\n3\n4\n5\n6\n7\n8\n9\ny\n");
  EXPECT_EQ(diff, "@@ line 1 @@\n-1\n+x\n 2\n 3\n@@ line 8 @@\n 8\n 9\n-10\n+y\n");
}

TEST(TextDiff, MissingFinalNewlineIsVisible) {
  EXPECT_EQ(unifiedDiff("a\n", "a"), "@@ line 1 @@\n-a\n+a  (no newline at end)\n");
}

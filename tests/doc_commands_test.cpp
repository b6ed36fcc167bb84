// The doc test's rules (docs/conventions.md, "Commands in the docs") on small pages written here:
// which lines are commands, what output is compared, what a directive does, which command draws
// a figure.
#include "doc_commands.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lookout::test {
namespace {

TEST(DocCommands, ShellBlockLinesAreCommandsAndCommentsAreNot) {
  const auto c = extractCommands("p.md",
                                 "text\n```sh\n# a comment\nbuild/lookout explain   # why\n\n"
                                 "build/lookout render \\\n  --size 8x8\n```\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].text, "build/lookout explain   # why");
  EXPECT_EQ(c[0].line, 4u);
  EXPECT_EQ(c[1].text, "build/lookout render  --size 8x8");
  EXPECT_EQ(c[1].line, 6u);
  EXPECT_TRUE(c[0].shown.empty());
}

TEST(DocCommands, DollarLinesInOtherBlocksAreCommandsWithTheirOutput) {
  const auto c = extractCommands("p.md",
                                 "```\n$ build/lookout explain\n   Out^ = (1, 2)\n...\n"
                                 "$ build/lookout devices\n* llvmpipe\n\n```\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].text, "build/lookout explain");
  EXPECT_EQ(c[0].shown, (std::vector<std::string>{"Out^ = (1, 2)", "..."}));
  EXPECT_EQ(c[1].shown, (std::vector<std::string>{"* llvmpipe"}));
}

TEST(DocCommands, CodeExcerptsAndTablesAreNotCommands) {
  EXPECT_TRUE(extractCommands("p.md", "```cpp\nint x = 1;\n```\n```\nlookout render [opts]\n```\n")
                  .empty());
  EXPECT_TRUE(extractCommands("p.md", "`build/lookout explain` in prose\n").empty());
}

TEST(DocCommands, DirectivesApplyToTheNextBlockOnly) {
  const auto c =
      extractCommands("p.md",
                      "<!-- doc-test: skip takes an hour -->\n```sh\nbuild/lookout bench\n"
                      "```\n<!-- doc-test: compare points objects -->\n```\n$ a\n```\n"
                      "```sh\nb\n```\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].skipReason, "takes an hour");
  EXPECT_EQ(c[1].skipReason, "");
  EXPECT_EQ(c[1].compareWords, (std::vector<std::string>{"points", "objects"}));
  EXPECT_TRUE(c[2].compareWords.empty());
  EXPECT_EQ(c[2].skipReason, "");
}

TEST(DocCommands, ADirectiveThatIsNotUnderstoodIsAnError) {
  EXPECT_THROW(extractCommands("p.md", "<!-- doc-test: skip -->\n```sh\na\n```\n"),
               std::runtime_error);
  EXPECT_THROW(extractCommands("p.md", "<!-- doc-test: skipp x -->\n```sh\na\n```\n"),
               std::runtime_error);
  EXPECT_THROW(extractCommands("p.md", "<!-- doc-test: skip x -->\nprose\n```sh\na\n```\n"),
               std::runtime_error);
  EXPECT_THROW(extractCommands("p.md", "<!-- doc-test: compare -->\n```\n$ a\n```\n"),
               std::runtime_error);
  EXPECT_THROW(extractCommands("p.md", "text\n<!-- doc-test: skip x -->\n"), std::runtime_error);
}

TEST(DocCommands, TimesAreMaskedAndSpacesCollapsed) {
  EXPECT_EQ(normalizeLine("time    scene 61.3 ms  png 29.5ms"), "time scene <time> png <time>");
  EXPECT_EQ(normalizeLine("wrote   a.png (8x8) in 375 ms"), "wrote a.png (8x8) in <time>");
  EXPECT_EQ(normalizeLine("4.44 frames/s, 3.31e8 points/s, 2 s"), "<time>, <time>, <time>");
  // Counts are kept, a unit must be a whole word, and a version number is not a time.
  EXPECT_EQ(normalizeLine("6512 segments, 6528 compute invocations"),
            "6512 segments, 6528 compute invocations");
  EXPECT_EQ(normalizeLine("LLVM 15.0.6 s"), "LLVM 15.0.6 s");
}

TEST(DocCommands, ShownLinesMustAppearInOrder) {
  DocCommand c;
  c.shown = {"points  10 in, 4 kept", "...", "time 5 ms"};
  EXPECT_EQ(compareShown(c, "camera x\npoints 10 in,  4 kept\ntime 7.2 ms\n"), "");
  EXPECT_NE(compareShown(c, "points 10 in, 5 kept\ntime 7.2 ms\n"), "");
  EXPECT_NE(compareShown(c, "time 7.2 ms\npoints 10 in, 4 kept\n"), "");  // out of order
  c.shown = {"points 10 in, 4 ..."};
  EXPECT_EQ(compareShown(c, "points 10 in, 4 kept, 6 culled\n"), "");
  EXPECT_NE(compareShown(c, "points 10 in, 5 kept, 5 culled\n"), "");
  c.shown = {"points  10 in, 4 kept", "...", "time 5 ms"};
  c.compareWords = {"time"};
  EXPECT_EQ(compareShown(c, "points 10 in, 5 kept\ntime 1 s\n"), "");
  EXPECT_NE(compareShown(c, "points 10 in, 5 kept\n"), "");
}

TEST(DocCommands, AnExcerptIsCheckedAgainstItsFileNotRun) {
  const auto c = extractCommands(
      "p.md", "<!-- doc-test: excerpt host/a.cpp -->\n```cpp\nint f() {\n...\n```\n");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].excerptOf, "host/a.cpp");
  EXPECT_EQ(c[0].text, "");
  EXPECT_EQ(compareShown(c[0], "// a\nint  f() {\n  return 1;\n}\n"), "");
  EXPECT_NE(compareShown(c[0], "int g() {\n"), "");
}

TEST(DocCommands, AFigureIsAnOutUnderDocs) {
  EXPECT_EQ(figureOf("build/lookout render --size 8x8 --out docs/grid.png"), "docs/grid.png");
  EXPECT_EQ(figureOf("build/lookout render --out grid.png"), "");
  EXPECT_EQ(figureOf("build/lookout render --out docs/examples/a.png"), "");
  EXPECT_EQ(figureOf("build/lookout cull --points x --out docs/kept.csv"), "");
}

}  // namespace
}  // namespace lookout::test

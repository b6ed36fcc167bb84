// Docs that run (docs/conventions.md, "Commands in the docs"): every shell command of README.md
// and docs/*.md, run in page order in a scratch directory laid out as the repository root, must
// exit 0; the output a page shows after a command must appear in what it printed; and a command
// that writes a figure (`--out docs/NAME.png`) must draw the committed docs/NAME.png again, within
// the golden images' tolerance. So a stale figure, a moved example file or a drifted excerpt fails.
#include "doc_commands.h"
#include "io/png_write.h"
#include "support/files.h"
#include "support/image_compare.h"
#include "support/run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = LOOKOUT_SOURCE_DIR;

// The golden images' tolerance (golden_test.cpp: 2 levels, 24 of 128x128 pixels) with the pixel
// budget as the same share of the figure.
constexpr int kFigureLevels = 2;
constexpr double kFigurePixelShare = 24.0 / (128 * 128);

std::vector<DocCommand> commandsOf(const std::string& page) {
  return extractCommands(page, readText(kSource / page));
}

// The repository root as the docs see it after scripts/run: the example inputs, build/lookout
// (the binary under test), build/python (the module) and a scripts/run that runs it; nothing else,
// so a command that reads a file the repository does not ship fails.
fs::path scratchRoot(const std::string& page) {
  std::string name = page;
  std::replace(name.begin(), name.end(), '/', '_');
  const fs::path dir = fs::path(LOOKOUT_TEST_OUT) / "docs" / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "build");
  fs::create_directories(dir / "scripts");
  fs::create_directories(dir / "docs");
  fs::copy(kSource / "docs" / "examples", dir / "docs" / "examples", fs::copy_options::recursive);
  fs::create_symlink(LOOKOUT_BINARY, dir / "build" / "lookout");
  // The Python module where README says it is (PYTHONPATH=build/python), when it was built.
  if (fs::exists(LOOKOUT_PYTHON_DIR))
    fs::create_symlink(LOOKOUT_PYTHON_DIR, dir / "build" / "python");
  std::ofstream run(dir / "scripts" / "run");
  run << "#!/bin/sh\n# The doc test's scripts/run: setup and the build are done; run lookout.\n"
      << "exec " << shellQuote(LOOKOUT_BINARY) << " \"$@\"\n";
  run.close();
  fs::permissions(dir / "scripts" / "run", fs::perms::owner_all, fs::perm_options::add);
  return dir;
}

// "" when the figure the command wrote matches the committed one, else why not.
std::string checkFigure(const std::string& figure, const fs::path& root) {
  const fs::path drawn = root / figure;
  if (!fs::exists(drawn)) return "it did not write " + figure;
  const io::PngImage actual = io::readPng(drawn.string());
  const io::PngImage committed = io::readPng((kSource / figure).string());
  const uint64_t budget =
      uint64_t(kFigurePixelShare * double(uint64_t(committed.width) * committed.height));
  const CompareResult r = compare(actual, committed, kFigureLevels, budget);
  if (r.passed) return "";
  if (r.sameSize)
    writeDiff((root / (figure + "-diff.png")).string(), actual, committed, kFigureLevels);
  return figure + " differs from the committed figure: " + describe(r, kFigureLevels, budget) +
         " (drawn: " + drawn.string() + "; scripts/figures draws them all again)";
}

class DocPage : public ::testing::TestWithParam<std::string> {};

TEST_P(DocPage, EveryCommandRunsAsWritten) {
  const std::string page = GetParam();
  const fs::path root = scratchRoot(page);
  for (const DocCommand& c : commandsOf(page)) {
    const std::string where = page + ":" + std::to_string(c.line) + ": ";
    if (!c.excerptOf.empty()) {
      ASSERT_TRUE(fs::exists(kSource / c.excerptOf)) << where << "no file " << c.excerptOf;
      EXPECT_EQ(compareShown(c, readText(kSource / c.excerptOf)), "")
          << where << "the excerpt has drifted from " << c.excerptOf;
      continue;
    }
    if (!c.skipReason.empty()) {
      std::cout << where << "not run (" << c.skipReason << "): " << c.text << "\n";
      continue;
    }
#ifdef LOOKOUT_SANITIZE
    // A Python not built with ASan cannot load the sanitizer build's module (the ASan runtime
    // must come first); the plain build runs these commands and compares their output.
    if (c.text.find("python3") != std::string::npos) {
      std::cout << where
                << "not run in the sanitizer build (Python cannot load an ASan module): " << c.text
                << "\n";
      continue;
    }
#endif
    std::cout << where << c.text << std::endl;
    const CommandResult r = runShell(c.text, root);
    ASSERT_EQ(r.exitCode, 0) << where << c.text << "\n" << r.out;
    const std::string shown = compareShown(c, r.out);
    EXPECT_EQ(shown, "") << where << c.text << "\n" << r.out;
    if (!c.figure.empty()) {
      EXPECT_EQ(checkFigure(c.figure, root), "") << where << c.text;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Docs, DocPage, ::testing::ValuesIn(docPages(kSource)),
                         [](const ::testing::TestParamInfo<std::string>& page) {
                           std::string name = page.param;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// Every picture under docs/ is drawn by a command beside it, so scripts/figures can draw it
// again and the test above compares it.
TEST(DocFigures, EveryPictureInDocsHasItsCommand) {
  std::set<std::string> drawn;
  for (const std::string& page : docPages(kSource)) {
    for (const DocCommand& c : commandsOf(page)) {
      if (c.figure.empty()) continue;
      EXPECT_EQ(c.skipReason, "") << c.figure << " is drawn by a command that is not run";
      drawn.insert(c.figure);
    }
  }
  for (const auto& e : fs::directory_iterator(kSource / "docs"))
    if (e.path().extension() == ".png") {
      const std::string figure = "docs/" + e.path().filename().string();
      EXPECT_TRUE(drawn.count(figure)) << figure << " has no command with --out " << figure;
    }
}

}  // namespace
}  // namespace lookout::test

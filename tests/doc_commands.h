// The commands written in the docs (README.md, docs/*.md), found by the rules of
// docs/conventions.md ("Commands in the docs"): what the doc test runs, what it compares, and
// which figure a command draws. Used by docs_test and by the doc_commands tool (scripts/figures).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lookout::test {

struct DocCommand {
  std::string page;                       // the page's path, as given to extractCommands
  std::size_t line = 0;                   // 1-based line of the command in the page
  std::string text;                       // as the shell gets it (`\` continuations joined)
  std::vector<std::string> shown;         // the output lines shown after a `$ ` command
  std::vector<std::string> compareWords;  // <!-- doc-test: compare W... -->; empty: every line
  std::string skipReason;                 // <!-- doc-test: skip REASON -->; "" means it runs
  std::string figure;                     // "docs/NAME.png" when it writes a figure, else ""
  // <!-- doc-test: excerpt PATH -->: not a command but a code excerpt; `shown` holds its lines,
  // which must appear in PATH (from the repository root) in order. `text` is empty.
  std::string excerptOf;
};

// Every command of one page, in page order. Throws std::runtime_error naming page:line for a
// directive that is not understood or a skip without a reason, so a typo cannot hide a command.
std::vector<DocCommand> extractCommands(const std::string& page, std::string_view markdown);

// A line as compared: runs of spaces and tabs made one space, the ends trimmed, and every
// duration (a number followed by ms, s or us, or by frames/s or points/s) replaced by "<time>".
std::string normalizeLine(std::string_view line);

// "" when the command's compared shown lines appear, normalized, as whole lines of `output`,
// each after the one before (an excerpt in order); else one line naming the first one missing.
// A shown line that is just "..." stands for lines left out and is not compared; one that ends
// in " ..." matches a line that starts with the rest.
std::string compareShown(const DocCommand& command, std::string_view output);

// "docs/NAME.png" when `command` has `--out docs/NAME.png` (a figure of the docs), else "".
std::string figureOf(std::string_view command);

// The pages of the docs below the repository root `root`: README.md, then docs/*.md by name, as
// paths from the root.
std::vector<std::string> docPages(const std::filesystem::path& root);

}  // namespace lookout::test

// The prose of the docs as the doc test checks it (docs/conventions.md, "Names in the docs"):
// the inline `code` spans outside fenced blocks, what each names (a function, a file, an option,
// a test), the relative links, and the sentences that state an exit code. Pure text work; the
// checks against the repository and the binary are in docs_prose_test.cpp.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lookout::test {

struct ProseSpan {
  std::size_t line = 0;  // 1-based line of the page the span starts on
  std::string text;      // between the backticks, trimmed
};

// One sentence of prose, with its code spans in order: split at ". ", "; " and paragraph ends
// (a blank line, a fenced block, a comment), never inside a code span.
struct ProseSentence {
  std::size_t line = 0;
  std::string text;  // the sentence, code spans included with their backticks
  std::vector<ProseSpan> spans;
};

// Every sentence of the page outside fenced blocks and HTML comments, in page order. Table rows
// are sentences of their own.
std::vector<ProseSentence> proseSentences(std::string_view markdown);

// The relative link targets of the page's prose (`[text](target)`, the #anchor dropped), each
// with its line; http(s), mailto and bare #anchors are left out.
std::vector<ProseSpan> relativeLinks(std::string_view markdown);

enum class SpanKind {
  Function,  // `name(...)`, `ns::name()`: a function of host/ or shaders/
  Name,      // `Type::member`, `camelCaseName`: an identifier of host/, shaders/ or tests/
  Test,      // `Suite.Name` or `Suite.*`: a test of tests/
  Path,      // `host/...`, `docs/x.md`, `tests/gpu_*`, `raster.cpp`: a file of the repository
  Command,   // `lookout SUB ...`, `explain --json`: a subcommand, with its options
  Option,    // `--name ...`: an option some subcommand's --help lists
  Other,     // anything else (formulas, values, output): not checked
};

struct SpanMeaning {
  SpanKind kind = SpanKind::Other;
  std::vector<std::string> names;  // Function/Name: identifiers; Test: {suite, name}; Path: {path}
  std::string subcommand;          // Command: the subcommand ("" for bare `lookout`)
  std::vector<std::string> options;  // Command/Option: every --word in the span
};

// What a span names. `subcommands` are lookout's subcommand names (from `lookout --help`).
SpanMeaning classifySpan(const std::string& span, const std::vector<std::string>& subcommands);

// The exit codes a sentence states ("exits 64", "exit 2", "(exit 3)"), in order.
std::vector<int> statedExitCodes(const std::string& sentence);

// Every `--option` word a `--help` text lists.
std::vector<std::string> helpOptions(std::string_view help);

// The subcommand names of `lookout --help`'s SUBCOMMANDS section.
std::vector<std::string> helpSubcommands(std::string_view help);

}  // namespace lookout::test

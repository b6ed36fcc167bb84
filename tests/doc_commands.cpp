#include "doc_commands.h"

#include <algorithm>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace lookout::test {
namespace {

constexpr std::string_view kDirective = "<!-- doc-test:";

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

std::vector<std::string> splitLines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (start < text.size()) lines.emplace_back(text.substr(start));
      break;
    }
    lines.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::vector<std::string> words(std::string_view s) {
  std::istringstream in{std::string(s)};
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// What a <!-- doc-test: ... --> line asks of the next fenced block.
struct Directive {
  std::string skipReason;
  std::string excerptOf;
  std::vector<std::string> compareWords;
  bool any = false;
};

Directive parseDirective(const std::string& page, std::size_t line, const std::string& text) {
  const std::string where = page + ":" + std::to_string(line) + ": ";
  const auto end = text.rfind("-->");
  if (end == std::string::npos || end < kDirective.size())
    throw std::runtime_error(where + "doc-test directive without its closing -->");
  const std::string body =
      trim(std::string_view(text).substr(kDirective.size(), end - kDirective.size()));
  Directive d;
  d.any = true;
  const auto space = body.find(' ');
  const std::string verb = body.substr(0, space);
  const std::string rest = space == std::string::npos ? "" : trim(body.substr(space));
  if (verb == "skip") {
    d.skipReason = rest;
    if (d.skipReason.empty())
      throw std::runtime_error(where + "doc-test: skip needs a reason (why it is not run)");
  } else if (verb == "compare") {
    d.compareWords = words(rest);
    if (d.compareWords.empty())
      throw std::runtime_error(where + "doc-test: compare needs the first words of its lines");
  } else if (verb == "excerpt") {
    d.excerptOf = rest;
    if (d.excerptOf.empty() || d.excerptOf.find(' ') != std::string::npos)
      throw std::runtime_error(where + "doc-test: excerpt needs one path");
  } else {
    throw std::runtime_error(where + "unknown doc-test directive '" + body +
                             "' (skip REASON, compare WORD... or excerpt PATH)");
  }
  return d;
}

bool isShellInfo(const std::string& info) {
  return info == "sh" || info == "bash" || info == "shell";
}

// One fenced block: its commands, by the block's kind.
void extractBlock(const std::string& page, const std::vector<std::string>& lines, std::size_t first,
                  std::size_t end, bool shell, const Directive& d, std::vector<DocCommand>& out) {
  DocCommand* current = nullptr;  // the `$ ` command whose shown output is being read
  for (std::size_t i = first; i < end; ++i) {
    std::string text = trim(lines[i]);
    const bool dollar = !shell && startsWith(text, "$ ");
    if (!shell && !dollar) {
      if (current) current->shown.push_back(trim(lines[i]));
      continue;
    }
    if (shell && (text.empty() || text[0] == '#')) continue;
    if (dollar) text = trim(std::string_view(text).substr(2));
    DocCommand c;
    c.page = page;
    c.line = i + 1;
    while (!text.empty() && text.back() == '\\' && i + 1 < end) {
      text.pop_back();
      text += ' ';
      text += trim(lines[++i]);
    }
    c.text = text;
    c.skipReason = d.skipReason;
    c.compareWords = d.compareWords;
    c.figure = figureOf(c.text);
    out.push_back(std::move(c));
    current = dollar ? &out.back() : nullptr;
  }
  // A trailing blank line of a shown output is layout, not output.
  if (current)
    while (!current->shown.empty() && current->shown.back().empty()) current->shown.pop_back();
}

}  // namespace

std::vector<DocCommand> extractCommands(const std::string& page, std::string_view markdown) {
  const std::vector<std::string> lines = splitLines(markdown);
  std::vector<DocCommand> out;
  Directive pending;
  std::size_t pendingLine = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string text = trim(lines[i]);
    if (startsWith(text, kDirective)) {
      pending = parseDirective(page, i + 1, text);
      pendingLine = i + 1;
      continue;
    }
    const bool fence = startsWith(text, "```") || startsWith(text, "~~~");
    if (!fence) {
      if (!text.empty() && pending.any)
        throw std::runtime_error(page + ":" + std::to_string(pendingLine) +
                                 ": a doc-test directive must come just before a code block");
      continue;
    }
    const std::string marker = text.substr(0, 3);
    const std::string info = trim(std::string_view(text).substr(3));
    std::size_t end = i + 1;
    while (end < lines.size() && !startsWith(trim(lines[end]), marker)) ++end;
    if (!pending.excerptOf.empty()) {
      DocCommand c;
      c.page = page;
      c.line = i + 1;
      c.excerptOf = pending.excerptOf;
      for (std::size_t k = i + 1; k < end; ++k) c.shown.push_back(trim(lines[k]));
      out.push_back(std::move(c));
    } else {
      extractBlock(page, lines, i + 1, end, isShellInfo(info), pending, out);
    }
    pending = Directive{};
    i = end;
  }
  if (pending.any)
    throw std::runtime_error(page + ":" + std::to_string(pendingLine) +
                             ": a doc-test directive with no code block after it");
  return out;
}

std::string normalizeLine(std::string_view line) {
  std::string collapsed;
  for (char c : line) {
    const bool space = c == ' ' || c == '\t' || c == '\r';
    if (space && (collapsed.empty() || collapsed.back() == ' ')) continue;
    collapsed += space ? ' ' : c;
  }
  if (!collapsed.empty() && collapsed.back() == ' ') collapsed.pop_back();
  static const std::regex duration(
      R"((^|[^\w.])\d+(\.\d+)?([eE][-+]?\d+)? ?(ms|s|us|frames/s|points/s)(?![\w/]))");
  return std::regex_replace(collapsed, duration, "$1<time>");
}

std::string compareShown(const DocCommand& command, std::string_view output) {
  std::vector<std::string> actual;
  for (const std::string& l : splitLines(output)) actual.push_back(normalizeLine(l));
  std::size_t at = 0;
  for (const std::string& raw : command.shown) {
    const std::string shown = normalizeLine(raw);
    if (shown.empty() || shown == "..." || shown == "\u2026") continue;
    if (!command.compareWords.empty()) {
      const std::vector<std::string> w = words(shown);
      if (std::find(command.compareWords.begin(), command.compareWords.end(), w[0]) ==
          command.compareWords.end())
        continue;
    }
    // "text ..." shows the start of a line, the rest left out.
    const bool cut = shown.size() > 4 && shown.substr(shown.size() - 4) == " ...";
    const std::string head = cut ? shown.substr(0, shown.size() - 4) : shown;
    const auto found =
        std::find_if(actual.begin() + std::ptrdiff_t(at), actual.end(),
                     [&](const std::string& a) { return cut ? startsWith(a, head) : a == shown; });
    if (found == actual.end())
      return "shown line not in the output" + std::string(at > 0 ? " (after the last match)" : "") +
             ": '" + shown + "'";
    at = std::size_t(found - actual.begin()) + 1;
  }
  return "";
}

std::string figureOf(std::string_view command) {
  const std::vector<std::string> w = words(command);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const std::string& path = w[i + 1];
    if (w[i] != "--out" || !startsWith(path, "docs/")) continue;
    const bool png = path.size() > 9 && path.substr(path.size() - 4) == ".png";
    if (png && path.find('/', 5) == std::string::npos) return path;
  }
  return "";
}

std::vector<std::string> docPages(const std::filesystem::path& root) {
  std::vector<std::string> out = {"README.md"};
  for (const auto& e : std::filesystem::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") out.push_back("docs/" + e.path().filename().string());
  std::sort(out.begin() + 1, out.end());
  return out;
}

}  // namespace lookout::test

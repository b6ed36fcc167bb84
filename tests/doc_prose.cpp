#include "doc_prose.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace lookout::test {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

std::vector<std::string> lines(std::string_view text) {
  std::vector<std::string> out;
  std::istringstream in{std::string(text)};
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> words(std::string_view s) {
  std::istringstream in{std::string(s)};
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The page's prose lines: fenced blocks and HTML comments blanked, so line numbers stay.
std::vector<std::string> proseLines(std::string_view markdown) {
  std::vector<std::string> out = lines(markdown);
  std::string fence;
  bool comment = false;
  for (std::string& l : out) {
    const std::string t = trim(l);
    if (!fence.empty()) {
      if (startsWith(t, fence)) fence.clear();
      l.clear();
      continue;
    }
    if (startsWith(t, "```") || startsWith(t, "~~~")) {
      fence = t.substr(0, 3);
      l.clear();
      continue;
    }
    if (comment || startsWith(t, "<!--")) {
      comment = t.find("-->") == std::string::npos;
      l.clear();
    }
  }
  return out;
}

void finish(ProseSentence& s, std::vector<ProseSentence>& out) {
  s.text = trim(s.text);
  if (!s.text.empty()) out.push_back(s);
  s = ProseSentence{};
}

bool isIdentifier(const std::string& s) {
  static const std::regex id(R"([A-Za-z_]\w*)");
  return std::regex_match(s, id);
}

}  // namespace

std::vector<ProseSentence> proseSentences(std::string_view markdown) {
  std::vector<ProseSentence> out;
  ProseSentence s;
  const std::vector<std::string> page = proseLines(markdown);
  for (std::size_t i = 0; i < page.size(); ++i) {
    const std::string& l = page[i];
    const std::string t = trim(l);
    // A blank line, a heading or a table row ends the sentence before it.
    if (t.empty() || t[0] == '#' || t[0] == '|') finish(s, out);
    if (t.empty()) continue;
    if (s.text.empty()) s.line = i + 1;
    // Inside a span the text runs on over the line's end, as Markdown's spans do.
    for (std::size_t k = 0; k < l.size(); ++k) {
      const char c = l[k];
      if (c == '`') {
        const auto close = l.find('`', k + 1);
        if (close == std::string::npos) {
          s.text += c;
          continue;
        }
        s.spans.push_back({i + 1, trim(std::string_view(l).substr(k + 1, close - k - 1))});
        s.text += l.substr(k, close - k + 1);
        k = close;
        continue;
      }
      s.text += c;
      const bool abbreviation = s.text.ends_with("e.g.") || s.text.ends_with("i.e.");
      const bool end =
          (c == '.' || c == ';') && !abbreviation && (k + 1 == l.size() || l[k + 1] == ' ');
      if (end) {
        finish(s, out);
        s.line = i + 1;
      }
    }
    s.text += ' ';
    if (t[0] == '#' || t[0] == '|') finish(s, out);
  }
  finish(s, out);
  return out;
}

std::vector<ProseSpan> relativeLinks(std::string_view markdown) {
  std::vector<ProseSpan> out;
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  const std::vector<std::string> page = proseLines(markdown);
  for (std::size_t i = 0; i < page.size(); ++i) {
    for (std::sregex_iterator m(page[i].begin(), page[i].end(), link), e; m != e; ++m) {
      std::string target = (*m)[1];
      if (startsWith(target, "http://") || startsWith(target, "https://") ||
          startsWith(target, "mailto:") || startsWith(target, "#"))
        continue;
      target = target.substr(0, target.find('#'));
      out.push_back({i + 1, target});
    }
  }
  return out;
}

SpanMeaning classifySpan(const std::string& span, const std::vector<std::string>& subcommands) {
  SpanMeaning m;
  static const std::regex option(R"(--[a-z][a-z0-9-]*)");
  const auto optionsOf = [&](const std::string& text) {
    std::vector<std::string> found;
    for (const std::string& w : words(text)) {
      std::smatch o;
      // `--name`, `--name=value`; a word such as `--x|--y` names both.
      for (std::sregex_iterator it(w.begin(), w.end(), option), e; it != e; ++it)
        if (it->position() == 0 || w[std::size_t(it->position()) - 1] == '|')
          found.push_back(it->str());
    }
    return found;
  };
  std::vector<std::string> w = words(span);
  // `NAME=value lookout ...`: the environment a command runs in.
  static const std::regex assignment(R"([A-Z_][A-Z0-9_]*=\S*)");
  while (w.size() > 1 && std::regex_match(w[0], assignment)) w.erase(w.begin());
  if (w.empty()) return m;
  // A command: `lookout SUB ...`, `build/lookout SUB ...`, or `SUB --option ...`.
  const bool lookout = w[0] == "lookout" || w[0] == "build/lookout";
  const auto isSub = [&](const std::string& name) {
    return std::find(subcommands.begin(), subcommands.end(), name) != subcommands.end();
  };
  if (lookout || (w.size() > 1 && isSub(w[0]) && startsWith(w[1], "--"))) {
    m.kind = SpanKind::Command;
    const std::size_t sub = lookout ? 1 : 0;
    if (sub < w.size() && !startsWith(w[sub], "-") && isIdentifier(w[sub])) m.subcommand = w[sub];
    m.options = optionsOf(span);
    return m;
  }
  if (w.size() != words(span).size()) return m;
  if (startsWith(span, "--") && std::regex_search(span, option)) {
    m.kind = SpanKind::Option;
    m.options = optionsOf(span);
    return m;
  }
  std::smatch g;
  static const std::regex function(R"(((?:[A-Za-z_]\w*::)*)([A-Za-z_]\w*)\([^()]*\))");
  if (std::regex_match(span, g, function)) {
    m.kind = SpanKind::Function;
    m.names = {g[2]};
    return m;
  }
  if (w.size() != 1) return m;
  const std::string& s = w[0];
  static const std::regex scoped(R"([A-Za-z_]\w*(::[A-Za-z_~]\w*)+)");
  static const std::regex test(R"(([A-Z]\w+)\.([A-Z]\w*|\*))");
  static const std::regex camel(R"([a-z]+[A-Z]\w*|k[A-Z]\w*)");
  static const std::regex path(R"([\w.-]+(/[\w.*-]+)*/?)");
  static const std::regex sourceFile(R"([\w-]+\.(cpp|h|glsl|comp|vert|frag|md|sh))");
  if (std::regex_match(s, scoped)) {
    m.kind = SpanKind::Name;
    std::string rest = s;
    for (std::size_t at; (at = rest.find("::")) != std::string::npos; rest = rest.substr(at + 2))
      m.names.push_back(rest.substr(0, at));
    m.names.push_back(rest);
    // A namespace of a library (glm::, std::, cpu::) is not lookout's identifier to check.
    if (m.names[0] == "glm" || m.names[0] == "std") m.names.erase(m.names.begin());
  } else if (std::regex_match(s, g, test)) {
    m.kind = SpanKind::Test;
    m.names = {g[1], g[2]};
  } else if (std::regex_match(s, path) && s.find('/') != std::string::npos) {
    static const char* roots[] = {"host/",    "shaders/", "tests/", "docs/",
                                  "scripts/", "fuzz/",    ".ci/"};
    for (const char* r : roots)
      if (startsWith(s, r)) {
        m.kind = SpanKind::Path;
        m.names = {s};
      }
  } else if (std::regex_match(s, sourceFile)) {
    m.kind = SpanKind::Path;
    m.names = {s};
  } else if (std::regex_match(s, camel)) {
    m.kind = SpanKind::Name;
    m.names = {s};
  }
  return m;
}

std::vector<int> statedExitCodes(const std::string& sentence) {
  // Code spans are not prose: `exit 2` inside one is an example, not a statement.
  static const std::regex span("`[^`]*`");
  const std::string prose = std::regex_replace(sentence, span, "`.`");
  static const std::regex code(R"(\bexit(?:s| code| codes)?(?: with)? (\d+)\b)");
  std::vector<int> out;
  for (std::sregex_iterator m(prose.begin(), prose.end(), code), e; m != e; ++m)
    out.push_back(std::stoi((*m)[1]));
  return out;
}

std::vector<std::string> helpOptions(std::string_view help) {
  std::vector<std::string> out;
  static const std::regex line(R"(^\s+(?:-\w,)?(--[a-z][a-z0-9-]*))");
  for (const std::string& l : lines(help)) {
    std::smatch m;
    if (std::regex_search(l, m, line)) out.push_back(m[1]);
  }
  return out;
}

std::vector<std::string> helpSubcommands(std::string_view help) {
  std::vector<std::string> out;
  bool in = false;
  static const std::regex entry(R"(^  ([a-z][a-z0-9-]*)(\s|$))");
  for (const std::string& l : lines(help)) {
    if (startsWith(trim(l), "Subcommands:") || startsWith(trim(l), "SUBCOMMANDS:")) {
      in = true;
      continue;
    }
    std::smatch m;
    if (in && std::regex_search(l, m, entry)) out.push_back(m[1]);
    if (in && !l.empty() && l[0] != ' ') in = false;
  }
  return out;
}

}  // namespace lookout::test

// The prose of the docs, checked (docs/conventions.md, "Names in the docs"): every inline `code`
// span of README.md and docs/*.md that names a function, an identifier, a test, a file, a
// subcommand or an option names one that exists (in host/, shaders/ or tests/, in the tree,
// in `lookout --help` and each subcommand's --help, read now, so options added later count), every
// relative link leads to a file, and every exit code a sentence states beside a command is the
// one that command gives, with the `lookout: ...` line it quotes. So a renamed function, a
// removed option or a wrong "exits 2" fails here, not in a learner's terminal.
#include "doc_commands.h"
#include "doc_prose.h"
#include "support/files.h"
#include "support/run_command.h"

#include <fnmatch.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = LOOKOUT_SOURCE_DIR;

// Source text without its comments, so a name that survives only in a comment does not count.
std::string withoutComments(const std::string& text) {
  static const std::regex comment(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  return std::regex_replace(text, comment, " ");
}

std::set<std::string> identifiersUnder(std::initializer_list<const char*> dirs) {
  std::set<std::string> ids;
  static const std::regex id(R"([A-Za-z_]\w*)");
  for (const char* d : dirs)
    for (const auto& e : fs::recursive_directory_iterator(kSource / d)) {
      if (!e.is_regular_file()) continue;
      const std::string code = withoutComments(readText(e.path()));
      for (std::sregex_iterator m(code.begin(), code.end(), id), end; m != end; ++m)
        ids.insert(m->str());
    }
  return ids;
}

// "Suite.Name" of every TEST, TEST_F and TEST_P in tests/.
std::set<std::string> testNames() {
  std::set<std::string> names;
  static const std::regex test(R"(\bTEST(?:_F|_P)?\(\s*(\w+)\s*,\s*(\w+)\s*\))");
  for (const auto& e : fs::directory_iterator(kSource / "tests")) {
    const std::string code = readText(e.path());
    for (std::sregex_iterator m(code.begin(), code.end(), test), end; m != end; ++m) {
      names.insert((*m)[1].str() + "." + (*m)[2].str());
      names.insert((*m)[1].str() + ".*");
    }
  }
  return names;
}

bool pathExists(const std::string& path) {
  std::string p = path;
  if (!p.empty() && p.back() == '/') p.pop_back();
  // A file pair by its stem: `host/io/png_queue`.
  if (fs::path(p).extension().empty() && p.find('*') == std::string::npos &&
      (fs::exists(kSource / (p + ".h")) || fs::exists(kSource / (p + ".cpp"))))
    return true;
  if (p.find('/') == std::string::npos) {
    // A bare file name: some file of the tree has it.
    for (const char* d : {"host", "shaders", "tests", "docs", "scripts", "fuzz"})
      for (const auto& e : fs::recursive_directory_iterator(kSource / d))
        if (e.path().filename() == p) return true;
    return fs::exists(kSource / p);
  }
  if (p.find('*') == std::string::npos) return fs::exists(kSource / p);
  const fs::path dir = (kSource / p).parent_path();
  if (!fs::is_directory(dir)) return false;
  const std::string pattern = (kSource / p).filename().string();
  for (const auto& e : fs::directory_iterator(dir))
    if (fnmatch(pattern.c_str(), e.path().filename().c_str(), 0) == 0) return true;
  return false;
}

// lookout's subcommands and the options each --help lists, read from the binary under test.
struct Help {
  std::vector<std::string> subcommands;
  std::map<std::string, std::set<std::string>> options;  // "" = the top level
  std::set<std::string> every;
};

const Help& help() {
  static const Help h = [] {
    Help out;
    const CommandResult top = runCommand("--help");
    out.subcommands = helpSubcommands(top.out);
    for (const std::string& o : helpOptions(top.out)) out.options[""].insert(o);
    for (const std::string& sub : out.subcommands) {
      const CommandResult r = runCommand(sub + " --help");
      for (const std::string& o : helpOptions(r.out)) out.options[sub].insert(o);
    }
    // Bare `lookout` renders: it takes render's options.
    for (const std::string& o : out.options["render"]) out.options[""].insert(o);
    for (const auto& [sub, opts] : out.options) out.every.insert(opts.begin(), opts.end());
    return out;
  }();
  return h;
}

// "" when the span names something that exists, else what it names that does not.
std::string checkSpan(const std::string& span) {
  static const std::set<std::string> anywhere = identifiersUnder({"host", "shaders", "tests"});
  static const std::set<std::string> tests = testNames();
  const Help& h = help();
  const SpanMeaning m = classifySpan(span, h.subcommands);
  switch (m.kind) {
    case SpanKind::Function:
      if (!anywhere.count(m.names[0]))
        return "no function " + m.names[0] + " in host/, shaders/ or tests/";
      break;
    case SpanKind::Name:
      for (const std::string& n : m.names) {
        // GLSL's built-in families, named in the prose of what was tried.
        if (n.rfind("atomic", 0) == 0 || n.rfind("subgroup", 0) == 0) continue;
        if (!anywhere.count(n)) return "no identifier " + n + " in host/, shaders/ or tests/";
      }
      break;
    case SpanKind::Test:
      if (!tests.count(m.names[0] + "." + m.names[1]))
        return "no test " + m.names[0] + "." + m.names[1] + " in tests/";
      break;
    case SpanKind::Path:
      // `docs/NAME.png`, `DIR/camera.json`: a placeholder, not a file.
      if (std::regex_search(m.names[0], std::regex(R"((^|/)[A-Z]{2,}(\.|/|$))"))) break;
      if (!pathExists(m.names[0])) return "no file " + m.names[0];
      break;
    case SpanKind::Command: {
      const bool word = std::regex_match(m.subcommand, std::regex("[a-z][a-z0-9-]*"));
      if (word && !h.options.count(m.subcommand))
        return "no subcommand '" + m.subcommand + "' in lookout --help";
      const std::string sub = word ? m.subcommand : "";
      for (const std::string& o : m.options)
        if (!h.options.at(sub).count(o))
          return "lookout " + (sub.empty() ? "" : sub + " ") + "--help lists no " + o;
      break;
    }
    case SpanKind::Option:
      for (const std::string& o : m.options)
        if (!h.every.count(o)) return "no subcommand's --help lists " + o;
      break;
    case SpanKind::Other:
      break;
  }
  return "";
}

class DocProse : public ::testing::TestWithParam<std::string> {};

TEST_P(DocProse, EveryCodeSpanNamesSomethingThatExists) {
  const std::string page = GetParam();
  for (const ProseSentence& s : proseSentences(readText(kSource / page)))
    for (const ProseSpan& span : s.spans)
      EXPECT_EQ(checkSpan(span.text), "")
          << page << ":" << span.line << ": `" << span.text << "` in: " << s.text;
}

TEST_P(DocProse, EveryRelativeLinkLeadsToAFile) {
  const std::string page = GetParam();
  const fs::path dir = (kSource / page).parent_path();
  for (const ProseSpan& link : relativeLinks(readText(kSource / page)))
    EXPECT_TRUE(fs::exists(dir / link.text)) << page << ":" << link.line << ": " << link.text;
}

// A command span that can run as written: `lookout ...` with no placeholder (F, N, x,y,z).
bool runnable(const std::string& span) {
  static const std::regex command(R"(^([A-Z_][A-Z0-9_]*=\S*\s+)*(build/)?lookout(\s|$))");
  static const std::regex placeholder(R"((^|\s)([A-Z]+|x,y,z|x,y,z,r|WxH)(\s|$|\.\w+))");
  return std::regex_search(span, command) && !std::regex_search(span, placeholder) &&
         span.find("...") == std::string::npos && span.find("\u2026") == std::string::npos;
}

// Runs a command of the prose at a scratch root holding the docs' example inputs.
CommandResult runProse(const std::string& span) {
  const fs::path root = fs::path(LOOKOUT_TEST_OUT) / "docs_prose";
  if (!fs::exists(root / "docs" / "examples")) {
    fs::create_directories(root / "docs");
    fs::copy(kSource / "docs" / "examples", root / "docs" / "examples",
             fs::copy_options::recursive);
  }
  static const std::regex lookout(R"((^|\s)(build/)?lookout(\s|$))");
  const std::string command =
      std::regex_replace(span, lookout, "$1" + shellQuote(LOOKOUT_BINARY) + "$3",
                         std::regex_constants::format_first_only);
  return runShell(command, root.string(), 120);
}

TEST_P(DocProse, EveryExitCodeBesideACommandIsTheOneItGives) {
  const std::string page = GetParam();
  for (const ProseSentence& s : proseSentences(readText(kSource / page))) {
    const std::vector<int> codes = statedExitCodes(s.text);
    if (codes.empty()) continue;
    const std::string where = page + ":" + std::to_string(s.line) + ": ";
    std::vector<std::string> commands, messages;
    for (const ProseSpan& span : s.spans) {
      if (runnable(span.text)) commands.push_back(span.text);
      if (span.text.rfind("lookout: ", 0) == 0) messages.push_back(span.text);
    }
    // A quoted error with its exit code and no command cannot be checked: give the command.
    EXPECT_FALSE(commands.empty() && !messages.empty())
        << where << "quotes an error line and its exit code without the command that prints them: "
        << s.text;
    for (const std::string& c : commands) {
      const CommandResult r = runProse(c);
      EXPECT_NE(std::find(codes.begin(), codes.end(), r.exitCode), codes.end())
          << where << "`" << c << "` exits " << r.exitCode << ", the sentence says "
          << codes.front() << ": " << s.text << "\n"
          << r.out;
      for (std::string msg : messages) {
        for (const char* cut : {"\u2026", "..."}) msg = msg.substr(0, msg.find(cut));
        EXPECT_NE(r.out.find(msg), std::string::npos)
            << where << "`" << c << "` does not print `" << msg << "`:\n"
            << r.out;
      }
    }
  }
}

// Statements found false by running what they say (issue 23), by their words: a page or a
// --help that says one again fails. What is true instead is beside each.
struct Retracted {
  const char* words;
  const char* instead;
};
constexpr Retracted kRetracted[] = {
    {"the CLI exits 2 with one line", "a camera the math refuses is a usage error: exit 64"},
    {"a yaw after a roll turns Out the other way",
     "a plain yaw already turns the other way right-handed"},
    {"after a roll a yaw turns the camera the other way",
     "a plain yaw already turns the other way right-handed"},
    {"Pitch and yaw then move Out as the left-handed ones do",
     "only pitch and roll turn as the left-handed ones do"},
    {"as the left-handed ones do, but Right is the left-handed Right negated",
     "only pitch and roll turn as the left-handed ones do"},
    {"one compute invocation per survivor slot",
     "on a CPU device one invocation walks one segment (stableKernelFor)"},
    {"it gives the same pixels and colours",
     "the same pixels and depths; a tie of depths may show another point"},
    {"Same pixels either way", "the same pixels and depths; a tie may show another point"},
    {"nothing else in `host/` indexes R by hand",
     "matrixFromRows, camera_json.cpp, trace.cpp and cpu/raster.cpp take matrices apart"},
    {"one of the article's figures (axes, up, rotations, distance, sphere)",
     "rotations and sphere are lookout's own"},
    {"built from the article's camera (eye -1,0,1, target -2,0,2, pitch 45)",
     "axes, views, rotations and example use the camera before its pitch"},
    {"the signs of the sines", "the sines' sign is the direction of a turn, not the handedness"},
};

// Runs of white space made one space, so a statement wrapped over lines is still found.
std::string collapsed(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
    if (space && (out.empty() || out.back() == ' ')) continue;
    out += space ? ' ' : c;
  }
  return out;
}

void expectNoRetracted(const std::string& where, const std::string& text) {
  const std::string t = collapsed(text);
  for (const Retracted& r : kRetracted)
    EXPECT_EQ(t.find(r.words), std::string::npos)
        << where << " says again \"" << r.words << "\", found false: " << r.instead;
}

TEST_P(DocProse, NoStatementFoundFalseReturns) {
  expectNoRetracted(GetParam(), readText(kSource / GetParam()));
}

TEST(DocProseHelp, NoStatementFoundFalseReturnsInAnyHelp) {
  expectNoRetracted("lookout --help", runCommand("--help").out);
  for (const std::string& sub : help().subcommands)
    expectNoRetracted("lookout " + sub + " --help", runCommand(sub + " --help").out);
}

INSTANTIATE_TEST_SUITE_P(Docs, DocProse, ::testing::ValuesIn(docPages(kSource)),
                         [](const ::testing::TestParamInfo<std::string>& page) {
                           std::string name = page.param;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace lookout::test

// doc_commands [--figures] PAGE...: prints the commands of the pages that the doc test runs,
// one a line, in page order (the rules of docs/conventions.md, "Commands in the docs");
// --figures prints only those that draw a figure (`--out docs/NAME.png`). scripts/figures runs
// what it prints.
#include "doc_commands.h"

#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  bool figures = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--figures") {
        figures = true;
        continue;
      }
      std::ifstream in(arg, std::ios::binary);
      if (!in) throw std::runtime_error("cannot read " + arg);
      std::ostringstream text;
      text << in.rdbuf();
      for (const auto& c : lookout::test::extractCommands(arg, text.str()))
        if (c.excerptOf.empty() && c.skipReason.empty() && (!figures || !c.figure.empty()))
          std::printf("%s\n", c.text.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "doc_commands: %s\n", e.what());
    return 2;
  }
  return 0;
}

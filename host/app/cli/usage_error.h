// The one exit-code rule (docs/conventions.md, "Exit codes"): whatever is wrong with the command
// line itself (an option, its value, or options together) is a usage error, exit 64, reported
// in one line naming the option; what goes wrong while running (a file, the device, an output)
// is an error, exit 2.
#pragma once

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>

namespace lookout::app {

// Thrown by the commands' option checks; main prints "lookout: <what>" and exits 64.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Runs `f`, turning a std::invalid_argument (the scene and camera code's "this input cannot be
// used", MathError included) into a UsageError prefixed with `options`: for values that came
// from the command line.
template <class F>
auto asUsage(const std::string& options, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const UsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw UsageError(options.empty() ? std::string(e.what()) : options + ": " + e.what());
  }
}

// CLI11's messages may span lines: one line, the line breaks as spaces.
inline std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// Digits only, for an unsigned count: else CLI11 reads "-1" as 2^64 - 1.
inline CLI::Validator wholeNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "expected a whole number, got '" + text + "'";
        return "";
      },
      "", "");
}

}  // namespace lookout::app

// The subcommands. Each add*Command registers a subcommand with its options on `app` and sets
// its callback; a callback reports failure by throwing (main prints one line) or by setting
// `exitCode` (e.g. 1 for "ran, but the result is a mismatch").
#pragma once

#include <CLI/CLI.hpp>

namespace lookout::app {

void addRenderCommand(CLI::App& app, int& exitCode);
void addExplainCommand(CLI::App& app, int& exitCode);
void addDevicesCommand(CLI::App& app, int& exitCode);
void addBenchCommand(CLI::App& app, int& exitCode);
void addCullCommand(CLI::App& app, int& exitCode);
void addVerifyCommand(CLI::App& app, int& exitCode);
void addGenPointsCommand(CLI::App& app, int& exitCode);
void addFigureCommand(CLI::App& app, int& exitCode);
void addHelpCommand(CLI::App& app);  // cmd_help.cpp: `lookout help [COMMAND]`
void addVersionFlag(CLI::App& app);  // cmd_help.cpp: `lookout --version`
void addIndexCommand(CLI::App& app, int& exitCode);

// `lookout` with no arguments: render the default scene with every default.
int runDefaultRender();

}  // namespace lookout::app

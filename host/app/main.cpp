#include "app/cli/commands.h"
#include "app/cli/usage_error.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // llvmpipe allocates and frees large blocks every frame. With glibc's defaults free() hands
  // them back to the kernel (blocks above the mmap threshold are unmapped; free memory at the
  // heap top beyond 128 KiB is trimmed) and the next frame faults them in again. Large
  // thresholds keep the memory in the process across frames (measured in docs/performance.md,
  // "glibc's trim and mmap thresholds"). 32 MiB is the largest mmap threshold glibc accepts on
  // 64-bit.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
  // A file-size limit (ulimit -f) would kill the process mid-write with SIGXFSZ and leave the
  // temp file: ignored, the write fails with EFBIG and is reported like a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "lookout: draws point clouds and meshes as pictures, with the camera of the article \"The\n"
      "Mathematics of the 3D Rotation Matrix\". Examples:\n"
      "  lookout scan.las                     a file, framed by a fitted camera, to lookout.png\n"
      "  lookout help render                  what render does and its options\n"
      "With no command, renders the default scene from the article's camera to lookout.png.\n"
      "How it is built (the GPU pipeline): README, \"How it is built\"."};
  app.require_subcommand(0, 1);
  int exitCode = 0;
  lookout::app::addRenderCommand(app, exitCode);
  lookout::app::addCullCommand(app, exitCode);
  lookout::app::addVerifyCommand(app, exitCode);
  lookout::app::addExplainCommand(app, exitCode);
  lookout::app::addBenchCommand(app, exitCode);
  lookout::app::addGenPointsCommand(app, exitCode);
  lookout::app::addDevicesCommand(app, exitCode);
  lookout::app::addFigureCommand(app, exitCode);
  lookout::app::addIndexCommand(app, exitCode);
  lookout::app::addHelpCommand(app);
  lookout::app::addVersionFlag(app);
  // `lookout FILE ...` is `lookout render FILE ...`: a first word that is neither an option nor a
  // command is a scene.
  std::vector<std::string> words(argv + 1, argv + argc);
  if (!words.empty() && !words[0].empty() && words[0][0] != '-') {
    bool command = false;
    for (const CLI::App* sub : app.get_subcommands({}))
      command = command || sub->check_name(words[0]);
    if (!command) words.insert(words.begin(), "render");
  }
  std::reverse(words.begin(), words.end());  // CLI11 parses a reversed vector (argv order)
  try {
    app.parse(words);
    if (app.get_subcommands().empty()) return lookout::app::runDefaultRender();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // CLI11's own errors follow the same rule as lookout's: one line, exit 64 (EX_USAGE).
    std::fprintf(stderr, "lookout: %s\n", lookout::app::oneLine(e.what()).c_str());
    return 64;
  } catch (const lookout::app::UsageError& e) {
    std::fprintf(stderr, "lookout: %s\n", e.what());
    return 64;
  } catch (const std::bad_alloc&) {
    // The inputs that can ask for much memory say so, naming the option and the size; this is
    // the backstop for the rest.
    std::fprintf(stderr, "lookout: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lookout: %s\n", e.what());
    return 2;
  }
  return exitCode;
}

#include "app/commands.h"
#include "app/usage_error.h"

#include <cstdio>
#include <exception>
#include <new>

#ifdef __GLIBC__
#include <malloc.h>
#endif

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // llvmpipe allocates and frees large blocks every frame. With glibc's defaults free() hands
  // them back to the kernel (blocks above the mmap threshold are unmapped; free memory at the
  // heap top beyond 128 KiB is trimmed) and the next frame faults them in again. Measured on a
  // 20-frame 640x360 path of 100k points (2 cores): 56-84 ms a frame and ~60k page faults
  // without these, 33-47 ms and ~20k with them. Large thresholds keep the memory in the process
  // across frames. (32 MiB is the largest mmap threshold glibc accepts on 64-bit.)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
  CLI::App app{
      "lookout: the article \"The Mathematics of the 3D Rotation Matrix\" as a Vulkan pipeline.\n"
      "The host builds the camera's R and Tr as the article does; a compute shader transforms\n"
      "points and culls those behind the camera; a graphics pass draws the survivors headlessly.\n"
      "With no subcommand, renders the default scene from the article's camera to lookout.png."};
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
  try {
    app.parse(argc, argv);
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

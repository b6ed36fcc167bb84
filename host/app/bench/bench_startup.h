// The start-up rows of `lookout bench`: context + pipelines + a first small frame with empty
// caches, with the caches that run left, and with lookout's pipeline cache alone; and the wall
// time of the default `lookout` run (this binary with no arguments, a subprocess) with the
// caches warm and with both disabled (MESA_SHADER_CACHE_DISABLE=true, LOOKOUT_PIPELINE_CACHE=0),
// interleaved. Every cache lives in a scratch directory, removed afterwards: the user's are
// neither used nor disturbed.
#pragma once

#include "app/cli/gpu_session.h"
#include "io/json_out.h"

namespace lookout::app {

struct StartupBench {
  double coldMs = 0;               // context + pipelines + first frame, empty caches
  double cachedMs = 0;             // the same again, caches as the cold run left them
  double pipelineCacheOnlyMs = 0;  // lookout's pipeline cache warm, Mesa's emptied
  int runs = 0;                    // default runs of each kind
  double defaultRunMs = -1;        // warm caches, wall time, median; -1 if a run failed
  double defaultRunColdMs = -1;    // both caches disabled, likewise
};

StartupBench benchStartup(const DeviceArgs& device, int runs);
void printStartupBench(const StartupBench& s);
// Adds the startup_* and default_run_* keys to `j`.
void addStartupJson(io::Json& j, const StartupBench& s);

}  // namespace lookout::app

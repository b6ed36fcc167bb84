// Wall time of the host's stages, in milliseconds, as the commands print and write them.
#pragma once

#include <chrono>

namespace lookout::app {

using Clock = std::chrono::steady_clock;

inline double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

}  // namespace lookout::app

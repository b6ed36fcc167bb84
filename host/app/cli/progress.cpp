#include "app/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace lookout::app {

Progress::Progress(uint64_t total, const char* unit)
    : total_(total), unit_(unit), tty_(::isatty(STDOUT_FILENO) == 1) {}

void Progress::item(uint64_t done, const std::string& line, double msPerItem) {
  if (!tty_) {
    std::printf("%-7s %llu/%llu  %s\n", unit_, (unsigned long long)done, (unsigned long long)total_,
                line.c_str());
    std::fflush(stdout);  // a log or a pipe sees each item as it is done
    return;
  }
  const int width = 30, filled = int(width * done / std::max<uint64_t>(total_, 1));
  std::printf("\r[%s%s] %llu/%llu  %.1f ms/%s  ", std::string(filled, '#').c_str(),
              std::string(width - filled, '.').c_str(), (unsigned long long)done,
              (unsigned long long)total_, msPerItem, unit_);
  std::fflush(stdout);
}

void Progress::end() {
  if (tty_) std::printf("\n");
}

}  // namespace lookout::app

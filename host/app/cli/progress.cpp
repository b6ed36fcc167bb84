#include "app/cli/progress.h"

#include <unistd.h>

#include <algorithm>

namespace lookout::app {

std::string progressBar(uint64_t done, uint64_t total) {
  const int width = 30;
  const uint64_t whole = std::max<uint64_t>(total, 1);
  const int filled = int(width * std::min(done, whole) / whole);
  std::string bar = "[";
  bar.append(size_t(filled), '#').append(size_t(width - filled), '.').push_back(']');
  return bar;
}

ProgressStream::ProgressStream(std::FILE* stream)
    : stream_(stream), tty_(::isatty(::fileno(stream)) == 1) {}

void ProgressStream::redraw(const std::string& text) {
  std::fprintf(stream_, "\r%s", text.c_str());
  std::fflush(stream_);
}

void ProgressStream::line(const std::string& text) {
  std::fprintf(stream_, "%s\n", text.c_str());
  std::fflush(stream_);
}

void ProgressStream::endLine() {
  if (tty_) std::fprintf(stream_, "\n");
}

Progress::Progress(uint64_t total, const char* unit, std::FILE* stream)
    : total_(total), unit_(unit), out_(stream) {}

void Progress::item(uint64_t done, const std::string& line, double msPerItem) {
  char head[96];
  if (!out_.terminal()) {
    std::snprintf(head, sizeof head, "%-7s %llu/%llu  ", unit_, (unsigned long long)done,
                  (unsigned long long)total_);
    out_.line(head + line);
    return;
  }
  std::snprintf(head, sizeof head, " %llu/%llu  %.1f ms/%s  ", (unsigned long long)done,
                (unsigned long long)total_, msPerItem, unit_);
  out_.redraw(progressBar(done, total_) + head);
}

void Progress::end() {
  out_.endLine();
}

}  // namespace lookout::app

// Progress of a command that works through N items (render --path's frames, index's phases): a
// bar redrawn in place when its stream is a terminal, else plain lines, for logs and pipes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace lookout::app {

// "[#####.........................]": `done` of `total` (at least 1) as a bar 30 wide.
std::string progressBar(uint64_t done, uint64_t total);

// Where progress goes: stdout for a command whose report it is, stderr where stdout is the
// report (index). Each write is flushed, so a log or a pipe sees it as it happens.
class ProgressStream {
 public:
  explicit ProgressStream(std::FILE* stream);
  bool terminal() const { return tty_; }
  void redraw(const std::string& text);  // "\r" and `text`: the bar drawn again in place
  void line(const std::string& text);    // `text` and a newline
  void endLine();                        // a newline after a redrawn bar (a terminal only)

 private:
  std::FILE* stream_;
  bool tty_;
};

class Progress {
 public:
  // `unit` names an item in the output ("frame": "frame   3/10  ...", "12.5 ms/frame").
  explicit Progress(uint64_t total, const char* unit = "frame", std::FILE* stream = stdout);
  // Item `done` (1-based) is finished. Not a terminal: prints "<unit> done/total  <line>";
  // a terminal: redraws the bar with msPerItem.
  void item(uint64_t done, const std::string& line, double msPerItem);
  // Ends the bar's line (a terminal only).
  void end();

 private:
  uint64_t total_;
  const char* unit_;
  ProgressStream out_;
};

}  // namespace lookout::app

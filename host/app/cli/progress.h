// Progress of a command that works through N items (render --path's frames): a bar redrawn in
// place when stdout is a terminal, else one plain line per item, for logs and pipes.
#pragma once

#include <cstdint>
#include <string>

namespace lookout::app {

class Progress {
 public:
  // `unit` names an item in the output ("frame": "frame   3/10  ...", "12.5 ms/frame").
  explicit Progress(uint64_t total, const char* unit = "frame");
  // Item `done` (1-based) is finished. Not a terminal: prints "<unit> done/total  <line>";
  // a terminal: redraws the bar with msPerItem.
  void item(uint64_t done, const std::string& line, double msPerItem);
  // Ends the bar's line (a terminal only).
  void end();

 private:
  uint64_t total_;
  const char* unit_;
  bool tty_;
};

}  // namespace lookout::app

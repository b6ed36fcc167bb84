// Ctrl-C (SIGINT) and SIGTERM during a render: the first one asks the work to stop at the next
// frame boundary, so the frame in flight is finished or dropped whole and no temp file is left;
// a second one ends the process at once (the signal's default action). The command then prints
// what it wrote and exits 128 + the signal's number (130, 143).
#pragma once

namespace lookout::app {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers
  ~StopOnSignal();  // restores the previous ones
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  // The signal received since construction, or 0.
  static int received();
};

// "SIGINT", "SIGTERM".
const char* signalName(int signal);

}  // namespace lookout::app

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

// Thrown by throwIfStopped() where work that has no frames (cull's load, cull and CSV rows)
// reaches a point it can stop at; the command catches it, says what it wrote and exits 128 + the
// signal. Its outputs are OutputFiles not yet committed, so unwinding removes their temp files.
struct StopRequested {
  int signal = 0;
};
void throwIfStopped();  // throws StopRequested if StopOnSignal::received()

// "lookout: stopped by SIGINT; <wrote>" on stderr, after what stdout holds; 128 + the signal.
int reportStop(const StopRequested& stop, const char* wrote);

// `work()` with the handlers installed: its exit code, or reportStop's when it stops.
template <class Work>
int runStoppable(const char* wrote, Work&& work) {
  const StopOnSignal stopOnSignal;
  try {
    return work();
  } catch (const StopRequested& stop) {
    return reportStop(stop, wrote);
  }
}

}  // namespace lookout::app

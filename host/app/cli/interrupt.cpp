#include "app/cli/interrupt.h"

#include <csignal>
#include <cstdio>

namespace lookout::app {

namespace {

volatile std::sig_atomic_t g_received = 0;
struct sigaction g_previous[2];
constexpr int kSignals[2] = {SIGINT, SIGTERM};

extern "C" void onStopSignal(int signal) {
  if (g_received != 0) {  // the second one: stop now
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_received = signal;
}

}  // namespace

StopOnSignal::StopOnSignal() {
  g_received = 0;
  struct sigaction action = {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress goes on; the loop checks between frames
  for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &action, &g_previous[i]);
}

StopOnSignal::~StopOnSignal() {
  for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
}

int StopOnSignal::received() {
  return g_received;
}

void throwIfStopped() {
  if (const int signal = StopOnSignal::received()) throw StopRequested{signal};
}

int reportStop(const StopRequested& stop, const char* wrote) {
  std::fflush(stdout);
  std::fprintf(stderr, "lookout: stopped by %s; %s\n", signalName(stop.signal), wrote);
  return 128 + stop.signal;
}

const char* signalName(int signal) {
  return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

}  // namespace lookout::app

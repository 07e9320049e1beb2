#include "tools/gnplab/stop_signals.hpp"

#include "tools/experiment/run.hpp"

#include <csignal>

#include <signal.h>

namespace gnplab::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous[2];
constexpr int kSignals[2] = {SIGINT, SIGTERM};

extern "C" void onStopSignal(int signal) { g_signal = signal; }

}  // namespace

StopSignals::StopSignals() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action: the process ends
  for (int i = 0; i < 2; ++i) ::sigaction(kSignals[i], &action, &g_previous[i]);
}

StopSignals::~StopSignals() {
  for (int i = 0; i < 2; ++i) ::sigaction(kSignals[i], &g_previous[i], nullptr);
}

bool StopSignals::requested() { return g_signal != 0; }

int StopSignals::signal() { return g_signal; }

void StopSignals::throwIfRequested() {
  if (requested()) throw RunStopped("before the outputs were complete");
}

const char* StopSignals::signalName(int signal) {
  return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

}  // namespace gnplab::cli

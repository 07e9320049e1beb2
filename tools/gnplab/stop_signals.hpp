#pragma once
/// SIGINT and SIGTERM ask a long command to stop cleanly. While a StopSignals lives, the first
/// such signal only sets a flag that the run asks between generations (or training episodes),
/// so it can write a checkpoint and what it did; the handler then gives the signal back its
/// default action, so a second one ends the process at once.
namespace gnplab::cli {

class StopSignals {
 public:
  StopSignals();   ///< installs the handlers
  ~StopSignals();  ///< restores the earlier ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// A stop was asked for.
  static bool requested();
  /// The signal that asked (0: none).
  static int signal();
  /// "SIGINT", "SIGTERM".
  static const char* signalName(int signal);
  /// Throws RunStopped if a stop was asked for: a command calls it before it commits its outputs.
  static void throwIfRequested();
};

}  // namespace gnplab::cli

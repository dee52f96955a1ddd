// SIGINT and SIGTERM caught into a flag while a guard lives, for the loops that stop cleanly at
// their next check (the run loop, app/run.cpp; the study runner, study/runner.cpp): the loop
// reads caught() and winds down. The previous handlers come back at restore() or when the guard
// ends.
#pragma once

#include <signal.h>

namespace flume {

class SignalGuard {
 public:
  // clears the flag and installs the handler (system calls it interrupts are restarted)
  SignalGuard();
  ~SignalGuard() { restore(); }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

  // the previous handlers back; later calls do nothing
  void restore();
  // the signal caught since the newest guard began, or 0
  static int caught();

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  bool active_ = true;
};

}  // namespace flume

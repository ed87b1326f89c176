// Cancelling long calls from their host: the Python module installs a check that runs the
// interpreter's signal handlers (Ctrl-C), and long loops call CheckInterrupt between chunks of work.
#pragma once

#include <stdexcept>

namespace wsd {

// Thrown by CheckInterrupt when the installed check asks to stop; the host turns it back into its
// own error (the Python module: the KeyboardInterrupt its signal handler raised).
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

// Installs `check` (nullptr removes it): called by CheckInterrupt, at most every 50 ms of wall-clock
// time, on the thread that started the work; returns true to stop. Without one, CheckInterrupt
// costs one load.
void SetInterruptCheck(bool (*check)());

// Throws Interrupted when the installed check says so. Called between chunks of work: by
// ParallelFor on the calling thread after each chunk it runs, by the run loop between runs, and by
// a planner's termination condition between its iterations (planning/planner_run.cc).
void CheckInterrupt();

}  // namespace wsd

// Progress of a sweep on stderr (never stdout): runs done / total, failures, elapsed time and ETA.
// On a terminal one live line is redrawn at most every 0.1 s after a run and once a second while
// a run goes on; when stderr is a file or a pipe, a plain line is written after the first run and
// then at most every kPlainInterval seconds — also while a long run goes on — and one at the end.
// ETA from each run's work estimate (RunWork: the resource model's operations and the run's
// family, e.g. its moment back end): per family, the time per estimated operation measured over
// the finished runs of that family (each run timed from the end of the one before), times the
// operations of its runs left; a family none of whose runs has finished yet takes the rate of all
// finished runs. Less the time the current run has already taken (at most its own estimated
// time). Runs of very different cost (1e3 against 1e7 Monte Carlo samples, a 16³ against a 128³
// convolution grid) then weigh as they cost, so heavy runs at the end of a list do not make it
// under-read, and back ends whose operations take different times keep their own rates. Runs
// whose estimates are all alike and of one family give the mean time of the finished runs times
// the runs left. A run longer than its estimated time shows as "current run Ns".
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "wsd/core/timing.h"

namespace wsd {

// What one run is estimated to cost: operations (> 0) and the family whose measured time per
// operation converts them into seconds.
struct RunWork {
  double operations = 1.0;
  std::string family;
};

// The ETA's arithmetic (above), apart from the clock and the printing: the runs' estimates in
// order, told which finished and how long each took.
class EtaModel {
 public:
  explicit EtaModel(const std::vector<RunWork>& work);
  // Run `run` (the next one in order) finished after `seconds`.
  void Finished(const RunWork& run, double seconds);
  // The seconds left, with `next` running for `current` seconds so far, and next's own estimate.
  struct Estimate {
    double seconds_left = 0.0, next_run = 0.0;
  };
  Estimate Left(const RunWork& next, double current) const;

 private:
  struct Family {
    double seconds = 0.0, operations_done = 0.0, operations_left = 0.0;
  };
  double SecondsPerOperation(const Family& family) const;
  std::map<std::string, Family> families_;
  double seconds_ = 0.0, operations_done_ = 0.0;
};

class Progress {
 public:
  static constexpr double kPlainInterval = 10.0;  // seconds

  // The work estimates of the runs to do in this process, in the order they run (after skipping
  // finished ones; each > 0), `label` e.g. the experiment name.
  Progress(std::vector<RunWork> work, std::string label);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Update(long long done, long long failed);
  // A message of its own (e.g. a failed run) on its own line, not mixed into the live line.
  void Note(const std::string& message);
  void Finish(long long done, long long failed);

 private:
  std::string Line(double now) const;
  void Print(double now);  // with mutex_ held
  void Heartbeat();
  long long total_;
  std::vector<RunWork> work_;
  EtaModel eta_;
  std::string label_;
  bool terminal_;
  Stopwatch clock_;
  long long done_ = 0, failed_ = 0;
  double last_finish_ = 0.0;  // when the last run finished (the current one started)
  double last_print_ = -1.0;
  bool live_line_open_ = false;
  bool stopped_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread heartbeat_;
};

}  // namespace wsd

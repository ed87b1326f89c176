// Progress of a sweep on stderr (never stdout): runs done / total, failures, elapsed time and ETA.
// On a terminal one live line is redrawn at most every 0.1 s after a run and once a second while
// a run goes on; when stderr is a file or a pipe, a plain line is written after the first run and
// then at most every kPlainInterval seconds — also while a long run goes on — and one at the end.
// ETA: the measured mean time of the runs finished in this process (each run timed from the end
// of the one before) times the runs left, less the time the current run has already taken (at most
// one mean); a run longer than the mean shows as "current run Ns".
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "wsd/core/timing.h"

namespace wsd {

class Progress {
 public:
  static constexpr double kPlainInterval = 10.0;  // seconds

  // `total` runs to do in this process (after skipping finished ones), `label` e.g. the
  // experiment name.
  Progress(long long total, std::string label);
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

// Progress of a sweep on stderr (never stdout): runs done / total, failures, rate and ETA.
// On a terminal one live line is redrawn at most every 0.1 s; when stderr is a file or a pipe, a
// plain line is written after the first run and then at most every kPlainInterval seconds, and
// one at the end. ETA = elapsed / done × (total − done), over the runs of this process.
#pragma once

#include <string>

#include "wsd/core/timing.h"

namespace wsd {

class Progress {
 public:
  static constexpr double kPlainInterval = 10.0;  // seconds

  // `total` runs to do in this process (after skipping finished ones), `label` e.g. the
  // experiment name.
  Progress(long long total, std::string label);
  void Update(long long done, long long failed);
  // A message of its own (e.g. a failed run) on its own line, not mixed into the live line.
  void Note(const std::string& message);
  void Finish(long long done, long long failed);

 private:
  std::string Line(long long done, long long failed) const;
  long long total_;
  std::string label_;
  bool terminal_;
  Stopwatch clock_;
  double last_print_ = -1.0;
  bool live_line_open_ = false;
};

}  // namespace wsd

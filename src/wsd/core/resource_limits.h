// Resource guards (docs/limits.md, "Resource guards"): before any work starts, a command estimates what each run will
// hold in memory and how many operations it will do, from its inputs alone (samples × dimension,
// components × samples, cells³, sweep size, …), and refuses a run over a limit with an InputError
// that names the key, the value, the estimate and the limit — instead of allocating for minutes
// and dying of bad_alloc, or running for ever.
//
// Two process-wide limits, one mechanism to raise them: the global flags
//   --max-memory SIZE   bytes one run may hold at once (default 4 GiB; "512M", "16G", "2.5e9")
//   --max-work OPS      estimated operations one command may do in total (default 1e13, about an
//                       hour of one core; "1e15")
// accepted by every `wsd` command. Estimates are upper-bound-ish counts of doubles held and of
// floating-point operations, not measurements: they only have to be right within a small factor.
#pragma once

#include <string>
#include <vector>

namespace wsd {

struct ResourceLimits {
  double memory_bytes = 4.0 * 1024 * 1024 * 1024;
  double work_operations = 1e13;
  bool memory_from_command_line = false, work_from_command_line = false;
};

// The limits in force (the defaults until ParseLimitFlags changes them).
const ResourceLimits& CurrentLimits();
void SetLimits(const ResourceLimits& limits);

// Restores the resource limits when a command (or a validation) ends, so a config's `limits:`
// governs only its own command, also in a process that runs several (Python, the fuzz targets).
class LimitsScope {
 public:
  LimitsScope() : saved_(CurrentLimits()) {}
  ~LimitsScope() { SetLimits(saved_); }
  LimitsScope(const LimitsScope&) = delete;
  LimitsScope& operator=(const LimitsScope&) = delete;

 private:
  ResourceLimits saved_;
};

// Removes --max-memory / --max-work (either "--flag V" or "--flag=V") from `args`, sets the
// limits and returns the other arguments in order. A bad or repeated value is an InputError
// naming the flag.
std::vector<std::string> ParseLimitFlags(const std::vector<std::string>& args);

class ConfigNode;
// An experiment config's `limits: {memory: SIZE, work: OPS}` (any kind; the same values as the
// flags): sets each limit the command line did not set (a flag wins). A bad value or key is an
// InputError naming the config and the key.
void ApplyConfigLimits(const ConfigNode& limits);

// What one run is estimated to need: bytes held at once and operations done.
struct ResourceEstimate {
  double bytes = 0.0;
  double operations = 0.0;
};

// Refuses (InputError(source, key, value, …)) an estimate over the current limits; `what` says
// what was estimated ("Monte Carlo sums for 1.5e8 chunks"). The message reads e.g.
//   "needs about 85.9 GB of memory (...), over the limit of 4.29 GB (raise it with --max-memory)".
void CheckResources(const ResourceEstimate& estimate, const std::string& source, const std::string& key,
                    const std::string& value, const std::string& what);

// The fixed cost of one run of a sweep on top of its own estimate (back-end set-up, its row, its
// progress line: about 0.1 ms), so a sweep of 10^11 trivial runs is refused too.
inline constexpr double kOperationsPerRun = 1e5;

// "4.29 GB", "85.9 GB", "512 MB" — bytes for messages (powers of 1000, 3 significant digits).
std::string FormatBytes(double bytes);

}  // namespace wsd

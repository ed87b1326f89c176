#include "wsd/planning/plan.h"

#include <cstddef>

namespace wsd {

const char* OutcomeName(PlanOutcome outcome) {
  // In the order of PlanOutcome (OMPL's PlannerStatus::asString text, then wsd's own).
  static const char* const kNames[] = {
      "Unknown status", "Invalid start",        "Invalid goal",   "Unrecognized goal type",
      "Timeout",        "Approximate solution", "Exact solution", "Crash",
      "Abort",          "unsupported"};
  static_assert(sizeof(kNames) / sizeof(kNames[0]) == static_cast<size_t>(PlanOutcome::kUnsupported) + 1);
  return kNames[static_cast<size_t>(outcome)];
}

const char* StopName(PlanStop stop) {
  static const char* const kNames[] = {"iterations", "time_s", "planner"};
  return kNames[static_cast<size_t>(stop)];
}

}  // namespace wsd

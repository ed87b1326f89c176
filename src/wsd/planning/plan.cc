#include "wsd/planning/plan.h"

namespace wsd {

const char* OutcomeName(PlanOutcome outcome) {
  switch (outcome) {
    case PlanOutcome::kUnknown:
      return "Unknown status";
    case PlanOutcome::kInvalidStart:
      return "Invalid start";
    case PlanOutcome::kInvalidGoal:
      return "Invalid goal";
    case PlanOutcome::kUnrecognizedGoalType:
      return "Unrecognized goal type";
    case PlanOutcome::kTimeout:
      return "Timeout";
    case PlanOutcome::kApproximateSolution:
      return "Approximate solution";
    case PlanOutcome::kExactSolution:
      return "Exact solution";
    case PlanOutcome::kCrash:
      return "Crash";
    case PlanOutcome::kAbort:
      return "Abort";
    case PlanOutcome::kUnsupported:
      return "unsupported";
  }
  return "Unknown status";
}

const char* StopName(PlanStop stop) {
  switch (stop) {
    case PlanStop::kIterations:
      return "iterations";
    case PlanStop::kTime:
      return "time_s";
    case PlanStop::kPlanner:
      return "planner";
  }
  return "planner";
}

}  // namespace wsd

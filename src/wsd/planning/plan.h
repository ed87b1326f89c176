// Planning runs (docs/planning.md, "Planners"): one OMPL optimising planner of planners.h on the task
// plane or in joint space, for one objective of objectives.h, within a budget. The objective only
// supplies motion costs, so a difference between J1 and J2 results comes from the cost alone; every
// planner gets the same objective, state space, samplers and motion checks. The planning room:
//
//   plan.h / plan.cc                 this interface and the outcome's names
//   ompl_objective.h / .cc           the OMPL objective adapter (costs, heuristics, cost bounds)
//   plane_rejection_sampler.h / .cc  informed rejection sampling on the task plane
//   motion_cache.h / .cc             motion checks and costs, sampled once, and their serial wrappers
//   task_plane_problem.h / .cc       the task-plane state space, samplers and goal; PlanOnTaskPlane
//   joint_space_problem.h / .cc      the joint-space variant; PlanInJointSpace
//   planner_run.h / .cc              the run loop: budget, records, anytime curve, the result
//   planners.h / .cc, ompl_planners.h  the planner registry and each planner's traits
//
// Common settings, set where the planner class declares them: range (steering step δ, θ_new = θ_p +
// δ (θ_s − θ_p)/‖θ_s − θ_p‖ in the state metric) and goal bias; each planner's own defaults (e.g. the
// RRT* family's r-disc rewiring) are traits of its registry entry (planners.cc). rrt-star rewires
// within the ball r = min(range, r_RRT* (log n / n)^(1/d)) (Karaman & Frazzoli) with delayed collision
// checking, given only the neighbours whose motion costs can change its tree (planners.cc, from the
// objective's lower bound: the same tree with fewer motion costs); nearest neighbours are exact
// (TaskPlaneModel::Distance on the task plane, found on a grid of the plane by rrt-star and
// informed-rrt-star and by OMPL's GNAT elsewhere; Euclidean in joint space); sampling is seeded, so a
// seed reproduces an iteration-bounded run. On the task plane the objective carries the admissible
// cost-to-go heuristic w·(distance from θ(x) to a box holding the goal disc's joints) and the
// motion-cost heuristic w·‖θ_b − θ_a‖ (w the objective's heuristic weight: 1 for j1, γ for j2, jm
// and jr, whose field terms are ≥ 0); rrt-star uses them for informed (rejection) sampling,
// informed-rrt-star for its informed sampler, bit-star, abit-star and ait-star to order and prune
// their search, prm-star and lazy-prm-star as the A* heuristic. In joint space the heuristics are 0
// (admissible, uninformative).
//
// A planner runs until `iterations` (planners with an iteration count, read from their progress
// property "iterations INTEGER"; not prm-star, whose roadmap grows in a second thread) or until
// `time_s` seconds of planning have passed, whichever comes first (both checked between the
// planner's steps), or until it stops by itself (fmt-star: one batch). Every `record_every`
// iterations (planners with a count; else once, at the end) the solve() call returns and the
// current best path's J1, J2 (under `record_j2` in its own form) and objective cost are recorded
// (`costs`). The anytime curve (`anytime`): every improvement the planner reports through OMPL's
// intermediate-solution callback (its own cost of the new best path) and wsd's cost of the
// solution path after each solve() call when it differs (planners that do not report run in
// slices of 10 % more iterations, or of anytime_step_s without a count, to sample their curve);
// recording time is not planning time. The optimising planners only report improvements, so the
// curve never increases (tests/planning checks it for every planner against the final path's cost).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/planners.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/task_plane.h"

namespace wsd {

// What one run is given: the planner (chosen from its registry), the budget (a config's `budget:`
// block) and the steering of every planner (`steering:`).
struct PlanOptions {
  PlannerChoice planner;  // rrt-star unless chosen
  long long iterations = 5000;
  double time_s = 300.0;    // wall-clock budget of the planner
  double range = 0.1;       // δ: metres on the task plane, radians in joint space
  double goal_bias = 0.05;  // probability of sampling the goal region (task plane only)
  long long record_every = 100;
  double anytime_step_s = 0.05;  // curve sampling of planners that neither report nor count (planners.h)
};

struct CostRecord {
  long long iteration = 0;                // -1 for planners without an iteration count
  double seconds = 0.0;                   // planning time so far
  double j1 = NAN, j2 = NAN, cost = NAN;  // NaN until a path reaches the goal
};

// One point of the anytime curve: the best cost after `seconds` of planning.
struct AnytimePoint {
  double seconds = 0.0;
  double cost = NAN;
};

struct TreeEdge {
  Eigen::Vector3d from, to;  // end-effector points of the parent and the child
};

// The outcome of a run, as OMPL's ompl::base::PlannerStatus::StatusType (in its order) plus
// kUnsupported: the planner cannot serve this space or objective (planners.h), and nothing ran.
// kExactSolution: a path reaches the goal (kept from any solve() call of the run).
enum class PlanOutcome {
  kUnknown,
  kInvalidStart,
  kInvalidGoal,
  kUnrecognizedGoalType,
  kTimeout,
  kApproximateSolution,
  kExactSolution,
  kCrash,
  kAbort,
  kUnsupported,
};

// OMPL's PlannerStatus::asString text ("Exact solution", "Timeout", …; "Abort", for which OMPL 1.5
// has none); "unsupported".
const char* OutcomeName(PlanOutcome outcome);

// What ended the run's last solve() call.
enum class PlanStop { kIterations, kTime, kPlanner };
// "iterations", "time_s", "planner" (the `stopped_by` column).
const char* StopName(PlanStop stop);

struct PlanResult {
  PlanOutcome outcome = PlanOutcome::kUnknown;
  std::string message;  // kUnsupported: why the planner cannot serve the problem; else empty
  PlanStop stopped_by = PlanStop::kPlanner;
  std::vector<MotionSample> nodes;  // the best path's states, start to end
  std::vector<MotionSample> dense;  // the same path at the motion check resolution
  std::vector<TreeEdge> tree;       // sorted by (from, to)
  std::vector<CostRecord> costs;
  std::vector<AnytimePoint> anytime;
  double first_solution_s = NAN;  // planning time to the first path that reaches the goal
  double cost = NAN;              // the planner's objective of the returned path
  double seconds = 0.0;           // planning time (recording excluded)
  long long iterations = 0;       // -1 for planners without an iteration count
  double memory_mb = NAN;         // growth of the process's resident memory during the run (Linux)

  bool reached() const { return outcome == PlanOutcome::kExactSolution; }
};

// `density` may be null when neither `objective` nor `record_j2` is a j2 (J2 is then NaN).
PlanResult PlanOnTaskPlane(const TaskPlaneModel& model, const GoalDisc& goal, const ObjectiveSpec& objective,
                           const ObjectiveSpec& record_j2, const NormalisedField* density, const PlanOptions& options,
                           std::uint64_t seed);

// Joint space: state θ within the chain's limits, motions linear in θ checked every `resolution`
// radians (max-norm) against Scene::ChainInCollision; the goal is the end-effector (x, y) inside
// the disc. J1 = ‖Δθ‖ exactly (linear motions).
struct JointSpaceProblem {
  Chain chain;
  Scene scene;
  Eigen::VectorXd start;
  GoalDisc goal;
  double resolution = 0.01;
};

PlanResult PlanInJointSpace(const JointSpaceProblem& problem, const ObjectiveSpec& objective,
                            const ObjectiveSpec& record_j2, const NormalisedField* density, const PlanOptions& options,
                            std::uint64_t seed);

}  // namespace wsd

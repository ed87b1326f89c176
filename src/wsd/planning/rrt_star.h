// RRT* (OMPL's ompl::geometric::RRTstar, one planner for every cost — docs/mathematics.md, "Planning") on the task plane
// and in joint space. The objective only supplies motion costs (objectives.h), so a difference
// between J1 and J2 results comes from the cost alone. Planner settings: range (steering step δ,
// θ_new = θ_p + δ (θ_s − θ_p)/‖θ_s − θ_p‖ in the state metric), goal bias, rewiring within the
// ball r = min(range, r_RRT* (log n / n)^(1/d)) (Karaman & Frazzoli), delayed collision checking,
// exact nearest neighbours (OMPL's GNAT on the metric of the state space: TaskPlaneModel::Distance
// on the task plane, Euclidean in joint space); sampling is seeded, so a seed reproduces a run. On the task
// plane sampling is informed (OMPL's rejection sampler): once a path exists, a sample is kept only
// if the admissible bound w·(‖θ(x) − θ_start‖ + distance from θ(x) to a box holding the goal disc's
// joints) is below the best cost (w = 1 for j1, γ for j2; J1 ≥ the joint-space chord). For j1 this
// drops the parts of the unwrapped ψ range behind the start and beyond the goal.
//
// The tree grows for `iterations` RRT* iterations or until `max_time_s` seconds of planning have
// passed, whichever comes first (the clock is checked between iterations); every `record_every` iterations the current
// best path's J1 and J2 (J2 under `record_j2` in its own form, summed over the path's motions) and
// the planner's own best cost are recorded. The best cost never increases (RRT* only accepts
// improvements).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/task_plane.h"

namespace wsd {

struct RrtStarOptions {
  long long iterations = 5000;
  double max_time_s = 300.0;  // wall-clock budget of the planner
  double range = 0.1;       // δ: metres on the task plane, radians in joint space
  double goal_bias = 0.05;  // probability of sampling the goal region (task plane only)
  long long record_every = 100;
};

struct CostRecord {
  long long iteration = 0;
  double j1 = NAN, j2 = NAN, cost = NAN;  // NaN until a path reaches the goal
};

struct TreeEdge {
  Eigen::Vector3d from, to;  // end-effector points of the parent and the child
};

struct PlanResult {
  std::string status;  // OMPL's planner status ("Exact solution", "Approximate solution", …)
  bool reached = false;
  std::vector<MotionSample> nodes;  // the best path's states, start to end
  std::vector<MotionSample> dense;  // the same path at the motion check resolution
  std::vector<TreeEdge> tree;      // sorted by (from, to)
  std::vector<CostRecord> costs;
  double cost = NAN;       // the planner's objective of the returned path
  double seconds = 0.0;    // time spent in RRT* (recording excluded)
  long long iterations = 0;
  bool out_of_time = false;  // stopped by max_time_s before `iterations`
};

// `density` may be null when neither `objective` nor `record_j2` is a j2 (J2 is then NaN).
PlanResult PlanOnTaskPlane(const TaskPlaneModel& model, const GoalDisc& goal, const ObjectiveSpec& objective,
                           const ObjectiveSpec& record_j2, const NormalisedDensity* density,
                           const RrtStarOptions& options, std::uint64_t seed);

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
                            const ObjectiveSpec& record_j2, const NormalisedDensity* density,
                            const RrtStarOptions& options, std::uint64_t seed);

}  // namespace wsd

// The OMPL side of planners.h, for this family's .cc files only (it names OMPL types).
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/State.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "wsd/planning/planners.h"

namespace wsd {

// A lower bound of an objective's motion costs, b(a, b) ≤ motionCost(a, b) for every motion, far
// cheaper than the cost itself: +∞ for a motion known to be invalid, −∞ where nothing is known. The
// objectives of ompl_objective.h offer it; rrt-star and informed-rrt-star use it to skip the neighbours
// whose motion costs cannot change their tree (planners.cc, BoundedRrtStar), on the values of the
// costs: an objective offering it keeps OMPL's default cost algebra (costs add and compare by value).
// One call serves a whole neighbourhood: bounds[i] = b(others[i], x), or b(x, others[i]) when `from_x`.
class MotionCostBound {
 public:
  virtual ~MotionCostBound() = default;
  virtual void MotionCostLowerBounds(const std::vector<const ompl::base::State*>& others, const ompl::base::State* x,
                                     bool from_x, std::vector<double>* bounds) const = 0;
};

// A state space of two coordinates c whose metric is bounded below by the plane's,
// d(a, b) ≥ ‖P(a) − P(b)‖, for a map P of its states into the disc ‖P‖ ≤ PlaneRadius() (the task
// plane: c = (ψ, ρ), P the end-effector point). rrt-star and informed-rrt-star then search
// neighbours on a grid of the plane (plane_grid.h).
class PlaneBoundedSpace {
 public:
  virtual ~PlaneBoundedSpace() = default;
  virtual std::array<double, 2> PlanePoint(const ompl::base::State* state) const = 0;
  virtual double PlaneRadius() const = 0;
  // d of two states from their coordinates, as the state space computes it.
  virtual double CoordinateDistance(const std::array<double, 2>& a, const std::array<double, 2>& b) const = 0;
  // d(a, b) is the chord ‖P(a) − P(b)‖ (up to rounding) where |c_b[0] − c_a[0]| < ChordSpan().
  virtual double ChordSpan() const = 0;
};

// What a planner is and needs, declared by its registry entry (planners.cc) and read by the run
// (planner_run.cc) instead of comparing its name.
struct PlannerTraits {
  // The roadmap planners and FMT* need direction-independent motion costs (planners.h).
  bool symmetric_costs_only = false;
  // The goal must be a sampleable region (not the joint-space end-effector disc).
  bool sampleable_goal_only = false;
  // The class calls the termination condition, the objective and the motion checks from a second
  // thread (PRM*'s roadmap thread): the run serialises them and budgets it by time only.
  bool threaded = false;
  // solve() resumes where the last call stopped (else the planner runs in one call).
  bool resumes = false;
  // The class reports each new best path with its cost through OMPL's intermediate-solution callback.
  bool reports = false;
  // r-disc rewiring capped at the range and delayed collision checking (use_k_nearest 0,
  // delay_collision_checking 1): the RRT* family, whose k-nearest default evaluates ~k log n motion
  // costs per iteration (RRT#: 20x slower).
  bool rdisc_rewiring = false;
  // informed_sampling on when the objective has a heuristic (rrt-star).
  bool informed_sampling = false;
  // Rewires with the objective's motion cost bound and finds neighbours on the plane's grid
  // (BoundedRrtStar), and samples the task plane's informed set from its proposal region
  // (PlaneRejectionSampler): rrt-star and informed-rrt-star.
  bool bounded_rewiring = false;
};

// Makes planners of one OMPL class.
class OmplPlannerFactory {
 public:
  using Make = ompl::base::PlannerPtr (*)(const ompl::base::SpaceInformationPtr&, std::uint64_t);
  OmplPlannerFactory(Make make, const PlannerTraits& traits) : make_(make), traits_(traits) {}

  // A new planner on `si`, its own generator (where the class has one) seeded from `seed`; then
  // each of `defaults` the class declares (wsd's settings, e.g. range), then every `params` value.
  ompl::base::PlannerPtr Create(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                const std::vector<std::pair<std::string, std::string>>& defaults,
                                const std::vector<std::pair<std::string, std::string>>& params) const;
  // wsd's settings of the parameters the class may declare: the range and goal bias of every
  // planner, then the traits' (r-disc rewiring; informed sampling given a heuristic). The config's
  // parameters override them.
  std::vector<std::pair<std::string, std::string>> Defaults(double range, double goal_bias, bool have_heuristic) const;
  const PlannerTraits& traits() const { return traits_; }

 private:
  Make make_;
  PlannerTraits traits_;
};

}  // namespace wsd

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
// objectives of rrt_star.cc offer it; rrt-star and informed-rrt-star use it to skip the neighbours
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

// Makes planners of one OMPL class.
class OmplPlannerFactory {
 public:
  using Make = ompl::base::PlannerPtr (*)(const ompl::base::SpaceInformationPtr&, std::uint64_t);
  OmplPlannerFactory(Make make, bool threaded, bool resumes, bool reports)
      : make_(make), threaded_(threaded), resumes_(resumes), reports_(reports) {}

  // A new planner on `si`, its own generator (where the class has one) seeded from `seed`; then
  // each of `defaults` the class declares (wsd's settings, e.g. range), then every `params` value.
  ompl::base::PlannerPtr Create(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                                const std::vector<std::pair<std::string, std::string>>& defaults,
                                const std::vector<std::pair<std::string, std::string>>& params) const;
  // The class calls the termination condition from a second thread (PRM*'s roadmap thread).
  bool threaded() const { return threaded_; }
  // solve() resumes where the last call stopped (else the planner runs in one call).
  bool resumes() const { return resumes_; }
  // The class reports each new best path with its cost through OMPL's intermediate-solution callback.
  bool reports() const { return reports_; }

 private:
  Make make_;
  bool threaded_;
  bool resumes_;
  bool reports_;
};

}  // namespace wsd

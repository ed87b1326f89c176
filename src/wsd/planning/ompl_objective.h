// The OMPL objective adapter (docs/planning.md, "Planners"), for this family's .cc files only (it
// names OMPL types): the costs of objectives.h as an ompl::base::OptimizationObjective, with the
// admissible heuristics and the motion cost bound that planners.cc uses.
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "wsd/planning/informed_region.h"
#include "wsd/planning/motion_cache.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/ompl_planners.h"
#include "wsd/planning/plane_rejection_sampler.h"

namespace wsd {

// The costs of objectives.h as an OMPL objective: motion costs only (state costs are the identity).
// Admissible heuristics (for informed sampling): a path's J1 is at least the joint-space chord
// ‖θ_b − θ_a‖ (the sampled polyline is no shorter), every cost is at least its J1 times the weight
// (γ for j2: the density term is ≥ 0); `joints` maps a state to θ (false if it has none).
struct JointHeuristic {
  std::function<bool(const ompl::base::State*, Eigen::VectorXd*)> joints;
  Eigen::VectorXd goal_low, goal_high;        // a box holding every goal state's joints
  PlaneRejectionSampler::Outside outside;     // unset: OMPL's RejectionInfSampler
  std::optional<PlaneProposalRegion> region;  // unset: draws from the whole plane
};

constexpr unsigned int kInformedDraws = 1000;

// The bounds b ≤ the motion cost of MotionCostBound (ompl_planners.h); empty where none is known.
using MotionBound = std::function<void(const std::vector<const ompl::base::State*>&, const ompl::base::State*, bool,
                                       std::vector<double>*)>;

class SampledObjective : public ompl::base::OptimizationObjective, public MotionCostBound {
 public:
  // `plane_sampler`: informed sampling by PlaneRejectionSampler where the heuristic has its tests.
  SampledObjective(const ompl::base::SpaceInformationPtr& si, ObjectiveSpec spec, MotionCache* motions,
                   const JointHeuristic* heuristic, MotionBound bound, bool plane_sampler);
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  // OMPL's rejection sampler of the informed set, with at most kInformedDraws draws per sample: BIT*,
  // ABIT* and AIT* ask for an unbounded number, and once their informed set is a sliver of the plane
  // a batch then ignores the time budget for minutes. A failed draw skips the rest of their batch;
  // RRT* and Informed RRT* ask for their number_sampling_attempts (100), which this leaves alone.
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& problem,
                                                           unsigned int max_calls) const override;
  ompl::base::Cost stateCost(const ompl::base::State*) const override { return identityCost(); }
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    return ompl::base::Cost(motions_->Cost(s1, s2));
  }
  void MotionCostLowerBounds(const std::vector<const ompl::base::State*>& others, const ompl::base::State* x,
                             bool from_x, std::vector<double>* bounds) const override {
    if (bound_) {
      bound_(others, x, from_x, bounds);
    } else {
      bounds->assign(others.size(), -INFINITY);
    }
  }
  // The node form charges the motion's end, so it differs by direction.
  bool isSymmetric() const override { return spec_.Symmetric(); }

 private:
  ObjectiveSpec spec_;
  MotionCache* motions_;
  const JointHeuristic* heuristic_;
  MotionBound bound_;
  bool plane_sampler_;
  // Buffers of the heuristics, which informed sampling calls for every draw (the planners that call
  // from two threads reach them through SerialObjective, one call at a time).
  mutable Eigen::VectorXd q1_, q2_, gap_;
  double Weight() const { return spec_.HeuristicWeight(); }
};

}  // namespace wsd

#include "wsd/planning/ompl_objective.h"

#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <algorithm>
#include <memory>

namespace wsd {

SampledObjective::SampledObjective(const ompl::base::SpaceInformationPtr& si, ObjectiveSpec spec, MotionCache* motions,
                                   const JointHeuristic* heuristic, MotionBound bound, bool plane_sampler)
    : ompl::base::OptimizationObjective(si),
      spec_(std::move(spec)),
      motions_(motions),
      heuristic_(heuristic),
      bound_(std::move(bound)),
      plane_sampler_(plane_sampler && heuristic != nullptr && heuristic->outside) {
  description_ = spec_.name;
  if (heuristic_ != nullptr) {
    setCostToGoHeuristic([this](const ompl::base::State* state, const ompl::base::Goal*) {
      if (!heuristic_->joints(state, &q1_)) return identityCost();
      gap_ = (heuristic_->goal_low - q1_).cwiseMax(q1_ - heuristic_->goal_high).cwiseMax(0.0);
      return ompl::base::Cost(Weight() * gap_.norm());
    });
  }
}
ompl::base::Cost SampledObjective::motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const {
  if (heuristic_ == nullptr || !heuristic_->joints(s1, &q1_) || !heuristic_->joints(s2, &q2_)) return identityCost();
  return ompl::base::Cost(Weight() * (q2_ - q1_).norm());
}
ompl::base::InformedSamplerPtr SampledObjective::allocInformedStateSampler(
    const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_calls) const {
  if (plane_sampler_) {
    return std::make_shared<PlaneRejectionSampler>(problem, std::min(max_calls, kInformedDraws), heuristic_->outside,
                                                   heuristic_->region);
  }
  return std::make_shared<ompl::base::RejectionInfSampler>(problem, std::min(max_calls, kInformedDraws));
}

}  // namespace wsd

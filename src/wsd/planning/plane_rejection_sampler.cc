#include "wsd/planning/plane_rejection_sampler.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace wsd {

bool PlaneRejectionSampler::sampleUniform(ompl::base::State* state, const ompl::base::Cost& min_cost,
                                          const ompl::base::Cost& max_cost) {
  const bool propose = region_ && max_cost.value() < INFINITY;
  if (propose && max_cost.value() != region_cost_) {
    region_->SetCost(max_cost.value());
    region_cost_ = max_cost.value();
  }
  if (propose && region_->Fraction() == 0.0) return false;  // R(c) is empty: no draw passes the test
  for (unsigned int i = 0; i < numIters_; ++i) {
    base_->sampleUniform(state);
    if (propose) Propose(state);
    if (++drawn_ == kWindow) {
      prove_ = 2 * rejected_ > drawn_;
      drawn_ = rejected_ = 0;
    }
    const bool proved = prove_ && max_cost.value() < INFINITY && outside_(state, max_cost.value());
    const double h = proved ? INFINITY : heuristicSolnCost(state).value();
    if (!(h < min_cost.value()) && h < max_cost.value()) return true;
    ++rejected_;
  }
  return false;
}

void PlaneRejectionSampler::Propose(ompl::base::State* state) const {
  double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const PolarState at = region_->FromBoxDraw({v[0], v[1]});
  v[0] = at.psi;
  v[1] = at.rho;
}

}  // namespace wsd

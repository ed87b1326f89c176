// Informed rejection sampling on the task plane (docs/planning.md, "Informed rejection sampling from
// a proposal region"), for this family's .cc files only (it names OMPL types).
#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/samplers/InformedStateSampler.h>

#include <cmath>
#include <functional>
#include <optional>

#include "wsd/planning/informed_region.h"

namespace wsd {

// Rejection sampling of the informed set X(c) = {x : ĥ(x) < c} (ĥ the objective's admissible
// start-to-goal heuristic, InformedSampler::heuristicSolnCost; at most max_calls draws per sample),
// the test of OMPL's RejectionInfSampler but for two changes that keep the accepted draws uniform
// on the accepted set: given a PlaneProposalRegion (informed_region.h), the draws are uniform by
// area on its R(c), which holds every draw the test accepts, instead of on the whole plane (one
// draw of the plane's sampler gives the two uniform variates); and a draw that `outside` proves
// out of X(c), from a part of the IK, is rejected before ĥ (the whole IK) is computed. The proof
// costs part of an IK, so it is tried only while most draws are rejected (over the last window of
// kWindow draws); whether it is tried changes no answer. Its measure is the whole space's, as
// RejectionInfSampler's.
class PlaneRejectionSampler : public ompl::base::InformedSampler {
 public:
  using Outside = std::function<bool(const ompl::base::State*, double)>;
  PlaneRejectionSampler(const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_calls, Outside outside,
                        const std::optional<PlaneProposalRegion>& region)
      : ompl::base::InformedSampler(problem, max_calls),
        base_(space_->allocDefaultStateSampler()),
        outside_(std::move(outside)),
        region_(region) {}
  bool sampleUniform(ompl::base::State* state, const ompl::base::Cost& max_cost) override {
    return sampleUniform(state, ompl::base::Cost(-INFINITY), max_cost);
  }
  bool sampleUniform(ompl::base::State* state, const ompl::base::Cost& min_cost,
                     const ompl::base::Cost& max_cost) override;
  bool hasInformedMeasure() const override { return false; }
  double getInformedMeasure(const ompl::base::Cost&) const override { return space_->getMeasure(); }
  double getInformedMeasure(const ompl::base::Cost&, const ompl::base::Cost&) const override {
    return space_->getMeasure();
  }

 private:
  static constexpr unsigned int kWindow = 1024;
  // The plane sampler's draw moved into R(c) (PlaneProposalRegion::FromBoxDraw).
  void Propose(ompl::base::State* state) const;
  ompl::base::StateSamplerPtr base_;
  Outside outside_;
  std::optional<PlaneProposalRegion> region_;
  double region_cost_ = NAN;
  bool prove_ = false;
  unsigned int drawn_ = 0, rejected_ = 0;  // in the current window
};

}  // namespace wsd

// The joint-space planning problem (docs/planning.md, "Planners"), for this family's .cc files only
// (it names OMPL types): the joint box with seeded uniform sampling and the end-effector goal disc.
// PlanInJointSpace (plan.h) sets them up in joint_space_problem.cc.
#pragma once

#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "wsd/core/rng.h"
#include "wsd/kinematics/chain.h"
#include "wsd/planning/motion_cache.h"
#include "wsd/planning/scene.h"

namespace wsd {

class JointSpaceGoal : public ompl::base::GoalRegion {
 public:
  JointSpaceGoal(const ompl::base::SpaceInformationPtr& si, const Chain* chain, GoalDisc goal)
      : ompl::base::GoalRegion(si), chain_(chain), goal_(goal) {
    setThreshold(std::nextafter(goal.radius, INFINITY));
  }
  double distanceGoal(const ompl::base::State* state) const override {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Values(state), chain_->dof());
    return (chain_->Position(q).head<2>() - goal_.center).norm();
  }

 private:
  const Chain* chain_;
  GoalDisc goal_;
};

// Uniform in the joint box, seeded.
class BoxSampler : public ompl::base::StateSampler {
 public:
  BoxSampler(const ompl::base::StateSpace* space, std::uint64_t seed)
      : ompl::base::StateSampler(space), rng_(seed, 3) {}
  void sampleUniform(ompl::base::State* state) override {
    const auto& bounds = space_->as<ompl::base::RealVectorStateSpace>()->getBounds();
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (size_t i = 0; i < bounds.low.size(); ++i)
      v[i] = bounds.low[i] + (bounds.high[i] - bounds.low[i]) * rng_.Uniform();
  }
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override {
    const auto& bounds = space_->as<ompl::base::RealVectorStateSpace>()->getBounds();
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (size_t i = 0; i < bounds.low.size(); ++i) {
      v[i] = std::clamp(Values(near)[i] + distance * (2.0 * rng_.Uniform() - 1.0), bounds.low[i], bounds.high[i]);
    }
  }
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stddev) override {
    const auto& bounds = space_->as<ompl::base::RealVectorStateSpace>()->getBounds();
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (size_t i = 0; i < bounds.low.size(); ++i) {
      v[i] = std::clamp(Values(mean)[i] + stddev * rng_.Normal(), bounds.low[i], bounds.high[i]);
    }
  }

 private:
  Xoshiro256 rng_;
};

// The joint box with seeded uniform sampling. Every sampler comes from here, the default one too:
// OMPL's informed samplers draw from allocDefaultStateSampler, whose stock sampler has an OMPL
// generator wsd cannot seed (two runs of one seed then differed). No default projection: RRT*
// needs none, and OMPL's random projection matrix is an Eigen object allocated inside libompl and
// destroyed by inline code compiled here (docs/architecture.md, "Build").
class JointBoxSpace : public ompl::base::RealVectorStateSpace {
 public:
  JointBoxSpace(int dof, std::uint64_t seed) : ompl::base::RealVectorStateSpace(dof), seed_(seed) {}
  void registerProjections() override {}
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<BoxSampler>(this, seed_ + 7919 * samplers_++);
  }

 private:
  std::uint64_t seed_;
  mutable std::uint64_t samplers_ = 0;
};

}  // namespace wsd

// The task-plane planning problem (docs/planning.md, "Planners"; docs/mathematics.md, "The task plane
// is not simply connected"), for this family's .cc files only (it names OMPL types): the state space
// (ψ, ρ) with its metric and what each state knows about itself, its area-uniform seeded sampler and
// the goal disc on every sheet. PlanOnTaskPlane (plan.h) sets them up in task_plane_problem.cc.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "wsd/core/rng.h"
#include "wsd/planning/motion_cache.h"
#include "wsd/planning/ompl_planners.h"
#include "wsd/planning/scalar_field.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/task_plane.h"

namespace wsd {

inline PolarState ToPolar(const ompl::base::State* state) { return {Values(state)[0], Values(state)[1]}; }

// Uniform by area on the task-plane annulus: ψ uniform, ρ² uniform.
class AreaSampler : public ompl::base::StateSampler {
 public:
  AreaSampler(const ompl::base::StateSpace* space, const TaskPlaneModel* model, std::uint64_t seed)
      : ompl::base::StateSampler(space), model_(model), rng_(seed, 1) {}
  void sampleUniform(ompl::base::State* state) override {
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    v[0] = model_->psi_min() + (model_->psi_max() - model_->psi_min()) * rng_.Uniform();
    const double lo = model_->rho_min() * model_->rho_min(), hi = model_->rho_max() * model_->rho_max();
    v[1] = std::sqrt(lo + (hi - lo) * rng_.Uniform());
  }
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near, double distance) override {
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const double* c = Values(near);
    v[1] = std::clamp(c[1] + distance * (2.0 * rng_.Uniform() - 1.0), model_->rho_min(), model_->rho_max());
    v[0] = std::clamp(c[0] + distance / std::max(v[1], 1e-3) * (2.0 * rng_.Uniform() - 1.0), model_->psi_min(),
                      model_->psi_max());
  }
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean, double stddev) override {
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const double* c = Values(mean);
    v[1] = std::clamp(c[1] + stddev * rng_.Normal(), model_->rho_min(), model_->rho_max());
    v[0] = std::clamp(c[0] + stddev / std::max(v[1], 1e-3) * rng_.Normal(), model_->psi_min(), model_->psi_max());
  }

 private:
  const TaskPlaneModel* model_;
  Xoshiro256 rng_;
};

// (ψ, ρ) with the metric of TaskPlaneModel::Distance (a true metric, so OMPL's default GNAT
// nearest-neighbour structure answers exactly) and area-uniform seeded sampling. A motion's end is
// the end of many candidate motions, so each state keeps what was found about it (Facts): whether
// it is valid, its joints and, given a density (the j2 node form), the density term −log p̃ of its
// point — for the coordinates they were found at, so a state that moves is examined again.
class PolarPlaneSpace : public ompl::base::RealVectorStateSpace, public PlaneBoundedSpace {
 public:
  struct Known {
    double psi = NAN, rho = NAN;  // the coordinates the rest is about
    bool valid = false;
    Vector6d joints;
    double density_term = 0.0;
  };
  // The coordinates live in the state itself (one allocation, next to what is known about them).
  class StateType : public ompl::base::RealVectorStateSpace::StateType {
   public:
    StateType() { values = coordinates; }
    double coordinates[2];
    mutable Known known;
  };

  PolarPlaneSpace(const TaskPlaneModel* model, const NormalisedField* node_density, std::uint64_t seed)
      : ompl::base::RealVectorStateSpace(2), model_(model), node_density_(node_density), seed_(seed) {
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(0, model->psi_min());
    bounds.setHigh(0, model->psi_max());
    bounds.setLow(1, model->rho_min());
    bounds.setHigh(1, model->rho_max());
    setBounds(bounds);
  }
  ompl::base::State* allocState() const override { return new StateType; }
  void freeState(ompl::base::State* state) const override { delete static_cast<StateType*>(state); }
  void copyState(ompl::base::State* destination, const ompl::base::State* source) const override {
    ompl::base::RealVectorStateSpace::copyState(destination, source);
    static_cast<StateType*>(destination)->known = static_cast<const StateType*>(source)->known;
  }
  // Not thread-safe: the planners' motion checks and costs reach it through MotionCache, which
  // serialises them.
  const Known& Facts(const ompl::base::State* state) const {
    const auto* polar = static_cast<const StateType*>(state);
    Known& known = polar->known;
    if (known.psi != polar->values[0] || known.rho != polar->values[1]) {
      const PolarState at = ToPolar(state);
      known.psi = at.psi;
      known.rho = at.rho;
      known.valid = model_->Valid(at, &known.joints);
      if (node_density_ != nullptr && known.valid)
        known.density_term = -node_density_->LogNormalised(model_->Point(at));
    }
    return known;
  }
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override {
    return model_->Distance(ToPolar(a), ToPolar(b));
  }
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<AreaSampler>(this, model_, seed_ + 7919 * samplers_++);
  }
  // The end-effector point (x, y): Distance is its chord within half a turn, ρ_a + ρ_b beyond.
  std::array<double, 2> PlanePoint(const ompl::base::State* state) const override {
    const PolarState at = ToPolar(state);
    return {at.rho * std::cos(at.psi), at.rho * std::sin(at.psi)};
  }
  double PlaneRadius() const override { return model_->rho_max(); }
  double CoordinateDistance(const std::array<double, 2>& a, const std::array<double, 2>& b) const override {
    return model_->Distance({a[0], a[1]}, {b[0], b[1]});
  }
  // Within half a turn (TaskPlaneModel::Distance).
  double ChordSpan() const override { return M_PI; }
  // In the units of the metric (m²), as RRT*'s rewiring radius needs; the box ψ × ρ would be rad·m.
  double getMeasure() const override { return model_->Area(); }

 private:
  const TaskPlaneModel* model_;
  const NormalisedField* node_density_;
  std::uint64_t seed_;
  mutable std::uint64_t samplers_ = 0;
};

// The goal disc on every sheet ψ + 2πk inside the state bounds.
class TaskPlaneGoal : public ompl::base::GoalSampleableRegion {
 public:
  TaskPlaneGoal(const ompl::base::SpaceInformationPtr& si, const TaskPlaneModel* model, GoalDisc goal,
                std::uint64_t seed)
      : ompl::base::GoalSampleableRegion(si), model_(model), goal_(goal), rng_(seed, 2) {
    setThreshold(std::nextafter(goal.radius, INFINITY));  // OMPL tests distance < threshold
  }
  double distanceGoal(const ompl::base::State* state) const override {
    return (model_->Point(ToPolar(state)).head<2>() - goal_.center).norm();
  }
  void sampleGoal(ompl::base::State* state) const override {
    double* v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double r = goal_.radius * std::sqrt(rng_.Uniform()), angle = 2.0 * M_PI * rng_.Uniform();
      const Eigen::Vector2d point = goal_.center + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const double base = std::atan2(point.y(), point.x());
      const double first = base + 2.0 * M_PI * std::ceil((model_->psi_min() - base) / (2.0 * M_PI));
      const int sheets = 1 + static_cast<int>(std::floor((model_->psi_max() - first) / (2.0 * M_PI)));
      v[0] = first + 2.0 * M_PI * std::min(sheets - 1, static_cast<int>(rng_.Uniform() * sheets));
      v[1] = std::clamp(point.norm(), model_->rho_min(), model_->rho_max());
      if (model_->Valid(ToPolar(state))) return;
    }
  }
  // Planners that collect goal states before they search (BIT*, ABIT*, AIT*, FMT*) or keep adding
  // them (PRM*) take at most this many; RRT* only draws goal samples, which this does not limit.
  unsigned int maxSampleCount() const override { return 100; }

 private:
  const TaskPlaneModel* model_;
  GoalDisc goal_;
  mutable Xoshiro256 rng_;
};

}  // namespace wsd

#include "wsd/planning/rrt_star.h"

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "wsd/core/rng.h"
#include "wsd/core/timing.h"
#include "wsd/planning/informed_region.h"
#include "wsd/planning/ompl_planners.h"

namespace wsd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using MotionSampler = std::function<bool(const ob::State*, const ob::State*, std::vector<MotionSample>*)>;
using StateSampler = std::function<MotionSample(const ob::State*)>;

const double* Values(const ob::State* state) { return state->as<ob::RealVectorStateSpace::StateType>()->values; }
PolarState ToPolar(const ob::State* state) { return {Values(state)[0], Values(state)[1]}; }

// Each motion's validity and cost, keyed by the exact coordinates of both ends: RRT* asks for a
// motion's cost and then for its validity, and when rewiring for the motion back, so each motion
// is sampled once (IK along it solved once). The cost back is the cost of the reversed samples
// (the node form charges the other end). Cleared when it holds kCapacity motions (more than one
// iteration's neighbourhood), so it stays small and its contents depend on the run only. States
// of more than kMaxDimension coordinates are not cached.
class MotionCache {
 public:
  MotionCache(MotionSampler sampler, int dimension, ObjectiveSpec spec, const NormalisedDensity* density)
      : sampler_(std::move(sampler)), dimension_(dimension), spec_(std::move(spec)), density_(density) {
    entries_.reserve(kCapacity);
  }
  // Both lock the cache: PRM* asks from two threads.
  bool Valid(const ob::State* a, const ob::State* b) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return Find(a, b).valid;
  }
  // +∞ for an invalid motion.
  double Cost(const ob::State* a, const ob::State* b) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Entry& entry = Find(a, b);
    return entry.valid ? (reversed_ ? entry.backward : entry.forward) : INFINITY;
  }

 private:
  static constexpr size_t kCapacity = 4096;
  static constexpr int kMaxDimension = 8;
  using Key = std::array<double, 2 * kMaxDimension>;
  struct Entry {
    bool valid = false;
    double forward = INFINITY, backward = INFINITY;
  };
  struct KeyHash {
    size_t operator()(const Key& key) const {
      size_t hash = 0;
      for (double value : key) hash = hash * 1000003 ^ std::hash<double>()(value);
      return hash;
    }
  };
  Key MakeKey(const ob::State* a, const ob::State* b) const {
    Key key{};
    std::copy(Values(a), Values(a) + dimension_, key.begin());
    std::copy(Values(b), Values(b) + dimension_, key.begin() + kMaxDimension);
    return key;
  }
  Entry Sample(const ob::State* a, const ob::State* b) {
    Entry entry;
    entry.valid = sampler_(a, b, &samples_);
    if (!entry.valid) return entry;
    entry.forward = MotionCost(spec_, density_, samples_);
    if (spec_.kind == CostKind::kJ1 || spec_.form == J2Form::kIntegral) {
      entry.backward = entry.forward;
    } else {
      back_.assign(samples_.rbegin(), samples_.rend());
      entry.backward = MotionCost(spec_, density_, back_);
    }
    return entry;
  }
  const Entry& Find(const ob::State* a, const ob::State* b) {
    reversed_ = false;
    if (dimension_ > kMaxDimension) return scratch_ = Sample(a, b);
    auto hit = entries_.find(MakeKey(a, b));
    if (hit != entries_.end()) return hit->second;
    hit = entries_.find(MakeKey(b, a));
    if (hit != entries_.end()) {
      reversed_ = true;
      return hit->second;
    }
    if (entries_.size() >= kCapacity) entries_.clear();
    return entries_.emplace(MakeKey(a, b), Sample(a, b)).first->second;
  }

  MotionSampler sampler_;
  int dimension_;
  ObjectiveSpec spec_;
  const NormalisedDensity* density_;
  std::vector<MotionSample> samples_, back_;
  std::unordered_map<Key, Entry, KeyHash> entries_;
  Entry scratch_;
  bool reversed_ = false;
  std::mutex mutex_;
};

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
class PlaneRejectionSampler : public ob::InformedSampler {
 public:
  using Outside = std::function<bool(const ob::State*, double)>;
  PlaneRejectionSampler(const ob::ProblemDefinitionPtr& problem, unsigned int max_calls, Outside outside,
                        const std::optional<PlaneProposalRegion>& region)
      : ob::InformedSampler(problem, max_calls),
        base_(space_->allocDefaultStateSampler()),
        outside_(std::move(outside)),
        region_(region) {}
  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    return sampleUniform(state, ob::Cost(-INFINITY), max_cost);
  }
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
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
  bool hasInformedMeasure() const override { return false; }
  double getInformedMeasure(const ob::Cost&) const override { return space_->getMeasure(); }
  double getInformedMeasure(const ob::Cost&, const ob::Cost&) const override { return space_->getMeasure(); }

 private:
  static constexpr unsigned int kWindow = 1024;
  // The plane sampler's draw moved into R(c) (PlaneProposalRegion::FromBoxDraw).
  void Propose(ob::State* state) const {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const PolarState at = region_->FromBoxDraw({v[0], v[1]});
    v[0] = at.psi;
    v[1] = at.rho;
  }
  ob::StateSamplerPtr base_;
  Outside outside_;
  std::optional<PlaneProposalRegion> region_;
  double region_cost_ = NAN;
  bool prove_ = false;
  unsigned int drawn_ = 0, rejected_ = 0;  // in the current window
};

// The costs of objectives.h as an OMPL objective: motion costs only (state costs are the identity).
// Admissible heuristics (for informed sampling): a path's J1 is at least the joint-space chord
// ‖θ_b − θ_a‖ (the sampled polyline is no shorter), every cost is at least its J1 times the weight
// (γ for j2: the density term is ≥ 0); `joints` maps a state to θ (false if it has none).
struct JointHeuristic {
  std::function<bool(const ob::State*, Eigen::VectorXd*)> joints;
  Eigen::VectorXd goal_low, goal_high;        // a box holding every goal state's joints
  PlaneRejectionSampler::Outside outside;     // unset: OMPL's RejectionInfSampler
  std::optional<PlaneProposalRegion> region;  // unset: draws from the whole plane
};

constexpr unsigned int kInformedDraws = 1000;

// The bounds b ≤ the motion cost of MotionCostBound (ompl_planners.h); empty where none is known.
using MotionBound =
    std::function<void(const std::vector<const ob::State*>&, const ob::State*, bool, std::vector<double>*)>;

class SampledObjective : public ob::OptimizationObjective, public MotionCostBound {
 public:
  // `plane_sampler`: informed sampling by PlaneRejectionSampler where the heuristic has its tests.
  SampledObjective(const ob::SpaceInformationPtr& si, ObjectiveSpec spec, MotionCache* motions,
                   const JointHeuristic* heuristic, MotionBound bound, bool plane_sampler)
      : ob::OptimizationObjective(si),
        spec_(std::move(spec)),
        motions_(motions),
        heuristic_(heuristic),
        bound_(std::move(bound)),
        plane_sampler_(plane_sampler && heuristic != nullptr && heuristic->outside) {
    description_ = spec_.name;
    if (heuristic_ != nullptr) {
      setCostToGoHeuristic([this](const ob::State* state, const ob::Goal*) {
        if (!heuristic_->joints(state, &q1_)) return identityCost();
        gap_ = (heuristic_->goal_low - q1_).cwiseMax(q1_ - heuristic_->goal_high).cwiseMax(0.0);
        return ob::Cost(Weight() * gap_.norm());
      });
    }
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    if (heuristic_ == nullptr || !heuristic_->joints(s1, &q1_) || !heuristic_->joints(s2, &q2_)) return identityCost();
    return ob::Cost(Weight() * (q2_ - q1_).norm());
  }
  // OMPL's rejection sampler of the informed set, with at most kInformedDraws draws per sample: BIT*,
  // ABIT* and AIT* ask for an unbounded number, and once their informed set is a sliver of the plane
  // a batch then ignores the time budget for minutes. A failed draw skips the rest of their batch;
  // RRT* and Informed RRT* ask for their number_sampling_attempts (100), which this leaves alone.
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                   unsigned int max_calls) const override {
    if (plane_sampler_) {
      return std::make_shared<PlaneRejectionSampler>(problem, std::min(max_calls, kInformedDraws), heuristic_->outside,
                                                     heuristic_->region);
    }
    return std::make_shared<ob::RejectionInfSampler>(problem, std::min(max_calls, kInformedDraws));
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(motions_->Cost(s1, s2));
  }
  void MotionCostLowerBounds(const std::vector<const ob::State*>& others, const ob::State* x, bool from_x,
                             std::vector<double>* bounds) const override {
    if (bound_) {
      bound_(others, x, from_x, bounds);
    } else {
      bounds->assign(others.size(), -INFINITY);
    }
  }
  // The node form charges the motion's end, so it differs by direction.
  bool isSymmetric() const override { return spec_.kind == CostKind::kJ1 || spec_.form == J2Form::kIntegral; }

 private:
  ObjectiveSpec spec_;
  MotionCache* motions_;
  const JointHeuristic* heuristic_;
  MotionBound bound_;
  bool plane_sampler_;
  // Buffers of the heuristics, which informed sampling calls for every draw (the planners that call
  // from two threads reach them through SerialObjective, one call at a time).
  mutable Eigen::VectorXd q1_, q2_, gap_;
  double Weight() const { return spec_.kind == CostKind::kJ1 ? 1.0 : spec_.gamma; }
};

class SampledMotionValidator : public ob::MotionValidator {
 public:
  SampledMotionValidator(const ob::SpaceInformationPtr& si, MotionCache* motions)
      : ob::MotionValidator(si), motions_(motions) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool valid = motions_->Valid(s1, s2);
    valid ? ++valid_ : ++invalid_;
    return valid;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // Conservative: the motion's start is the last state known to be valid.
    last_valid.second = 0.0;
    if (last_valid.first) si_->copyState(last_valid.first, s1);
    return false;
  }

 private:
  MotionCache* motions_;
};

// For planners that call the objective and the motion checks from two threads (PRM*'s roadmap and
// solution threads): every call into wsd's objective and motion validator under one mutex, so
// their caches and buffers need no locks of their own.
class SerialObjective : public ob::OptimizationObjective {
 public:
  SerialObjective(const ob::SpaceInformationPtr& si, ob::OptimizationObjectivePtr inner, std::mutex* mutex)
      : ob::OptimizationObjective(si), inner_(std::move(inner)), mutex_(mutex) {
    description_ = inner_->getDescription();
    setCostToGoHeuristic([this](const ob::State* state, const ob::Goal* goal) {
      const std::lock_guard<std::mutex> lock(*mutex_);
      return inner_->costToGo(state, goal);
    });
  }
  ob::Cost stateCost(const ob::State* state) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->stateCost(state);
  }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->motionCost(s1, s2);
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->motionCostHeuristic(s1, s2);
  }
  bool isSymmetric() const override { return inner_->isSymmetric(); }

 private:
  ob::OptimizationObjectivePtr inner_;
  std::mutex* mutex_;
};

class SerialMotionValidator : public ob::MotionValidator {
 public:
  SerialMotionValidator(const ob::SpaceInformationPtr& si, ob::MotionValidatorPtr inner, std::mutex* mutex)
      : ob::MotionValidator(si), inner_(std::move(inner)), mutex_(mutex) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->checkMotion(s1, s2);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->checkMotion(s1, s2, last_valid);
  }

 private:
  ob::MotionValidatorPtr inner_;
  std::mutex* mutex_;
};

// Uniform by area on the task-plane annulus: ψ uniform, ρ² uniform.
class AreaSampler : public ob::StateSampler {
 public:
  AreaSampler(const ob::StateSpace* space, const TaskPlaneModel* model, std::uint64_t seed)
      : ob::StateSampler(space), model_(model), rng_(seed, 1) {}
  void sampleUniform(ob::State* state) override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = model_->psi_min() + (model_->psi_max() - model_->psi_min()) * rng_.Uniform();
    const double lo = model_->rho_min() * model_->rho_min(), hi = model_->rho_max() * model_->rho_max();
    v[1] = std::sqrt(lo + (hi - lo) * rng_.Uniform());
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* c = Values(near);
    v[1] = std::clamp(c[1] + distance * (2.0 * rng_.Uniform() - 1.0), model_->rho_min(), model_->rho_max());
    v[0] = std::clamp(c[0] + distance / std::max(v[1], 1e-3) * (2.0 * rng_.Uniform() - 1.0), model_->psi_min(),
                      model_->psi_max());
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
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
class PolarPlaneSpace : public ob::RealVectorStateSpace, public PlaneBoundedSpace {
 public:
  struct Known {
    double psi = NAN, rho = NAN;  // the coordinates the rest is about
    bool valid = false;
    Vector6d joints;
    double density_term = 0.0;
  };
  // The coordinates live in the state itself (one allocation, next to what is known about them).
  class StateType : public ob::RealVectorStateSpace::StateType {
   public:
    StateType() { values = coordinates; }
    double coordinates[2];
    mutable Known known;
  };

  PolarPlaneSpace(const TaskPlaneModel* model, const NormalisedDensity* node_density, std::uint64_t seed)
      : ob::RealVectorStateSpace(2), model_(model), node_density_(node_density), seed_(seed) {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, model->psi_min());
    bounds.setHigh(0, model->psi_max());
    bounds.setLow(1, model->rho_min());
    bounds.setHigh(1, model->rho_max());
    setBounds(bounds);
  }
  ob::State* allocState() const override { return new StateType; }
  void freeState(ob::State* state) const override { delete static_cast<StateType*>(state); }
  void copyState(ob::State* destination, const ob::State* source) const override {
    ob::RealVectorStateSpace::copyState(destination, source);
    static_cast<StateType*>(destination)->known = static_cast<const StateType*>(source)->known;
  }
  // Not thread-safe: the planners' motion checks and costs reach it through MotionCache, which
  // serialises them.
  const Known& Facts(const ob::State* state) const {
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
  double distance(const ob::State* a, const ob::State* b) const override {
    return model_->Distance(ToPolar(a), ToPolar(b));
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<AreaSampler>(this, model_, seed_ + 7919 * samplers_++);
  }
  // The end-effector point (x, y): Distance is its chord within half a turn, ρ_a + ρ_b beyond.
  std::array<double, 2> PlanePoint(const ob::State* state) const override {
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
  const NormalisedDensity* node_density_;
  std::uint64_t seed_;
  mutable std::uint64_t samplers_ = 0;
};

// The goal disc on every sheet ψ + 2πk inside the state bounds.
class TaskPlaneGoal : public ob::GoalSampleableRegion {
 public:
  TaskPlaneGoal(const ob::SpaceInformationPtr& si, const TaskPlaneModel* model, GoalDisc goal, std::uint64_t seed)
      : ob::GoalSampleableRegion(si), model_(model), goal_(goal), rng_(seed, 2) {
    setThreshold(std::nextafter(goal.radius, INFINITY));  // OMPL tests distance < threshold
  }
  double distanceGoal(const ob::State* state) const override {
    return (model_->Point(ToPolar(state)).head<2>() - goal_.center).norm();
  }
  void sampleGoal(ob::State* state) const override {
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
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

class JointSpaceGoal : public ob::GoalRegion {
 public:
  JointSpaceGoal(const ob::SpaceInformationPtr& si, const Chain* chain, GoalDisc goal)
      : ob::GoalRegion(si), chain_(chain), goal_(goal) {
    setThreshold(std::nextafter(goal.radius, INFINITY));
  }
  double distanceGoal(const ob::State* state) const override {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Values(state), chain_->dof());
    return (chain_->Position(q).head<2>() - goal_.center).norm();
  }

 private:
  const Chain* chain_;
  GoalDisc goal_;
};

// Uniform in the joint box, seeded.
class BoxSampler : public ob::StateSampler {
 public:
  BoxSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), rng_(seed, 3) {}
  void sampleUniform(ob::State* state) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (size_t i = 0; i < bounds.low.size(); ++i)
      v[i] = bounds.low[i] + (bounds.high[i] - bounds.low[i]) * rng_.Uniform();
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (size_t i = 0; i < bounds.low.size(); ++i) {
      v[i] = std::clamp(Values(near)[i] + distance * (2.0 * rng_.Uniform() - 1.0), bounds.low[i], bounds.high[i]);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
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
class JointBoxSpace : public ob::RealVectorStateSpace {
 public:
  JointBoxSpace(int dof, std::uint64_t seed) : ob::RealVectorStateSpace(dof), seed_(seed) {}
  void registerProjections() override {}
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<BoxSampler>(this, seed_ + 7919 * samplers_++);
  }

 private:
  std::uint64_t seed_;
  mutable std::uint64_t samplers_ = 0;
};

double PathCost(const ObjectiveSpec& spec, const NormalisedDensity* density,
                const std::vector<const ob::State*>& states, const MotionSampler& sampler) {
  if (spec.kind == CostKind::kJ2 && density == nullptr) return NAN;
  double cost = 0.0;
  std::vector<MotionSample> samples;
  for (size_t k = 1; k < states.size(); ++k) {
    if (!sampler(states[k - 1], states[k], &samples)) return INFINITY;
    cost += MotionCost(spec, density, samples);
  }
  return cost;
}

// The planner's iteration count, from its progress property "iterations INTEGER" (-1 if it has none).
long long Iterations(const ob::Planner& planner) {
  const auto& properties = planner.getPlannerProgressProperties();
  const auto found = properties.find("iterations INTEGER");
  return found == properties.end() ? -1 : std::stoll(found->second());
}

// The process's resident memory in MB (/proc/self/statm), NaN where it cannot be read.
double ResidentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  double pages_total = 0.0, pages_resident = 0.0;
  if (!(statm >> pages_total >> pages_resident)) return NAN;
  return pages_resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

std::vector<const ob::State*> States(const og::PathGeometric& path) {
  std::vector<const ob::State*> states;
  for (size_t k = 0; k < path.getStateCount(); ++k) states.push_back(path.getState(k));
  return states;
}

PlanResult RunPlanner(const ob::SpaceInformationPtr& si, const std::shared_ptr<ob::Goal>& goal,
                      const std::vector<double>& start, MotionCache* motions, const MotionSampler& sampler,
                      const StateSampler& state_sample, const ObjectiveSpec& objective, const ObjectiveSpec& record_j2,
                      const NormalisedDensity* density, const RrtStarOptions& options, std::uint64_t seed,
                      const JointHeuristic* heuristic, const MotionBound& bound) {
  PlanResult result;
  const bool symmetric = objective.kind == CostKind::kJ1 || objective.form == J2Form::kIntegral;
  if (!PlannerServes(options.planner.name, symmetric, goal->hasType(ob::GOAL_SAMPLEABLE_REGION), &result.why)) {
    result.unsupported = true;
    result.status = "unsupported";
    return result;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(si->getStateSpace());
  for (size_t i = 0; i < start.size(); ++i) start_state[i] = start[i];
  pdef->addStartState(start_state);
  pdef->setGoal(goal);
  // rrt-star and informed-rrt-star sample the informed set with PlaneRejectionSampler.
  const bool rrt_star = options.planner.name == "rrt-star" || options.planner.name == "informed-rrt-star";
  ob::OptimizationObjectivePtr cost =
      std::make_shared<SampledObjective>(si, objective, motions, heuristic, bound, rrt_star);
  std::mutex serial;
  // wsd's settings where the class declares them (the config's params override them): the range
  // and goal bias of the `rrtstar` block; r-disc rewiring, r = min(range, r_RRT* (log n / n)^(1/d)),
  // and delayed collision checking for the RRT* family; for rrt-star with a heuristic informed
  // (rejection) sampling: once a path exists, samples whose heuristic start-to-goal cost exceeds
  // the best cost are redrawn.
  std::vector<std::pair<std::string, std::string>> defaults = {{"range", FormatOptionValue(options.range)},
                                                               {"goal_bias", FormatOptionValue(options.goal_bias)}};
  // The RRT* family (rrt-star, informed-rrt-star, rrt-sharp) rewires in the r-disc capped at the
  // range: its k-nearest default evaluates ~k log n motion costs per iteration (RRT#: 20× slower).
  if (options.planner.name == "rrt-star" || options.planner.name == "informed-rrt-star" ||
      options.planner.name == "rrt-sharp") {
    defaults.insert(defaults.end(), {{"use_k_nearest", "0"}, {"delay_collision_checking", "1"}});
  }
  if (options.planner.name == "rrt-star") defaults.push_back({"informed_sampling", heuristic != nullptr ? "1" : "0"});
  const std::unique_ptr<OmplPlannerFactory> factory = Planners().Create(Planners().Select(options.planner.name));
  if (factory->threaded()) {
    cost = std::make_shared<SerialObjective>(si, cost, &serial);
    si->setMotionValidator(std::make_shared<SerialMotionValidator>(si, si->getMotionValidator(), &serial));
  }
  pdef->setOptimizationObjective(cost);
  const ob::PlannerPtr planner = factory->Create(si, seed, defaults, options.planner.params);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // A budget in iterations needs the planner's count, read between its steps; PRM* grows its
  // roadmap in a second thread, so it has only the time budget.
  const bool counts = Iterations(*planner) >= 0 && !factory->threaded();
  // Records between solve() calls need a planner that resumes.
  const bool chunked = counts && factory->resumes();

  // The anytime curve: every improvement the planner reports (OMPL's intermediate-solution callback
  // gives its own cost of the new best path) and, after every solve() call, wsd's cost of the
  // solution path when it differs from the last point. Recording time is not planning time.
  const double resident_before = ResidentMegabytes();
  const Stopwatch watch;
  double recording = 0.0;
  std::mutex anytime_mutex;
  auto elapsed = [&] { return watch.Seconds() - recording; };
  if (factory->reports()) {
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost& cost) {
          const std::lock_guard<std::mutex> lock(anytime_mutex);
          result.anytime.push_back({elapsed(), cost.value()});
        });
  }
  // At the planning time when the solve() call ended (elapsed() would count the recording so far).
  auto note_solution = [&](double seconds, double cost) {
    if (result.anytime.empty() || std::abs(cost - result.anytime.back().cost) > 1e-9 * std::max(1.0, std::abs(cost)))
      result.anytime.push_back({seconds, cost});
  };

  const ObjectiveSpec j1_spec;
  ob::PlannerStatus status;
  og::PathGeometric best_path(si);
  double best_cost = INFINITY;
  std::atomic<bool> by_time{false}, by_iterations{false}, by_slice{false};
  // Each solve() call ends at the next record (record_every iterations, planners with a count), at
  // the end of a slice (planners that resume but report no improvements: their curve is sampled
  // there), at max_time_s, or when the planner stops by itself. A slice ends after 10 % more
  // iterations (at least one) for planners with a count — where solve() calls end changes what
  // some of them do (Lazy PRM* restarts its search), so they end at the same iterations in every
  // run of a seed — and after anytime_step_s for the others.
  const bool sliced = factory->resumes() && !factory->reports();
  long long target = 0, record_at = 0;
  do {
    const long long done = counts ? Iterations(*planner) : 0;
    if (chunked && done >= record_at) record_at = std::min(options.iterations, record_at + options.record_every);
    target = chunked ? record_at : options.iterations;
    if (sliced && counts) target = std::min(target, std::max(done + 1, done + done / 10));
    const double slice_end = sliced && !counts ? elapsed() + options.anytime_step_s : INFINITY;
    by_iterations = by_slice = false;
    pdef->clearSolutionPaths();
    status = planner->solve(ob::PlannerTerminationCondition([&] {
      const double now = elapsed();
      if (now >= options.max_time_s) by_time = true;
      if (now >= slice_end) by_slice = true;
      if (counts && Iterations(*planner) >= target) by_iterations = true;
      return by_time.load() || by_iterations.load() || by_slice.load();
    }));
    const Stopwatch record_watch;
    CostRecord record;
    record.iteration = counts ? Iterations(*planner) : -1;
    record.seconds = elapsed();
    // The best exact path so far, kept here: a planner that stopped by itself may not hand its
    // solution to the next solve() call's problem again.
    if (pdef->hasExactSolution()) {
      const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      const double cost = PathCost(objective, density, States(path), sampler);
      if (best_path.getStateCount() == 0 || cost < best_cost) {
        best_path = path;
        best_cost = cost;
        note_solution(record.seconds, cost);
      }
    }
    if (best_path.getStateCount() > 0) {
      record.j1 = PathCost(j1_spec, density, States(best_path), sampler);
      record.j2 = PathCost(record_j2, density, States(best_path), sampler);
      record.cost = best_cost;
    }
    result.costs.push_back(record);
    recording += record_watch.Seconds();
  } while (!by_time && (by_slice || (by_iterations && target < options.iterations)));
  result.seconds = elapsed();
  result.memory_mb = ResidentMegabytes() - resident_before;
  result.status = status.asString();
  result.iterations = counts ? Iterations(*planner) : -1;
  result.stopped_by = by_time ? "max_time_s" : by_iterations ? "iterations" : "planner";
  result.out_of_time = by_time.load();
  result.reached = best_path.getStateCount() > 0;
  // The last solve() call may have ended without improving on the path kept from an earlier one.
  if (result.reached) result.status = ob::PlannerStatus(ob::PlannerStatus::EXACT_SOLUTION).asString();
  if (!result.anytime.empty()) result.first_solution_s = result.anytime.front().seconds;
  if (!result.reached && pdef->hasSolution()) best_path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const std::vector<const ob::State*> best = States(best_path);
  if (!best.empty()) {
    result.cost = PathCost(objective, density, best, sampler);
    std::vector<MotionSample> samples;
    result.nodes.push_back(state_sample(best.front()));
    result.dense.push_back(result.nodes.back());
    for (size_t k = 1; k < best.size(); ++k) {
      result.nodes.push_back(state_sample(best[k]));
      if (sampler(best[k - 1], best[k], &samples)) {
        result.dense.insert(result.dense.end(), samples.begin() + 1, samples.end());
      } else {
        result.dense.push_back(result.nodes.back());
      }
    }
  }
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  for (unsigned int v = 0; v < data.numVertices(); ++v) {
    std::vector<unsigned int> children;
    data.getEdges(v, children);
    const Eigen::Vector3d from = state_sample(data.getVertex(v).getState()).point;
    for (unsigned int child : children) {
      result.tree.push_back({from, state_sample(data.getVertex(child).getState()).point});
    }
  }
  // The planner lists its vertices in the order of its nearest-neighbour structure, which depends
  // on GNAT's random pivots: sorted, the same tree gives the same edge list in every process.
  std::sort(result.tree.begin(), result.tree.end(), [](const TreeEdge& a, const TreeEdge& b) {
    return std::lexicographical_compare(a.from.data(), a.from.data() + 3, b.from.data(), b.from.data() + 3) ||
           (a.from == b.from &&
            std::lexicographical_compare(a.to.data(), a.to.data() + 3, b.to.data(), b.to.data() + 3));
  });
  return result;
}

}  // namespace

PlanResult PlanOnTaskPlane(const TaskPlaneModel& model, const GoalDisc& goal, const ObjectiveSpec& objective,
                           const ObjectiveSpec& record_j2, const NormalisedDensity* density,
                           const RrtStarOptions& options, std::uint64_t seed) {
  const bool node_form = objective.kind == CostKind::kJ2 && objective.form == J2Form::kNode;
  auto space = std::make_shared<PolarPlaneSpace>(&model, node_form ? density : nullptr, seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const MotionSampler sampler = [&model, space](const ob::State* a, const ob::State* b,
                                                std::vector<MotionSample>* samples) {
    const PolarPlaneSpace::Known& from = space->Facts(a);
    const PolarPlaneSpace::Known& to = space->Facts(b);
    return from.valid && to.valid && model.SampleMotion(ToPolar(a), from.joints, ToPolar(b), to.joints, samples);
  };
  MotionCache motions(sampler, 2, objective, density);
  // The bound of MotionCostBound from the ends' joints: a sampled joint path is no shorter than its
  // chord ‖θ_b − θ_a‖ (shrunk by 1e-9 of itself against rounding), the node form's density term is
  // the end's, the integral form's is ≥ 0 (objectives.h).
  MotionBound bound;
  if (objective.kind == CostKind::kJ1 || objective.kind == CostKind::kJ2) {
    bound = [&objective, space](const std::vector<const ob::State*>& others, const ob::State* x, bool from_x,
                                std::vector<double>* bounds) {
      const PolarPlaneSpace::Known& at_x = space->Facts(x);
      bounds->resize(others.size());
      for (size_t i = 0; i < others.size(); ++i) {
        const PolarPlaneSpace::Known& other = space->Facts(others[i]);
        double& b = (*bounds)[i];
        if (!at_x.valid || !other.valid) {
          b = INFINITY;
          continue;
        }
        b = (1.0 - 1e-9) * (at_x.joints - other.joints).norm();
        if (objective.kind == CostKind::kJ2)
          b = objective.gamma * b + (1.0 - objective.gamma) * (from_x ? other : at_x).density_term;
      }
    };
  }
  // A valid state's joints are those the planner found (the tree's states: no IK for them here).
  const StateSampler state_sample = [&model, space](const ob::State* state) {
    const PolarPlaneSpace::Known& known = space->Facts(state);
    Vector6d joints = known.valid ? known.joints : Vector6d::Constant(NAN);
    if (!known.valid) model.Joints(ToPolar(state), &joints);
    return MotionSample{joints, model.Point(ToPolar(state))};
  };
  si->setStateValidityChecker([&model](const ob::State* state) { return model.Valid(ToPolar(state)); });
  si->setMotionValidator(std::make_shared<SampledMotionValidator>(si, &motions));
  si->setup();
  auto goal_region = std::make_shared<TaskPlaneGoal>(si, &model, goal, seed);
  JointHeuristic heuristic;
  // Informed sampling bounds each candidate by its cost from the start and to the goal, one
  // after the other: the start's joints and the last state's are kept.
  Vector6d start_joints = model.options().start_joints;
  model.Joints(model.start(), &start_joints);
  // Not locked: the objective's heuristics are its only users, called one at a time (SerialObjective
  // for the planners that call from two threads).
  struct LastJoints {
    PolarState state{NAN, NAN};
    bool solved = false;
    Vector6d joints;
  };
  auto last = std::make_shared<LastJoints>();
  heuristic.joints = [&model, start_joints, last](const ob::State* state, Eigen::VectorXd* q) {
    const PolarState polar = ToPolar(state);
    if (polar.psi == model.start().psi && polar.rho == model.start().rho) {
      *q = start_joints;
      return true;
    }
    if (polar.psi != last->state.psi || polar.rho != last->state.rho) {
      last->state = polar;
      last->solved = model.Joints(polar, &last->joints);
    }
    if (last->solved) *q = last->joints;
    return last->solved;
  };
  heuristic.goal_low = Eigen::VectorXd::Constant(6, INFINITY);
  heuristic.goal_high = Eigen::VectorXd::Constant(6, -INFINITY);
  {
    // The goal disc on every sheet, on a polar grid of 40 radii × 120 angles (plus the centre).
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j < (i == 0 ? 1 : 120); ++j) {
        const double r = goal.radius * i / 40.0, angle = 2.0 * M_PI * j / 120.0;
        const Eigen::Vector2d point = goal.center + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        const double base = std::atan2(point.y(), point.x());
        for (int k = -3; k <= 3; ++k) {
          const PolarState state{base + 2.0 * M_PI * k, point.norm()};
          if (state.psi < model.psi_min() || state.psi > model.psi_max()) continue;
          Vector6d joints;
          if (!model.Valid(state) || !model.Joints(state, &joints)) continue;
          heuristic.goal_low = heuristic.goal_low.cwiseMin(joints);
          heuristic.goal_high = heuristic.goal_high.cwiseMax(joints);
        }
      }
    }
  }
  const bool have_goal = (heuristic.goal_low.array() <= heuristic.goal_high.array()).all();
  // Grid points miss the disc's extreme joints by at most a step: widen the box by 0.02 rad.
  heuristic.goal_low.array() -= 0.02;
  heuristic.goal_high.array() += 0.02;
  // PlaneRejectionSampler's test. ĥ(x) = w (‖θ − θ_s‖ + ‖gap(θ)‖) (the objective's heuristics, gap
  // the distance to the goal box per joint; 0 where the IK fails) is at least w (‖·‖ + ‖·‖) of θ1,
  // θ5 and θ6 alone — norms over a subset of the same coordinates (shrunk by 1e-12 of themselves
  // against rounding) — so a draw whose θ1, θ5, θ6 bound reaches c is outside X(c), and θ2, θ3, θ4
  // (half the IK's cost) are not solved for it; for any other draw the IK's second stage gives the
  // heuristic its joints (`last`), so no stage is solved twice. A draw whose wrist stage fails or breaks a limit
  // has ĥ = 0 and is left to the full test; one whose elbow stage alone fails (its wrist bound
  // reaching c) would have ĥ = 0 too but is rejected here: on the PASS task no draw is (the state
  // box's ρ comes from the IK at every radius, the same about the base). Not with the IK's
  // refinement, which moves every joint.
  if (!model.refines()) {
    const double weight = objective.kind == CostKind::kJ1 ? 1.0 : objective.gamma;
    const Vector6d low = heuristic.goal_low, high = heuristic.goal_high;
    heuristic.outside = [&model, start_joints, low, high, weight, last](const ob::State* state, double cost) {
      const PolarState polar = ToPolar(state);
      Vector6d joints;
      UrIk::Wrist wrist;
      if (!model.WristJoints(polar, &joints, &wrist)) return false;
      double to_start = 0.0, to_goal = 0.0;
      for (int i : {0, 4, 5}) {
        to_start += (joints[i] - start_joints[i]) * (joints[i] - start_joints[i]);
        const double gap = std::max({low[i] - joints[i], joints[i] - high[i], 0.0});
        to_goal += gap * gap;
      }
      if ((1.0 - 1e-12) * weight * (std::sqrt(to_start) + std::sqrt(to_goal)) >= cost) return true;
      last->state = polar;
      last->solved = model.JointsFromWrist(polar, wrist, &last->joints);
      return false;
    };
    heuristic.region = PlaneProposalRegion::Build(model, start_joints, low, high, weight);
  }
  return RunPlanner(si, goal_region, {model.start().psi, model.start().rho}, &motions, sampler, state_sample, objective,
                    record_j2, density, options, seed, have_goal ? &heuristic : nullptr, bound);
}

PlanResult PlanInJointSpace(const JointSpaceProblem& problem, const ObjectiveSpec& objective,
                            const ObjectiveSpec& record_j2, const NormalisedDensity* density,
                            const RrtStarOptions& options, std::uint64_t seed) {
  const Chain& chain = problem.chain;
  const int dof = chain.dof();
  auto space = std::make_shared<JointBoxSpace>(dof, seed);
  ob::RealVectorBounds bounds(dof);
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, chain.joint(i).lower);
    bounds.setHigh(i, chain.joint(i).upper);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto to_joints = [dof](const ob::State* state) {
    return Eigen::Map<const Eigen::VectorXd>(Values(state), dof).eval();
  };
  const MotionSampler direct = [&, to_joints](const ob::State* a, const ob::State* b,
                                              std::vector<MotionSample>* samples) {
    const Eigen::VectorXd qa = to_joints(a), qb = to_joints(b);
    const int steps = std::max(1, static_cast<int>(std::ceil((qb - qa).cwiseAbs().maxCoeff() / problem.resolution)));
    samples->clear();
    for (int k = 0; k <= steps; ++k) {
      const Eigen::VectorXd q = qa + (qb - qa) * (static_cast<double>(k) / steps);
      if (problem.scene.ChainInCollision(chain, q)) return false;
      samples->push_back({q, chain.Position(q)});
    }
    return true;
  };
  MotionCache motions(direct, dof, objective, density);
  // The bound of MotionCostBound: J1 of a linear motion is its chord ‖θ_b − θ_a‖ (shrunk by 1e-9 of
  // itself against rounding), a j2 density term is ≥ 0.
  MotionBound bound;
  if (objective.kind == CostKind::kJ1 || objective.kind == CostKind::kJ2) {
    bound = [&objective, dof](const std::vector<const ob::State*>& others, const ob::State* x, bool,
                              std::vector<double>* bounds) {
      const Eigen::Map<const Eigen::VectorXd> at_x(Values(x), dof);
      bounds->resize(others.size());
      for (size_t i = 0; i < others.size(); ++i) {
        const double chord = (1.0 - 1e-9) * (at_x - Eigen::Map<const Eigen::VectorXd>(Values(others[i]), dof)).norm();
        (*bounds)[i] = objective.kind == CostKind::kJ1 ? chord : objective.gamma * chord;
      }
    };
  }
  const StateSampler state_sample = [&, to_joints](const ob::State* state) {
    const Eigen::VectorXd q = to_joints(state);
    return MotionSample{q, chain.Position(q)};
  };
  si->setStateValidityChecker(
      [&, to_joints](const ob::State* state) { return !problem.scene.ChainInCollision(chain, to_joints(state)); });
  si->setMotionValidator(std::make_shared<SampledMotionValidator>(si, &motions));
  si->setup();
  auto goal_region = std::make_shared<JointSpaceGoal>(si, &chain, problem.goal);
  return RunPlanner(si, goal_region, std::vector<double>(problem.start.data(), problem.start.data() + dof), &motions,
                    direct, state_sample, objective, record_j2, density, options, seed, nullptr, bound);
}

}  // namespace wsd

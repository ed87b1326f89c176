// Motion checks and motion costs for the OMPL planners of planners.h, for this family's .cc files
// only (it names OMPL types): every motion sampled once at the check resolution (MotionCache), the
// motion validator reading it, and the wrappers that serialise the objective and the validator for
// planners that call them from two threads.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <array>
#include <cmath>
#include <functional>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#include "wsd/planning/objectives.h"

namespace wsd {

// The samples of the motion a → b at the check resolution (false if the motion is invalid), and
// the joints and point of one state.
using MotionSampler =
    std::function<bool(const ompl::base::State*, const ompl::base::State*, std::vector<MotionSample>*)>;
using StateSampler = std::function<MotionSample(const ompl::base::State*)>;

// The coordinates of a state of a real vector space.
inline const double* Values(const ompl::base::State* state) {
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

// Each motion's validity and cost, keyed by the exact coordinates of both ends: RRT* asks for a
// motion's cost and then for its validity, and when rewiring for the motion back, so each motion
// is sampled once (IK along it solved once). The cost back is the cost of the reversed samples
// (the node form charges the other end). Cleared when it holds kCapacity motions (more than one
// iteration's neighbourhood), so it stays small and its contents depend on the run only. States
// of more than kMaxDimension coordinates are not cached.
class MotionCache {
 public:
  MotionCache(MotionSampler sampler, int dimension, ObjectiveSpec spec, const NormalisedField* density)
      : sampler_(std::move(sampler)), dimension_(dimension), spec_(std::move(spec)), density_(density) {
    entries_.reserve(kCapacity);
  }
  // Both lock the cache: PRM* asks from two threads.
  bool Valid(const ompl::base::State* a, const ompl::base::State* b) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return Find(a, b).valid;
  }
  // +∞ for an invalid motion.
  double Cost(const ompl::base::State* a, const ompl::base::State* b) {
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
  Key MakeKey(const ompl::base::State* a, const ompl::base::State* b) const {
    Key key{};
    std::copy(Values(a), Values(a) + dimension_, key.begin());
    std::copy(Values(b), Values(b) + dimension_, key.begin() + kMaxDimension);
    return key;
  }
  Entry Sample(const ompl::base::State* a, const ompl::base::State* b);
  const Entry& Find(const ompl::base::State* a, const ompl::base::State* b);

  MotionSampler sampler_;
  int dimension_;
  ObjectiveSpec spec_;
  const NormalisedField* density_;
  std::vector<MotionSample> samples_, back_;
  std::unordered_map<Key, Entry, KeyHash> entries_;
  Entry scratch_;
  bool reversed_ = false;
  std::mutex mutex_;
};

// The motion checks of MotionCache.
class SampledMotionValidator : public ompl::base::MotionValidator {
 public:
  SampledMotionValidator(const ompl::base::SpaceInformationPtr& si, MotionCache* motions)
      : ompl::base::MotionValidator(si), motions_(motions) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    const bool valid = motions_->Valid(s1, s2);
    valid ? ++valid_ : ++invalid_;
    return valid;
  }
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override {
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
class SerialObjective : public ompl::base::OptimizationObjective {
 public:
  SerialObjective(const ompl::base::SpaceInformationPtr& si, ompl::base::OptimizationObjectivePtr inner,
                  std::mutex* mutex)
      : ompl::base::OptimizationObjective(si), inner_(std::move(inner)), mutex_(mutex) {
    description_ = inner_->getDescription();
    setCostToGoHeuristic([this](const ompl::base::State* state, const ompl::base::Goal* goal) {
      const std::lock_guard<std::mutex> lock(*mutex_);
      return inner_->costToGo(state, goal);
    });
  }
  ompl::base::Cost stateCost(const ompl::base::State* state) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->stateCost(state);
  }
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->motionCost(s1, s2);
  }
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->motionCostHeuristic(s1, s2);
  }
  bool isSymmetric() const override { return inner_->isSymmetric(); }

 private:
  ompl::base::OptimizationObjectivePtr inner_;
  std::mutex* mutex_;
};

class SerialMotionValidator : public ompl::base::MotionValidator {
 public:
  SerialMotionValidator(const ompl::base::SpaceInformationPtr& si, ompl::base::MotionValidatorPtr inner,
                        std::mutex* mutex)
      : ompl::base::MotionValidator(si), inner_(std::move(inner)), mutex_(mutex) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->checkMotion(s1, s2);
  }
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override {
    const std::lock_guard<std::mutex> lock(*mutex_);
    return inner_->checkMotion(s1, s2, last_valid);
  }

 private:
  ompl::base::MotionValidatorPtr inner_;
  std::mutex* mutex_;
};

}  // namespace wsd

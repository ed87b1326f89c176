#include "wsd/planning/motion_cache.h"

#include <algorithm>

namespace wsd {

MotionCache::Entry MotionCache::Sample(const ompl::base::State* a, const ompl::base::State* b) {
  Entry entry;
  entry.valid = sampler_(a, b, &samples_);
  if (!entry.valid) return entry;
  entry.forward = MotionCost(spec_, density_, samples_);
  if (spec_.Symmetric()) {
    entry.backward = entry.forward;
  } else {
    back_.assign(samples_.rbegin(), samples_.rend());
    entry.backward = MotionCost(spec_, density_, back_);
  }
  return entry;
}

const MotionCache::Entry& MotionCache::Find(const ompl::base::State* a, const ompl::base::State* b) {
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

}  // namespace wsd

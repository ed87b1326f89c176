// The `sweep:` block of an experiment (docs/formats.md, "Runs and sweeps"): config key paths mapped to lists
// of values. Axes combine as a cartesian product, the first axis outermost (varying slowest); the
// paths of one `zip:` group take their i-th values together and count as one axis:
//
//   sweep:
//     robots[0]: [planar-2, planar-3, planar-4]   # replaces the node at that key path
//     orders: [[2], [4], [8]]
//     zip: {budget.iterations: [1000, 5000], seeds: [[1, 2], [1]]}   # or a list of such groups
//
// Every path must name a node that exists in the config (the value replaces it), every list must
// be non-empty, and the lists of a zip group must have one length; otherwise an InputError naming
// `sweep.<path>`. Point p of the product has the mixed-radix digits of p (last axis fastest).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wsd/core/config_node.h"

namespace wsd {

class Sweep {
 public:
  // Parses config["sweep"] (absent: one point, the config itself) and checks every path against
  // the config.
  explicit Sweep(const ConfigNode& config);

  long long points() const { return points_; }                      // saturates at kRunCountCap
  const std::vector<std::string>& paths() const { return paths_; }  // every swept path, in order
  // The config of point p (no `sweep` key, the values of p substituted).
  ConfigNode PointConfig(long long point) const;
  // The values of point p, one per path, as compact YAML text ("planar-3", "[2, 4]").
  std::vector<std::string> PointValues(long long point) const;

 private:
  struct Axis {
    std::vector<size_t> path_indices;             // into paths_
    std::vector<std::vector<ConfigNode>> values;  // per path, one per step
    size_t length = 0;
  };
  std::vector<size_t> Digits(long long point) const;
  ConfigNode base_;
  std::vector<std::string> paths_;
  std::vector<Axis> axes_;
  long long points_ = 1;
};

}  // namespace wsd

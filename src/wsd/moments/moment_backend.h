// The moment back-end family (docs/mathematics.md, "Moment back ends"): every way of computing the
// raw workspace moments of a chain sits behind this one interface, so the harness measures them on
// the same work.
//
// Contract: Compute(chain, order) returns E[x^k] for every |k| <= order (1 <= order <=
// kMaxMomentOrder) of the chain's end-effector point, in the base frame, metres; with a standard
// error per moment where the back end is random (0 otherwise) and the work done (FK evaluations or
// grid cells). It is const and thread-compatible. Back ends and their options are declared in one
// registry (MomentBackends(), core/registry.h), which validates every option before a back end is
// built; an input a back end cannot serve is an InputError about one of its options, with an empty
// source (RethrowLocated names where the option came from).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wsd/core/registry.h"
#include "wsd/kinematics/chain.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

struct MomentResult {
  MomentSet moments;
  long long evaluations = 0;  // forward-kinematics evaluations, quadrature points or grid cells
  // The total weight E_q[w] of a weighted measure (kinematics/pose_weight.h) and its standard error
  // (0 for deterministic rules); 1 and 0 without a weight.
  double total_weight = 1.0, total_weight_stderr = 0.0;
};

class MomentBackend {
 public:
  virtual ~MomentBackend() = default;
  // The canonical name with its parameter, e.g. "exact", "monte-carlo", "cut:6".
  virtual std::string name() const = 0;
  virtual MomentResult Compute(const Chain& chain, int order) const = 0;

  // A back end by name ("exact", "gauss-legendre:8", …) with typed options ({{"samples", 1000LL}});
  // options not given take their defaults. A bad name or option is an InputError with an empty
  // source, keyed by the option's name.
  static std::unique_ptr<MomentBackend> Create(const std::string& name, const OptionValues& options = {});
  // MomentBackends().Names().
  static std::vector<std::string> Names();
};

// The registry of every moment back end: exact, monte-carlo (samples, seed, sampler),
// gauss-legendre:m, cut:K, cut-joint:K, convolution (cells, angular_nodes).
const Registry<MomentBackend>& MomentBackends();

// Rejects an order outside 1 … kMaxMomentOrder with an InputError naming source, key and value.
void ValidateMomentOrder(long long order, const std::string& source, const std::string& key);

}  // namespace wsd

// The moment back-end family (docs/mathematics.md, "Moment back ends"): every way of computing the raw workspace moments of a
// chain sits behind this one interface, so the harness measures them on the same work.
//
// Contract: Compute(chain, order) returns E[x^k] for every |k| <= order (1 <= order <=
// kMaxMomentOrder) of the chain's end-effector point, in the base frame, metres; with a standard
// error per moment where the back end is random (0 otherwise) and the work done (FK evaluations or
// grid cells). It is const and thread-compatible. A back end's options are validated in Create, so
// a misconfiguration is reported before any work starts.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/moments/moment_set.h"

namespace wsd {

struct MomentOptions {
  long long samples = 100000;      // monte-carlo: sample count N >= 1
  std::uint64_t seed = 1;          // monte-carlo: seed of the generator (sobol: of its random shift)
  std::string sampler = "pseudo";  // monte-carlo: pseudo | sobol
  int cells = 64;                  // convolution: grid cells per axis
  int angular_nodes = 0;           // convolution: nodes per joint angle (0: chosen from the order)
  // Where the options came from, for error messages: a file or "command line", and the prefix of
  // the key names ("--" for flags, "backends[2]." for a config entry).
  std::string source = "command line";
  std::string key_prefix = "--";
};

struct MomentResult {
  MomentSet moments;
  long long evaluations = 0;  // forward-kinematics evaluations, quadrature points or grid cells
};

class MomentBackend {
 public:
  virtual ~MomentBackend() = default;
  // The canonical name with its parameter, e.g. "exact", "monte-carlo", "cut:6".
  virtual std::string name() const = 0;
  virtual MomentResult Compute(const Chain& chain, int order) const = 0;

  // Turns a config name ("exact", "monte-carlo", "gauss-legendre:8", …) into a back end; an
  // unknown name or a bad option is an InputError that lists the valid names.
  static std::unique_ptr<MomentBackend> Create(const std::string& name, const MomentOptions& options = {});
  // The valid names, with parameters as placeholders ("cut:K").
  static std::vector<std::string> Names();
};

// Rejects an order outside 1 … kMaxMomentOrder with an InputError naming source, key and value.
void ValidateMomentOrder(long long order, const std::string& source, const std::string& key);

}  // namespace wsd

// `exact`: the recursion of docs/mathematics.md, "Exact moment recursion" with the closed-form characteristic functions
// of uniform joints — rounding error only. The reference every other back end is measured against.
#pragma once

#include "wsd/moments/moment_backend.h"

namespace wsd {

class ExactBackend : public MomentBackend {
 public:
  std::string name() const override { return "exact"; }
  MomentResult Compute(const Chain& chain, int order) const override;
};

}  // namespace wsd

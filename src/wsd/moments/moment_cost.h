// Resource estimates of the moment back ends (docs/limits.md, "Resource guards"), from their inputs alone, so a
// command refuses a run that would not fit before it starts (core/resource_limits.h).
//
//   monte-carlo   N samples in ⌈N / 65536⌉ chunks, each holding its sums of x^k and (x^k)² for
//                 the B = C(D + r, r) monomials:  bytes ≈ 16 B · chunks + 8 N r (SampleWorkspace),
//                 operations ≈ N (40 n + 4 B)   (n joints: FK, powers and sums per sample)
//   convolution   C^r cells per grid, two grids per worker, A angular nodes per joint:
//                 bytes ≈ 16 C^r · workers, operations ≈ n A C^r
//   gauss-legendre weighted: the m^n tensor rule in parts of 16384 nodes, each holding its B sums:
//                 bytes ≈ 8 B · ⌈m^n / 16384⌉, operations ≈ m^n (60 n + 4 B)
//   the others    deterministic rules with at most a few thousand nodes: n B² operations.
#pragma once

#include <string>

#include "wsd/core/registry.h"
#include "wsd/core/resource_limits.h"
#include "wsd/kinematics/chain.h"

namespace wsd {

// The estimate for the back end `selection` (from MomentBackends()) on `chain` to `order`.
ResourceEstimate EstimateMomentCost(const Selection& selection, const Chain& chain, int order);

// Refuses (an InputError naming origin's source and the option that drives the cost, e.g.
// "--samples" or "backends[1].samples") a run over the current limits.
void CheckMomentCost(const Selection& selection, const OptionOrigin& origin, const Chain& chain, int order);

// Held Monte Carlo samples (SampleWorkspace: N × r doubles) and the operations to draw them.
ResourceEstimate SampleWorkspaceCost(const Chain& chain, double samples);

}  // namespace wsd

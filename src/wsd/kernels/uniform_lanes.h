// Joint samples for several chunks at once: kUniformLanes xoshiro256++ generators (core/rng.h)
// stepped in lockstep, one per lane, vectorised across the lanes. Lane l's values are exactly the
// ones its generator would give one by one (Xoshiro256::Uniform, then lower + width · u rounded
// as a product and a sum, never fused), so a chunk drawn in a lane has the samples it has alone.
// One generator's steps depend on each other; eight in a vector register cost about what one does.
// A native kernel (docs/architecture.md, "Build"): plain arrays in and out.
#pragma once

#include <cstdint>

namespace wsd {

inline constexpr int kUniformLanes = 8;

// state[w * kUniformLanes + l]: word w (0 ... 3) of lane l's generator state, advanced by
// `count` draws. For every lane l < lanes and s < count: out[l][s] = lower + width · u_l,s, where
// u_l,s is lane l's next uniform on [0, 1) (53 bits). Lanes >= lanes hold no chunk
// (the AVX-512 path steps them unused, the portable one not at all).
void DrawUniformLanes(std::uint64_t* state, int lanes, int count, double lower, double width, double* const* out);

}  // namespace wsd

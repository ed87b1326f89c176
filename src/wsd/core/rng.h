// Random numbers: xoshiro256++ (Blackman & Vigna), a fast 64-bit generator, seeded through
// SplitMix64 so that any 64-bit seed (and any stream number) gives a well-mixed state.
#pragma once

#include <cstdint>

namespace wsd {

inline std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Xoshiro256 {
 public:
  using result_type = std::uint64_t;
  // Independent streams for the same seed: stream s seeds the state from (seed, s).
  explicit Xoshiro256(std::uint64_t seed, std::uint64_t stream = 0) {
    std::uint64_t mix = seed ^ (0x6a09e667f3bcc909ULL * (stream + 1));
    for (auto& word : state_) word = SplitMix64(mix);
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  result_type operator()() {
    const std::uint64_t result = Rotl(state_[0] + state_[3], 23) + state_[0];
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = Rotl(state_[3], 45);
    return result;
  }
  // Uniform on [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(static_cast<std::int64_t>((*this)() >> 11)) * 0x1.0p-53; }
  // Standard normal by Box–Muller (one of the pair).
  double Normal();
  // The four state words (for kernels/uniform_lanes.h, which steps several generators at once).
  std::uint64_t state(int word) const { return state_[word]; }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace wsd

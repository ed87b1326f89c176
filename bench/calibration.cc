// The machine's speed, measured inside every benchmark suite (this file is linked into each
// wsd_*_bench, see bench/CMakeLists.txt) so that its repetitions interleave with the suite's own
// cases in the same process and see the same machine state. The regression gate divides a case's
// time by the compute-bound kernel's time of the same suite process, so a uniformly slower
// machine is no regression; the memory-bound kernel is recorded and reported beside it
// (docs/gate.md, "Unpaired time mode", says why it is not divided by). Fixed kernels no wsd change touches:
//
//   BM_CalibrationThroughput  sin(x) exp(-x) summed over 4096 independent values, 16 times
//                             (compute-bound, throughput of the floating-point ports, data in L1;
//                             it slows down with wsd's kernels when the virtual CPU shares its
//                             core, which a latency-bound chain does not)
//   BM_CalibrationMemory      the sum of a 64 MiB array read with a 64-byte stride (one load per
//                             cache line: bandwidth- and latency-bound, far larger than any cache)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace wsd {
namespace {

void BM_CalibrationThroughput(benchmark::State& state) {
  constexpr int kValues = 4096, kPasses = 16;
  std::vector<double> x(kValues);
  for (int i = 0; i < kValues; ++i) x[i] = 1e-3 * i;
  for (auto _ : state) {
    double sum = 0.0;
    for (int pass = 0; pass < kPasses; ++pass) {
      for (int i = 0; i < kValues; ++i) sum += std::sin(x[i] + pass) * std::exp(-x[i]);
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_CalibrationThroughput)->Unit(benchmark::kMillisecond);

void BM_CalibrationMemory(benchmark::State& state) {
  constexpr std::size_t kDoubles = (64u << 20) / sizeof(double);
  constexpr std::size_t kStride = 64 / sizeof(double);
  std::vector<double> data(kDoubles, 1.0);
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < kDoubles; i += kStride) sum += data[i];
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_CalibrationMemory)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wsd

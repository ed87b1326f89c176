// The machine's speed, recorded in every time-mode run so the regression gate compares
// calibrated times (case time / calibration time) and a uniformly slower machine is no
// regression (README, "Regression gate"). Two fixed kernels that no wsd change touches:
//
//   BM_CalibrationCompute  a dependent chain of 2^22 multiply-adds and square roots on one
//                          double (latency-bound floating point, no memory traffic)
//   BM_CalibrationMemory   the sum of a 64 MiB array read with a 64-byte stride (one load per
//                          cache line: bandwidth- and latency-bound, far larger than any cache)
//
// Run: build/bench/wsd_calibration_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace wsd {
namespace {

void BM_CalibrationCompute(benchmark::State& state) {
  constexpr int kSteps = 1 << 22;
  for (auto _ : state) {
    double x = 0.5;
    for (int i = 0; i < kSteps; ++i) x = std::sqrt(x * 1.000001 + 0.25);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_CalibrationCompute)->Unit(benchmark::kMillisecond);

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

BENCHMARK_MAIN();

// Reach maps (reach/reach_map.h): samples per second of the whole build — sampling, FK, the
// manipulability weight, position binning and, with orientation cells, the capability binning.
// Run: build/bench/wsd_reach_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/reach/reach_map.h"

namespace wsd {
namespace {

void BM_ReachMap(benchmark::State& state, const std::string& robot) {
  const Chain chain = ResolveRobot(robot);
  ReachMapOptions options;
  options.cell = 0.05;
  options.samples = state.range(0);
  options.orientation_cells = state.range(1);
  for (auto _ : state) benchmark::DoNotOptimize(BuildReachMap(chain, options));
  state.SetItemsProcessed(state.iterations() * options.samples);
}
BENCHMARK_CAPTURE(BM_ReachMap, ur10e, std::string("ur10e"))
    ->Args({20000000, 0})
    ->Args({20000000, 72})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The batched kernels alone, one thread, 256 configurations per call: the tool point (BatchPositions)
// against the point and the manipulability weight (BatchPoseWeights), with and without the rotation.
void BM_BatchKernel(benchmark::State& state, const std::string& robot, int mode) {
  const Chain chain = ResolveRobot(robot);
  constexpr int kCount = 256;
  std::vector<double> theta(chain.dof() * kCount), x(kCount), y(kCount), z(kCount), w(kCount);
  std::vector<std::vector<double>> rotation(9, std::vector<double>(kCount));
  double* rows[9];
  for (int e = 0; e < 9; ++e) rows[e] = rotation[e].data();
  Xoshiro256 random(1);
  for (double& value : theta) value = -M_PI + 2 * M_PI * random.Uniform();
  BatchPoseWeights weights(chain, kCount);
  for (auto _ : state) {
    if (mode == 0) {
      BatchPositions(chain, theta.data(), kCount, kCount, x.data(), y.data(), z.data());
    } else {
      weights.Compute(theta.data(), kCount, kCount, x.data(), y.data(), z.data(), w.data(), mode == 2 ? rows : nullptr);
    }
    benchmark::DoNotOptimize(x.data());
    benchmark::DoNotOptimize(w.data());
  }
  state.SetItemsProcessed(state.iterations() * kCount);
}
BENCHMARK_CAPTURE(BM_BatchKernel, ur10e_positions, std::string("ur10e"), 0);
BENCHMARK_CAPTURE(BM_BatchKernel, ur10e_weights, std::string("ur10e"), 1);
BENCHMARK_CAPTURE(BM_BatchKernel, ur10e_weights_rotation, std::string("ur10e"), 2);

}  // namespace
}  // namespace wsd

BENCHMARK_MAIN();

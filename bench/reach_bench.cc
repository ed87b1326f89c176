// Reach maps (reach/reach_map.h): samples per second of the whole build — sampling, FK, the
// manipulability weight, position binning and, with orientation cells, the capability binning.
// The damped-least-squares IK reference (reach/dls_reach.h): poses per second, on poses made by FK
// inside the limits (reachable) and on uniform poses of the reach box (mostly not).
// Run: build/bench/wsd_reach_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "wsd/core/rng.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/kinematics/reach_box.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/reach/dls_reach.h"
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

// One thread, 1000 poses per iteration with Haar rotations; WSD_SOURCE_DIR's panda.yaml.
void BM_DlsReach(benchmark::State& state, bool reachable) {
  const Chain chain = ResolveRobot(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.yaml");
  const DlsReach dls(chain);
  const ReachBox box = ChainReachBox(chain);
  Xoshiro256 random(3);
  std::vector<Eigen::Vector3d> points(1000);
  std::vector<Eigen::Matrix3d> rotations(1000);
  for (size_t i = 0; i < points.size(); ++i) {
    if (reachable) {
      Eigen::VectorXd q(chain.dof());
      for (int j = 0; j < chain.dof(); ++j)
        q[j] = chain.joint(j).lower + (chain.joint(j).upper - chain.joint(j).lower) * random.Uniform();
      const Eigen::Isometry3d pose = chain.Pose(q);
      points[i] = pose.translation();
      rotations[i] = pose.linear();
    } else {
      for (int a = 0; a < 3; ++a) points[i][a] = box.lower[a] + (box.upper[a] - box.lower[a]) * random.Uniform();
      rotations[i] = HaarRotation(&random);
    }
  }
  long long reached = 0;
  for (auto _ : state)
    for (size_t i = 0; i < points.size(); ++i) reached += dls.Reaches(points[i], rotations[i], i);
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(points.size()));
  state.counters["reached"] = static_cast<double>(reached) / (state.iterations() * points.size());
}
BENCHMARK_CAPTURE(BM_DlsReach, panda_reachable, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DlsReach, panda_uniform, false)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wsd

BENCHMARK_MAIN();

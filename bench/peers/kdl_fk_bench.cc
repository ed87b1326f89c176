// URDF robots: orocos-KDL's ChainFkSolverPos_recursive (the FK peer) against wsd's batched FK on
// the same URDFs, in the same run — items are end-effector positions, so items_per_second compares
// per position — and, beside them, loading a URDF and the exact moments of the 7-joint Panda.
//   build/bench/wsd_kdl_fk_bench
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <stdexcept>

#include "wsd/core/rng.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/kinematics/urdf_robot.h"
#include "wsd/moments/moment_recursion.h"

namespace {

constexpr int kConfigurations = 4096;

struct Robot {
  std::string file, base, tip;
};

Robot RobotNamed(const std::string& name) {
  const std::string folder = std::string(WSD_SOURCE_DIR) + "/configs/robots/";
  if (name == "ur10e") return {folder + "ur10e.urdf", "base_link", "flange"};
  return {folder + "panda.urdf", "panda_link0", "panda_link8"};
}

// Joint-major random configurations within the limits.
std::vector<double> Configurations(const wsd::Chain& chain) {
  wsd::Xoshiro256 random(5);
  std::vector<double> theta(static_cast<size_t>(chain.dof()) * kConfigurations);
  for (int i = 0; i < chain.dof(); ++i)
    for (int s = 0; s < kConfigurations; ++s)
      theta[static_cast<size_t>(i) * kConfigurations + s] =
          chain.joint(i).lower + (chain.joint(i).upper - chain.joint(i).lower) * random.Uniform();
  return theta;
}

void BM_WsdBatchedFk(benchmark::State& state, const std::string& name) {
  const Robot robot = RobotNamed(name);
  wsd::UrdfOptions options;
  options.base = robot.base;
  options.tip = robot.tip;
  const wsd::Chain chain = wsd::LoadUrdfFile(robot.file, options);
  const std::vector<double> theta = Configurations(chain);
  std::vector<double> x(kConfigurations), y(kConfigurations), z(kConfigurations);
  for (auto _ : state) {
    wsd::BatchPositions(chain, theta.data(), kConfigurations, kConfigurations, x.data(), y.data(), z.data());
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kConfigurations);
}

void BM_KdlFk(benchmark::State& state, const std::string& name) {
  const Robot robot = RobotNamed(name);
  KDL::Tree tree;
  KDL::Chain kdl;
  if (!kdl_parser::treeFromFile(robot.file, tree) || !tree.getChain(robot.base, robot.tip, kdl)) {
    state.SkipWithError("kdl_parser could not load the URDF");
    return;
  }
  wsd::UrdfOptions options;
  options.base = robot.base;
  options.tip = robot.tip;
  const wsd::Chain chain = wsd::LoadUrdfFile(robot.file, options);
  const std::vector<double> theta = Configurations(chain);
  KDL::ChainFkSolverPos_recursive solver(kdl);
  KDL::JntArray q(kdl.getNrOfJoints());
  KDL::Frame frame;
  double sum = 0.0;
  for (auto _ : state) {
    for (int s = 0; s < kConfigurations; ++s) {
      for (int i = 0; i < chain.dof(); ++i) q(i) = theta[static_cast<size_t>(i) * kConfigurations + s];
      solver.JntToCart(q, frame);
      sum += frame.p.x();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kConfigurations);
}

void BM_LoadUrdf(benchmark::State& state, const std::string& name) {
  const Robot robot = RobotNamed(name);
  wsd::UrdfOptions options;
  options.base = robot.base;
  options.tip = robot.tip;
  for (auto _ : state) benchmark::DoNotOptimize(wsd::LoadUrdfFile(robot.file, options).dof());
}

void BM_ExactMoments(benchmark::State& state, const std::string& name) {
  const Robot robot = RobotNamed(name);
  wsd::UrdfOptions options;
  options.base = robot.base;
  options.tip = robot.tip;
  const wsd::Chain chain = wsd::LoadUrdfFile(robot.file, options);
  const int order = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        wsd::ChainMoments(chain, order, wsd::UniformCharacteristics(chain, order)).values().data());
  }
}

BENCHMARK_CAPTURE(BM_LoadUrdf, ur10e, std::string("ur10e"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LoadUrdf, panda, std::string("panda"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExactMoments, panda, std::string("panda"))->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExactMoments, ur10e, std::string("ur10e"))->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_WsdBatchedFk, ur10e, std::string("ur10e"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KdlFk, ur10e, std::string("ur10e"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_WsdBatchedFk, panda, std::string("panda"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_KdlFk, panda, std::string("panda"))->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

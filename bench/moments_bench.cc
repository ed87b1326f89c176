// Moment back ends on the same work: `exact` (the reference) and `monte-carlo` (FK + moment
// accumulation), in samples per second. Run: build/bench/wsd_moments_bench
#include <benchmark/benchmark.h>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

Chain Robot(const std::string& name) { return ResolveRobot(name); }

void BM_Exact(benchmark::State& state, const std::string& robot) {
  const Chain chain = Robot(robot);
  const auto backend = MomentBackend::Create("exact");
  const int order = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(backend->Compute(chain, order));
}
BENCHMARK_CAPTURE(BM_Exact, ur10e, std::string("ur10e"))->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Exact, planar8, std::string("planar-8"))->Arg(8)->Unit(benchmark::kMicrosecond);

// FK plus accumulation of every moment to `order` (and its square, for the standard errors); with
// the manipulability weight also the pose Jacobian's sqrt(det(J J^T)) of every sample.
void BM_MonteCarlo(benchmark::State& state, const std::string& robot, const std::string& sampler,
                   const std::string& weight = "none") {
  const Chain chain = Robot(robot);
  const long long samples = state.range(1);
  const auto backend =
      MomentBackend::Create("monte-carlo", {{"samples", samples}, {"sampler", sampler}, {"weight", weight}});
  const int order = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(backend->Compute(chain, order));
  state.SetItemsProcessed(state.iterations() * samples);
}
BENCHMARK_CAPTURE(BM_MonteCarlo, ur10e_pseudo, std::string("ur10e"), std::string("pseudo"))
    ->Args({4, 4000000})
    ->Args({8, 1000000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_MonteCarlo, ur10e_pseudo_weighted, std::string("ur10e"), std::string("pseudo"),
                  std::string("manipulability"))
    ->Args({4, 4000000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_MonteCarlo, ur10e_sobol, std::string("ur10e"), std::string("sobol"))
    ->Args({4, 4000000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace wsd

BENCHMARK_MAIN();

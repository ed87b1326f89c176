// The maximum-entropy density: fit time on ur10e (exact moments, Newton, automatic grid) at orders
// 4, 6 and 8, the dual's quadrature alone, log-density throughput at order 8, and exact draws per
// second at orders 6 and 8 (the sampler's envelope built once, then 10^5 draws per iteration), one
// thread.
#include <benchmark/benchmark.h>

#include "wsd/density/maxent_density.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

MaxEntOptions Order(int order) {
  MaxEntOptions options;
  options.order = order;
  return options;
}

// The whole fit: exact moments, the reach box, Newton with grid refinement and validation.
void BM_MaxEntFit(benchmark::State& state) {
  const Chain chain = ResolveRobot("ur10e");
  const MaxEntOptions options = Order(static_cast<int>(state.range(0)));
  int nodes = 0;
  for (auto _ : state) {
    const MaxEntFit fit = FitMaxEntDensity(chain, options);
    if (!fit.solution.ok()) state.SkipWithError(fit.solution.message.c_str());
    nodes = fit.solution.nodes;
  }
  state.counters["nodes"] = nodes;
}
BENCHMARK(BM_MaxEntFit)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

// log p (and its gradient) of the order-8 ur10e density at 2^20 workspace points.
void BM_MaxEntLogDensity(benchmark::State& state) {
  const Chain chain = ResolveRobot("ur10e");
  const MaxEntFit fit = FitMaxEntDensity(chain, Order(8));
  if (!fit.density) {
    state.SkipWithError(fit.solution.message.c_str());
    return;
  }
  const Eigen::MatrixXd points = SampleWorkspace(chain, 1 << 20, 5);
  Eigen::MatrixXd gradient;
  const bool with_gradient = state.range(0) != 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        (with_gradient ? fit.density->LogDensitiesAndGradients(points, &gradient) : fit.density->LogDensities(points))
            .data());
  }
  state.SetItemsProcessed(state.iterations() * points.rows());
}
BENCHMARK(BM_MaxEntLogDensity)->ArgName("gradient")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// One log p call at a time (the planners' J2 cost).
void BM_MaxEntDensityPoint(benchmark::State& state) {
  const Chain chain = ResolveRobot("ur10e");
  const MaxEntFit fit = FitMaxEntDensity(chain, Order(8));
  if (!fit.density) {
    state.SkipWithError(fit.solution.message.c_str());
    return;
  }
  const Eigen::MatrixXd points = SampleWorkspace(chain, 1024, 6);
  long long i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fit.density->LogDensity(points.row(i & 1023).transpose()));
    ++i;
  }
}
BENCHMARK(BM_MaxEntDensityPoint);

// Exact draws of the ur10e density (maxent_sampler.h): the envelope is built by the first Sample
// call, outside the timing; each iteration then draws 10^5 points. Items per second are draws per
// second.
void BM_MaxEntSample(benchmark::State& state) {
  const Chain chain = ResolveRobot("ur10e");
  const MaxEntFit fit = FitMaxEntDensity(chain, Order(static_cast<int>(state.range(0))));
  if (!fit.density) {
    state.SkipWithError(fit.solution.message.c_str());
    return;
  }
  fit.density->Sample(1, 1);
  constexpr long long kDraws = 100000;
  std::uint64_t seed = 2;
  for (auto _ : state) benchmark::DoNotOptimize(fit.density->Sample(kDraws, seed++).data());
  state.SetItemsProcessed(state.iterations() * kDraws);
}
BENCHMARK(BM_MaxEntSample)->ArgName("order")->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace wsd

BENCHMARK_MAIN();

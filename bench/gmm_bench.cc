// Mixture evaluation throughput, AGM-HOM fit time and EM time on ur10e.
#include <benchmark/benchmark.h>

#include "wsd/density/density_method.h"
#include "wsd/gmm/em.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {
namespace {

void BM_MixtureLogDensity(benchmark::State& state) {
  const Chain chain = ResolveRobot("ur10e");
  const GaussianMixture mixture = *CreateDensityMethod(chain)->Estimate(chain, nullptr).density->mixture();  // 36, 3-D
  const Eigen::MatrixXd points = SampleWorkspace(chain, state.range(0), 5);
  for (auto _ : state) benchmark::DoNotOptimize(mixture.LogDensities(points).data());
  state.SetItemsProcessed(state.iterations() * points.rows());
}
BENCHMARK(BM_MixtureLogDensity)->Arg(1 << 20)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AgmHomFit(benchmark::State& state) {
  const Chain chain = ResolveRobot("ur10e");
  const auto method = CreateDensityMethod(chain, "agm-hom", {{"order", state.range(0)}, {"depth", state.range(1)}});
  for (auto _ : state) benchmark::DoNotOptimize(method->Estimate(chain, nullptr).seconds);
}
BENCHMARK(BM_AgmHomFit)
    ->Args({4, 1})
    ->Args({4, 2})
    ->Args({4, 3})
    ->Args({6, 2})
    ->Args({6, 3})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Em36(benchmark::State& state) {
  const Eigen::MatrixXd samples = SampleWorkspace(ResolveRobot("ur10e"), 200000, 1);
  for (auto _ : state) benchmark::DoNotOptimize(FitEm(samples, EmOptions{}).iterations);
}
BENCHMARK(BM_Em36)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace wsd

BENCHMARK_MAIN();

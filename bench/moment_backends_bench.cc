// Moment back ends on the same work (docs/mathematics.md, "Moment back ends"), one benchmark per (robot, back end,
// order, options), registered at run time from the table below. Targets: cut-joint:6 on ur10e
// <= 1 ms; cut:K and gauss-legendre:m within 2× of exact; convolution on ur10e at 64³ <= 2 s and
// planar-3 at 256² <= 0.2 s. Each benchmark reports its max relative error per order against
// exact as counters err_1 … err_D, and the work (evaluations).
//
//   build-quad/bench/wsd_moment_backends_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {
namespace {

struct Case {
  std::string robot, backend;
  int order;
  int cells = 64;
};

const std::vector<Case>& Cases() {
  static const std::vector<Case> cases = {
      {"ur10e", "exact", 4},
      {"ur10e", "exact", 8},
      {"ur10e", "gauss-legendre:8", 4},
      {"ur10e", "gauss-legendre:16", 4},
      {"ur10e", "gauss-legendre:16", 8},
      {"ur10e", "cut:4", 4},
      {"ur10e", "cut:6", 4},
      {"ur10e", "cut:8", 4},
      {"ur10e", "cut:8", 8},
      {"ur10e", "cut-joint:4", 4},
      {"ur10e", "cut-joint:6", 4},
      {"ur10e", "cut-joint:6", 8},
      {"ur10e", "monte-carlo", 4},
      {"ur10e", "convolution", 2, 64},
      {"ur10e", "convolution", 4, 32},
      {"planar-3", "exact", 4},
      {"planar-3", "cut:6", 4},
      {"planar-3", "convolution", 4, 256},
  };
  return cases;
}

void RunCase(benchmark::State& state, const Case& item) {
  const Chain chain = ResolveRobot(item.robot);
  const OptionValues options =
      item.backend == "convolution" ? OptionValues{{"cells", static_cast<long long>(item.cells)}} : OptionValues{};
  const auto backend = MomentBackend::Create(item.backend, options);
  const MomentSet reference = MomentBackend::Create("exact")->Compute(chain, item.order).moments;
  MomentResult result = backend->Compute(chain, item.order);  // generates and caches any rule first
  for (auto _ : state) {
    result = backend->Compute(chain, item.order);
    benchmark::DoNotOptimize(result.moments.values().data());
  }
  const std::vector<double> errors = MaxRelativeErrorPerOrder(result.moments, reference);
  for (size_t d = 0; d < errors.size(); ++d) state.counters["err_" + std::to_string(d + 1)] = errors[d];
  state.counters["evaluations"] = static_cast<double>(result.evaluations);
}

}  // namespace
}  // namespace wsd

int main(int argc, char** argv) {
  for (const wsd::Case& item : wsd::Cases()) {
    std::string name = item.robot + "/" + item.backend + "/D" + std::to_string(item.order);
    if (item.backend == "convolution") name += "/cells" + std::to_string(item.cells);
    auto* benchmark =
        benchmark::RegisterBenchmark(name.c_str(), [item](benchmark::State& state) { wsd::RunCase(state, item); });
    benchmark->Unit(benchmark::kMicrosecond);
    if (item.backend == "convolution") benchmark->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

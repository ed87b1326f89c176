// Fixed, representative workloads for the instruction-count regression gate: one per case, the
// same library calls the benchmark suites make, with fixed sizes and seeds so that a run under
// `valgrind --tool=callgrind --collect-atstart=no` with WSD_THREADS=1 counts the same
// instructions every time. Only the workload itself is counted (CALLGRIND_TOGGLE_COLLECT around
// it); robot presets, sample sets and the PASS scene are built before collection starts.
//
//   wsd_workloads --list          the case names, one per line
//   wsd_workloads --case NAME     runs one case once and prints its result checksum
//
// Cases: exact-moments (ur10e, order 8), monte-carlo (ur10e, 1e5 pseudo-random samples, order 8),
// monte-carlo-weighted (the same at order 4 with the manipulability weight), reach-map (the
// weighted solution-count and capability map of ur10e: 10 cm cells, 72 orientation cells, 1e5
// samples), convolution (ur10e, 32³ grid, order 4), agm-hom (ur10e, D = 4, s = 2, ceres), em (36 components
// on 20000 fixed ur10e samples), maxent (ur10e, D = 6, then log p at 1e5 points), rrt-star (1000 J2
// iterations on the PASS task).
#include <valgrind/callgrind.h>

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "wsd/density/density_method.h"
#include "wsd/gmm/em.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/monte_carlo_backend.h"
#include "wsd/planning/plan.h"
#include "wsd/reach/reach_map.h"

namespace wsd {
namespace {

// A case prepares its inputs, then returns the counted part: a function whose result (a number
// derived from the output) is printed so that the work cannot be optimised away.
using Workload = std::function<double()>;
using Case = std::function<Workload()>;

Workload Moments(const std::string& robot, const std::string& backend_name, int order, const OptionValues& options) {
  const Chain chain = ResolveRobot(robot);
  std::shared_ptr<const MomentBackend> backend = MomentBackend::Create(backend_name, options);
  return [chain, backend, order] { return backend->Compute(chain, order).moments.values().sum(); };
}

Workload ReachMapCase() {
  const Chain chain = ResolveRobot("ur10e");
  ReachMapOptions options;
  options.cell = 0.1;
  options.samples = 100000;
  return [chain, options] {
    const ReachMap map = BuildReachMap(chain, options);
    double sum = 0.0;
    for (long long c = 0; c < map.grid.size(); ++c) sum += map.SolutionCount(c);
    return sum;
  };
}

Workload AgmHom() {
  const Chain chain = ResolveRobot("ur10e");
  return [chain] {
    const OptionValues options = {{"order", 4LL}, {"depth", 2LL}, {"fitter", std::string("ceres")}};
    return CreateDensityMethod(chain, "agm-hom", options)
        ->Estimate(chain, nullptr)
        .density->LogDensities(Eigen::MatrixXd::Zero(1, 3))
        .sum();
  };
}

// The maximum-entropy density of ur10e's exact moments to order 6 (Newton, automatic rule), then
// log p at 100000 fixed workspace points.
Workload MaxEnt() {
  const Chain chain = ResolveRobot("ur10e");
  const Eigen::MatrixXd points = SampleWorkspace(chain, 100000, 2);
  return [chain, points] {
    return CreateDensityMethod(chain, "maxent", {{"order", 6LL}})
        ->Estimate(chain, nullptr)
        .density->LogDensities(points)
        .sum();
  };
}

Workload Em() {
  const Eigen::MatrixXd samples = SampleWorkspace(ResolveRobot("ur10e"), 20000, 1);
  return [samples] { return FitEm(samples, EmOptions{}).log_likelihood.back(); };
}

// The PASS task with the assumed scene of experiments/pass_ur10e, planned under J2 (γ = 0.3).
Workload RrtStar() {
  TaskPlaneOptions plane_options;
  plane_options.plane_z = 0.4452;
  plane_options.start_joints = Ur10eStartJoints();
  auto plane = std::make_shared<TaskPlaneModel>(
      ResolveRobot("ur10e"), plane_options,
      Scene({Obstacle::Disc(0, 0, 0.3), Obstacle::Box(0, -0.95, 0.6, 0.5), Obstacle::Box(0, 1.05, 0.5, 0.4),
             Obstacle::Box(-0.75, 0.75, 0.35, 0.35)}));
  const Chain ur10e = ResolveRobot("ur10e");
  const auto field =
      std::make_shared<WorkspaceDensityField>(CreateDensityMethod(ur10e)->Estimate(ur10e, nullptr).density);
  auto density =
      std::make_shared<NormalisedField>(field, field->LogValue(Eigen::Vector3d(0.0, 0.0, plane_options.plane_z)));
  return [plane, density] {
    const ObjectiveSpec objective = DensityObjective(0.3, J2Form::kNode, 0.1);
    PlanOptions options;
    options.iterations = 1000;
    const GoalDisc goal{Eigen::Vector2d(1.28, 0.17), 0.1};
    return PlanOnTaskPlane(*plane, goal, objective, objective, density.get(), options, 1).tree.size();
  };
}

const std::map<std::string, Case>& Cases() {
  static const std::map<std::string, Case> cases = {
      {"exact-moments", [] { return Moments("ur10e", "exact", 8, {}); }},
      {"monte-carlo",
       [] {
         return Moments("ur10e", "monte-carlo", 8, {{"samples", 100000LL}});
       }},
      {"monte-carlo-weighted",
       [] {
         return Moments("ur10e", "monte-carlo", 4, {{"samples", 100000LL}, {"weight", std::string("manipulability")}});
       }},
      {"reach-map", ReachMapCase},
      {"convolution",
       [] {
         return Moments("ur10e", "convolution", 4, {{"cells", 32LL}});
       }},
      {"agm-hom", AgmHom},
      {"em", Em},
      {"maxent", MaxEnt},
      {"rrt-star", RrtStar},
  };
  return cases;
}

int Usage() {
  std::fprintf(stderr, "usage: wsd_workloads --list | --case NAME\n");
  return 2;
}

}  // namespace
}  // namespace wsd

int main(int argc, char** argv) {
  const auto& cases = wsd::Cases();
  if (argc == 2 && std::string(argv[1]) == "--list") {
    for (const auto& [name, unused] : cases) std::printf("%s\n", name.c_str());
    return 0;
  }
  if (argc != 3 || std::string(argv[1]) != "--case") return wsd::Usage();
  const auto found = cases.find(argv[2]);
  if (found == cases.end()) {
    std::fprintf(stderr, "wsd_workloads: --case: unknown case '%s' (wsd_workloads --list names them)\n", argv[2]);
    return 2;
  }
  const wsd::Workload workload = found->second();
  CALLGRIND_TOGGLE_COLLECT;
  const double checksum = workload();
  CALLGRIND_TOGGLE_COLLECT;
  std::printf("%s %.17g\n", found->first.c_str(), checksum);
  return 0;
}

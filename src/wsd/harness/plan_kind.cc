// The run plan of `kind: plan` (docs/formats.md, "kind: plan"): one run per objective × planner ×
// seed of a PlanExperiment, its rows (PlanResultColumns and the anytime costs) and, with artifacts,
// its path, tree, cost and trajectory files.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/core/interrupt.h"
#include "wsd/core/timing.h"
#include "wsd/harness/plan_artifacts.h"
#include "wsd/harness/plan_choices.h"
#include "wsd/harness/plan_experiment.h"
#include "wsd/planning/path_metrics.h"

namespace wsd {
namespace {

// The last columns of PlanResultColumns: scene, first_solution_time_s, memory_mb, anytime.
constexpr size_t kAnytimeColumns = 4;

class PlanKindPlan : public RunPlan {
 public:
  PlanKindPlan(const ConfigNode& config, std::string point_tag)
      : experiment_(PlanExperiment::Parse(config)), point_tag_(std::move(point_tag)) {}

  long long size() const override {
    return RunCountProduct(RunCountProduct(static_cast<long long>(experiment_.objectives.size()),
                                           static_cast<long long>(experiment_.planners.size())),
                           static_cast<long long>(experiment_.seeds.size()));
  }
  std::vector<std::string> ParameterColumns() const override { return PlanParameterColumns(); }
  std::vector<std::string> ResultColumns() const override {
    std::vector<std::string> columns = PlanResultColumns();
    for (const double time : experiment_.anytime_s) columns.push_back("cost_at_" + FormatNumber(time) + "s");
    return columns;
  }
  std::vector<std::string> Describe(long long index) const override {
    const ObjectiveSpec& spec = Spec(index);
    return {spec.name, FormatNumber(spec.gamma), FormName(spec.form), PlannerText(Planner(index)),
            std::to_string(Seed(index))};
  }

  RunResult Run(long long index, const ExperimentContext& context) override {
    double setup_seconds = 0.0;
    if (!prepared_) {
      const Stopwatch watch;
      experiment_.PrepareDensity();
      // Without artifacts (benchmarks, whose sweep points differ in their scene) rows.csv is all.
      if (experiment_.artifacts) {
        if (experiment_.task_plane)
          WriteDensityPlane(experiment_, context.out_dir + "/" + PointFile("density_plane.csv"));
        WriteFileAtomically(context.out_dir + "/" + PointFile("summary.json"), SummaryJson(experiment_));
      }
      prepared_ = true;
      setup_seconds = watch.Seconds();
    }
    const ObjectiveSpec& spec = Spec(index);
    const std::uint64_t seed = Seed(index);
    const NormalisedField* density = experiment_.normalised.get();
    PlanOptions options = experiment_.options;
    options.planner = Planner(index);
    RunResult run;
    PlanResult result;
    try {
      result = experiment_.task_plane ? PlanOnTaskPlane(*experiment_.plane, experiment_.goal, spec,
                                                        experiment_.evaluation_j2, density, options, seed)
                                      : PlanInJointSpace(*experiment_.joint_problem, spec, experiment_.evaluation_j2,
                                                         density, options, seed);
    } catch (const InputError&) {
      throw;
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& error) {  // a planner's own exception (OMPL's LazyPRM* throws some)
      run.status = "failed";
      run.error = error.what();
      run.values.assign(PlanResultColumns().size() - kAnytimeColumns, "");
      AppendAnytime(result, &run.values);
      return run;
    }
    if (result.outcome == PlanOutcome::kUnsupported) {
      run.status = "unsupported";
      run.error = result.message;
      run.values.assign(PlanResultColumns().size() - kAnytimeColumns, "");  // no metrics
      AppendAnytime(result, &run.values);
      return run;
    }
    const PathMetrics metrics = EvaluatePath(experiment_.chain, result.dense, result.nodes, experiment_.evaluation_j2,
                                             density, experiment_.spacing);
    const std::string stem = (point_tag_.empty() ? "" : point_tag_ + "_") + experiment_.RunStem(index);
    std::vector<std::string> trajectory = {"", "", ""};
    if (experiment_.artifacts) {
      WritePathArtifacts(experiment_, result, stem, context.out_dir);
      trajectory = SimulatePath(experiment_, result, stem, context.out_dir);
    }
    run.status = result.reached() ? "ok" : "unreached";
    run.values = {result.reached() ? "1" : "0",
                  StopName(result.stopped_by),
                  Value(metrics.j1),
                  Value(metrics.j2),
                  Value(metrics.j2_nodes),
                  Value(metrics.j2_integral),
                  Value(result.cost),
                  std::to_string(metrics.waypoints),
                  std::to_string(result.nodes.size()),
                  Value(metrics.length),
                  Value(metrics.min_radius),
                  Value(metrics.mean_radius),
                  Value(metrics.mean_density),
                  Value(metrics.mean_manipulability),
                  Value(metrics.min_manipulability),
                  Value(metrics.mean_inverse_condition),
                  FormatNumber(result.seconds),
                  result.iterations >= 0 ? std::to_string(result.iterations) : "",
                  std::to_string(result.tree.size()),
                  trajectory[0],
                  trajectory[1],
                  trajectory[2],
                  OutcomeName(result.outcome),
                  FormatNumber(setup_seconds)};
    AppendAnytime(result, &run.values);
    return run;
  }

 private:
  // The columns after PlanResultColumns' first ones: scene, first solution, memory, the anytime
  // curve ("t:cost;…") and the best cost at each of experiment.anytime_s.
  void AppendAnytime(const PlanResult& result, std::vector<std::string>* values) const {
    std::string curve;
    for (const AnytimePoint& point : result.anytime)
      curve += (curve.empty() ? "" : ";") + FormatNumber(point.seconds) + ":" + FormatNumber(point.cost);
    values->insert(values->end(),
                   {experiment_.scene_name, Value(result.first_solution_s), Value(result.memory_mb), curve});
    for (const double time : experiment_.anytime_s) {
      double best = NAN;
      for (const AnytimePoint& point : result.anytime)
        if (point.seconds <= time) best = point.cost;
      values->push_back(Value(best));
    }
  }
  const PlannerChoice& Planner(long long index) const { return experiment_.planners[experiment_.RunPlanner(index)]; }
  const ObjectiveSpec& Spec(long long index) const { return experiment_.RunObjective(index); }
  std::uint64_t Seed(long long index) const { return experiment_.RunSeed(index); }

  PlanExperiment experiment_;
  std::string point_tag_;  // "point<k>" in a sweep of several points, else empty
  // `name` with the point tag before its extension ("summary.json" -> "summary_point1.json").
  std::string PointFile(const std::string& name) const {
    if (point_tag_.empty()) return name;
    const size_t dot = name.rfind('.');
    return name.substr(0, dot) + "_" + point_tag_ + name.substr(dot);
  }
  bool prepared_ = false;
};

}  // namespace

std::unique_ptr<RunPlan> MakePlanKindPlan(const ConfigNode& config, const ExperimentContext& context) {
  // Per-run files are named by objective, planner and seed (path_j1_1.csv), summary.json and
  // density_plane.csv by nothing, so the files of a sweep's point k carry "point<k>": path_point<k>_j1_1.csv,
  // summary_point<k>.json, density_plane_point<k>.csv.
  return std::make_unique<PlanKindPlan>(config,
                                        context.sweep_points > 1 ? "point" + std::to_string(context.sweep_point) : "");
}

}  // namespace wsd

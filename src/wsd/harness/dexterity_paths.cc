#include "wsd/harness/dexterity_paths.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/harness/plan_artifacts.h"
#include "wsd/harness/plan_experiment.h"
#include "wsd/harness/records.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/kinematics/dexterity_cost.h"
#include "wsd/planning/path_metrics.h"
#include "wsd/planning/scene.h"
#include "wsd/planning/scene_generator.h"

namespace wsd {
namespace {

using Json = nlohmann::json;

// Every path measure at one waypoint, in PathMeasureNames() order.
class PathScorer {
 public:
  PathScorer(const PlanExperiment& plan, int orientations)
      : plan_(plan),
        dexterity_(plan.chain, plan.plane->options().limits),
        rotations_(SuperFibonacciRotations(orientations)),
        task_rotation_(plan.chain.Pose(plan.plane->options().start_joints).linear()),
        branch_(UrIk(plan.chain).BranchOf(plan.plane->options().start_joints)) {}

  std::vector<double> Score(const MotionSample& sample) const {
    const Eigen::MatrixXd jacobian = plan_.chain.Jacobian(sample.joints);
    const PointDexterity best = dexterity_.At(sample.point, task_rotation_, branch_);
    return {std::exp(plan_.normalised->LogNormalised(sample.point)),
            dexterity_.ReachabilityIndex(sample.point, rotations_),
            static_cast<double>(best.branches),
            Manipulability(jacobian),
            InverseConditionNumber(jacobian),
            best.manipulability,
            best.inverse_condition};
  }

 private:
  const PlanExperiment& plan_;
  UrDexterity dexterity_;
  std::vector<Eigen::Matrix3d> rotations_;
  Eigen::Matrix3d task_rotation_;
  int branch_;
};

// The validated experiment: the plan on its own scene first, then one per entry of `scenes`.
struct DexterityPathsExperiment {
  std::string plan_file;  // `plan` as the config gives it (relative to the config file)
  std::vector<PlanExperiment> plans;
  double spacing = 0.1;
  int orientations = 512;
};

DexterityPathsExperiment FromConfig(const ConfigNode& config) {
  DexterityPathsExperiment experiment;
  config.RequireOnlyKeys({"kind", "name", "description", "plan", "scenes", "scoring"});
  const ConfigNode plan_node = config["plan"];
  experiment.plan_file = plan_node.AsString();
  const std::string plan_path =
      (std::filesystem::path(config.source()).parent_path() / experiment.plan_file).lexically_normal().string();
  if (!IsRegularFile(plan_path)) plan_node.Fail("not a readable plan config");
  const ConfigNode plan_config = ConfigNode::LoadFile(plan_path);
  if (plan_config.Get("kind", "plan") != "plan") plan_config["kind"].Fail("the scored config must be of kind plan");
  const ConfigNode scoring = config["scoring"];
  if (!scoring.IsNull()) scoring.RequireOnlyKeys({"spacing", "orientations"});
  const double spacing = experiment.spacing = scoring.Get("spacing", 0.1);
  if (!(spacing > 0.0)) scoring["spacing"].Fail("must be positive (metres)");
  const int orientations = experiment.orientations =
      scoring.Has("orientations") ? scoring["orientations"].AsInt32() : 512;
  if (orientations < 1) scoring["orientations"].Fail("the orientation set needs at least 1 rotation");

  // The plan's own scene, then every entry of `scenes` in its place; all validated before any fit.
  std::vector<PlanExperiment>& plans = experiment.plans;
  plans.push_back(PlanExperiment::Parse(plan_config));
  const ConfigNode scenes = config["scenes"];
  if (!scenes.IsNull() && !scenes.IsSequence()) scenes.Fail("scenes is a list of scenes (planning/scene.h)");
  for (size_t i = 0; i < scenes.size(); ++i) {
    const ConfigNode scene = scenes[i];
    if (!scene.IsMap() || !scene.Has("name")) scene.Fail("a scene is a map with a name and obstacles or generate");
    if (scene.Has("generate")) {
      scene.RequireOnlyKeys({"name", "generate"});
      SceneGeneratorFromConfig(scene["generate"]);
    } else {
      SceneFromConfig(scene);
    }
    try {
      plans.push_back(PlanExperiment::Parse(plan_config.Replaced("scene", scene, scene.path())));
    } catch (const InputError& error) {
      scene.Fail(error.problem());
    }
  }
  for (size_t i = 0; i < plans.size(); ++i) {
    if (!plans[i].task_plane)
      plan_config["task"].Fail("dexterity paths are scored on the task plane (space: task-plane)");
    if (plans[i].scene_name.empty()) plans[i].scene_name = i == 0 ? "plan" : "scene-" + std::to_string(i);
    for (size_t j = 0; j < i; ++j) {
      if (plans[j].scene_name == plans[i].scene_name) scenes[i - 1]["name"].Fail("scene names must be unique");
    }
    SafeFileName(plans[i].scene_name, config.source(), i == 0 ? "plan" : scenes[i - 1]["name"].path());
  }
  // Every path is scored every `spacing` metres at `orientations` rotations: at most the longest path
  // the plane allows (as plan_experiment.cc bounds its waypoints) per planner, seed and scene.
  const TaskPlaneModel& plane = *plans[0].plane;
  const double longest = plane.rho_max() * (plane.psi_max() - plane.psi_min()) + (plane.rho_max() - plane.rho_min());
  const double paths =
      static_cast<double>(plans.size() * plans[0].objectives.size() * plans[0].planners.size() * plans[0].seeds.size());
  const double waypoints = longest / spacing + 1.0;
  const std::string value = ToText(spacing) + " m, " + ToText(orientations) + " orientations";
  ResourceEstimate per_waypoint = ReachabilityCost(1.0, orientations);
  per_waypoint.operations *= paths;
  CheckResources(per_waypoint, config.source(), "scoring.orientations", value, "the orientation set");
  ResourceEstimate cost = ReachabilityCost(waypoints, orientations);
  cost.bytes += 64.0 * waypoints;  // the resampled path held while it is scored
  cost.operations *= paths;
  CheckResources(cost, config.source(), "scoring.spacing", value,
                 "scoring " + ToText(paths) + " paths of up to " + ToText(waypoints) + " waypoints");
  return experiment;
}

class DexterityPathsPlan : public RunPlan {
 public:
  explicit DexterityPathsPlan(const ConfigNode& config) : experiment_(FromConfig(config)) {}

  long long size() const override {
    const PlanExperiment& first = experiment_.plans[0];
    return static_cast<long long>(experiment_.plans.size() * first.objectives.size() * first.planners.size() *
                                  first.seeds.size());
  }
  std::vector<std::string> ParameterColumns() const override { return {"scene", "objective", "planner", "seed"}; }
  std::vector<std::string> ResultColumns() const override {
    std::vector<std::string> columns = {"reached", "J1", "J2", "length_m", "waypoints"};
    for (const std::string& m : PathMeasureNames()) {
      columns.push_back("mean_" + m);
      columns.push_back("min_" + m);
    }
    columns.insert(columns.end(), {"planning_time_s", "ompl_status"});
    return columns;
  }
  std::vector<std::string> Describe(long long index) const override {
    const Indices at = Decompose(index);
    const PlanExperiment& plan = experiment_.plans[at.scene];
    return {plan.scene_name, plan.objectives[at.objective].name, PlannerText(plan.planners[at.planner]),
            std::to_string(plan.seeds[at.seed])};
  }

  // paths_plan.json, which FinishDexterityPaths reads and every process writes before its first
  // run, with the first run.
  std::vector<std::string> Artifacts(long long index, long long) const override {
    if (index == 0) return {"paths_plan.json"};
    return {};
  }

  RunResult Run(long long index, const ExperimentContext& context) override {
    if (scorers_.empty()) Prepare(context.out_dir);
    const Indices at = Decompose(index);
    const PlanExperiment& plan = experiment_.plans[at.scene];
    const ObjectiveSpec& spec = plan.objectives[at.objective];
    const std::uint64_t seed = plan.seeds[at.seed];
    PlanOptions options = plan.options;
    options.planner = plan.planners[at.planner];
    const PlanResult result =
        PlanOnTaskPlane(*plan.plane, plan.goal, spec, plan.evaluation_j2, plan.normalised.get(), options, seed);
    RunResult run;
    if (result.outcome == PlanOutcome::kUnsupported) {
      run.status = "unsupported";
      run.error = result.message;
      return run;
    }
    const std::string stem = plan.scene_name + "_" + plan.RunStem(spec, at.planner, seed);
    const std::string joints = JointHeader("q", plan.chain.dof());
    std::string path_csv = "x,y,z" + joints + "\n";
    for (const MotionSample& node : result.nodes) path_csv += SampleCsv(node) + "\n";
    WriteFileAtomically(context.out_dir + "/path_" + stem + ".csv", path_csv);
    run.status = result.reached() ? "ok" : "unreached";
    run.values = {result.reached() ? "1" : "0"};
    if (result.reached()) {
      const PathMetrics metrics = EvaluatePath(plan.chain, result.dense, result.nodes, plan.evaluation_j2,
                                               plan.normalised.get(), experiment_.spacing);
      const std::vector<MotionSample> waypoints = ResampleByArcLength(result.dense, experiment_.spacing);
      const std::vector<std::string>& measures = PathMeasureNames();
      std::string text = "x,y,z" + joints;
      for (const std::string& m : measures) text += "," + m;
      text += "\n";
      std::vector<double> sum(measures.size(), 0.0), least(measures.size(), INFINITY);
      for (const MotionSample& waypoint : waypoints) {
        const std::vector<double> score = scorers_[at.scene]->Score(waypoint);
        text += SampleCsv(waypoint);
        for (size_t m = 0; m < measures.size(); ++m) {
          text += "," + FormatNumber(score[m]);
          sum[m] += score[m];
          least[m] = std::min(least[m], score[m]);
        }
        text += "\n";
      }
      WriteFileAtomically(context.out_dir + "/waypoints_" + stem + ".csv", text);
      run.values.insert(run.values.end(), {FormatNumber(metrics.j1), FormatNumber(metrics.j2),
                                           FormatNumber(metrics.length), std::to_string(waypoints.size())});
      for (size_t m = 0; m < measures.size(); ++m) {
        run.values.push_back(FormatNumber(sum[m] / waypoints.size()));
        run.values.push_back(FormatNumber(least[m]));
      }
    } else {
      run.values.resize(ResultColumns().size() - 2);
    }
    run.values.insert(run.values.end(), {FormatNumber(result.seconds), OutcomeName(result.outcome)});
    std::fprintf(stderr, "dexterity-paths: %s %s %s seed %llu: %s\n", plan.scene_name.c_str(), spec.name.c_str(),
                 PlannerText(options.planner).c_str(), static_cast<unsigned long long>(seed), run.status.c_str());
    return run;
  }

 private:
  struct Indices {
    size_t scene, objective, planner, seed;
  };
  // Scenes outermost, then objectives, planners and seeds.
  Indices Decompose(long long index) const {
    const PlanExperiment& first = experiment_.plans[0];
    size_t rest = static_cast<size_t>(index);
    Indices at{};
    at.seed = rest % first.seeds.size();
    rest /= first.seeds.size();
    at.planner = rest % first.planners.size();
    rest /= first.planners.size();
    at.objective = rest % first.objectives.size();
    at.scene = rest / first.objectives.size();
    return at;
  }

  // The density and the jm, jr measures, fitted once for the first scene and shared by every scene;
  // the scorers; paths_plan.json.
  void Prepare(const std::string& out_dir) {
    std::vector<PlanExperiment>& plans = experiment_.plans;
    plans[0].PrepareDensity();
    for (size_t i = 1; i < plans.size(); ++i) {
      plans[i].density = plans[0].density;
      plans[i].normalised = std::make_unique<NormalisedField>(*plans[0].normalised);
      plans[i].density_description = plans[0].density_description;
      plans[i].fields = plans[0].fields;
      plans[i].PrepareDensity();
    }
    for (const PlanExperiment& plan : plans)
      scorers_.push_back(std::make_unique<PathScorer>(plan, experiment_.orientations));
    WriteFileAtomically(out_dir + "/paths_plan.json", PlanJson().dump(2) + "\n");
  }

  // What FinishDexterityPaths needs besides rows.csv; no timings, so every shard writes the same.
  Json PlanJson() const {
    const PlanExperiment& first = experiment_.plans[0];
    Json cases = Json::array(), planners = Json::array(), scenes = Json::array();
    for (const ObjectiveSpec& spec : first.objectives) {
      for (size_t p = 0; p < first.planners.size(); ++p) {
        const std::string& stem = first.planner_stems[p];
        cases.push_back({{"case", spec.name + (stem.empty() ? "" : "_" + stem)},
                         {"objective", spec.name},
                         {"planner", PlannerText(first.planners[p])}});
      }
    }
    for (const PlannerChoice& planner : first.planners) planners.push_back(PlannerText(planner));
    for (const PlanExperiment& plan : experiment_.plans)
      scenes.push_back({{"name", plan.scene_name}, {"obstacles", SceneJson(plan.scene)}});
    const Eigen::Vector3d flange = first.chain.Position(first.plane->options().start_joints);
    return {{"plan", experiment_.plan_file},
            {"scoring", {{"spacing_m", experiment_.spacing}, {"orientations", experiment_.orientations}}},
            {"objectives", Json::parse(ObjectivesJson(first.objectives))},
            {"planners", planners},
            {"cases", cases},
            {"seeds", first.seeds},
            {"scenes", scenes},
            {"measures", Json::parse(first.measures_description)},
            {"goal", {{"center", {first.goal.center.x(), first.goal.center.y()}}, {"radius", first.goal.radius}}},
            {"start_flange", {flange.x(), flange.y(), flange.z()}}};
  }

  DexterityPathsExperiment experiment_;
  std::vector<std::unique_ptr<PathScorer>> scorers_;  // per scene, once prepared
};

}  // namespace

const std::vector<std::string>& PathMeasureNames() {
  static const std::vector<std::string> names = {"density",
                                                 "reachability",
                                                 "branches",
                                                 "manipulability",
                                                 "inverse_condition",
                                                 "manipulability_best",
                                                 "inverse_condition_best"};
  return names;
}

std::unique_ptr<RunPlan> MakeDexterityPathsPlan(const ConfigNode& config, const ExperimentContext&) {
  return std::make_unique<DexterityPathsPlan>(config);
}

}  // namespace wsd

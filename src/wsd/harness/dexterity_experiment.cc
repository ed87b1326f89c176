#include "wsd/harness/dexterity_experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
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

std::string SampleText(const MotionSample& sample) {
  std::string text =
      FormatNumber(sample.point.x()) + "," + FormatNumber(sample.point.y()) + "," + FormatNumber(sample.point.z());
  for (int i = 0; i < sample.joints.size(); ++i) text += "," + FormatNumber(sample.joints[i]);
  return text;
}

double Median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Json Number(double value) { return std::isfinite(value) ? Json(value) : Json(); }

}  // namespace

int RunDexterityPathsKind(const ConfigNode& config, const ExperimentContext& context) {
  config.RequireOnlyKeys({"kind", "name", "description", "plan", "scenes", "scoring"});
  const ConfigNode plan_node = config["plan"];
  const std::string plan_path =
      (std::filesystem::path(config.source()).parent_path() / plan_node.AsString()).lexically_normal().string();
  if (!IsRegularFile(plan_path)) plan_node.Fail("not a readable plan config");
  const ConfigNode plan_config = ConfigNode::LoadFile(plan_path);
  if (plan_config.Get("kind", "plan") != "plan") plan_config["kind"].Fail("the scored config must be of kind plan");
  const ConfigNode scoring = config["scoring"];
  if (!scoring.IsNull()) scoring.RequireOnlyKeys({"spacing", "orientations"});
  const double spacing = scoring.Get("spacing", 0.1);
  if (!(spacing > 0.0)) scoring["spacing"].Fail("must be positive (metres)");
  const int orientations = scoring.Has("orientations") ? scoring["orientations"].AsInt32() : 512;
  if (orientations < 1) scoring["orientations"].Fail("the orientation set needs at least 1 rotation");

  // The plan's own scene, then every entry of `scenes` in its place; all validated before any fit.
  std::vector<PlanExperiment> plans;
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
  {
    const TaskPlaneModel& plane = *plans[0].plane;
    const double longest = plane.rho_max() * (plane.psi_max() - plane.psi_min()) + (plane.rho_max() - plane.rho_min());
    const double paths = static_cast<double>(plans.size() * plans[0].planners.size() * plans[0].seeds.size());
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
  }
  if (!PrepareOutput(context, config)) return 0;

  // The density and the jm, jr measures depend on the robot and the plane only: fitted once.
  plans[0].PrepareDensity();
  for (size_t i = 1; i < plans.size(); ++i) {
    plans[i].density = plans[0].density;
    plans[i].normalised = std::make_unique<NormalisedDensity>(*plans[0].normalised);
    plans[i].density_description = plans[0].density_description;
    plans[i].manipulability = plans[0].manipulability;
    plans[i].reachability = plans[0].reachability;
    plans[i].PrepareDensity();
  }
  const PlanExperiment& first = plans[0];

  const std::vector<std::string>& measures = PathMeasureNames();
  std::vector<std::string> columns = {"scene",   "objective", "planner", "seed",     "status",
                                      "reached", "J1",        "J2",      "length_m", "waypoints"};
  for (const std::string& m : measures) {
    columns.push_back("mean_" + m);
    columns.push_back("min_" + m);
  }
  columns.push_back("planning_seconds");
  const std::vector<std::string> summarised = [&] {
    std::vector<std::string> names = {"J1", "J2"};
    names.insert(names.end(), columns.begin() + 10, columns.end() - 1);
    return names;
  }();
  CsvWriter rows(context.out_dir + "/rows.csv", columns);
  std::string joint_header;
  for (int i = 1; i <= first.chain.dof(); ++i) joint_header += ",q" + std::to_string(i);

  // Per (scene, case) and per case over every scene ("all"), a case an objective (with its planner's
  // stem when there are several planners): each column's values over the paths that reached the goal.
  struct Cell {
    std::map<std::string, std::vector<double>> values;
    int reached = 0, runs = 0;
  };
  std::map<std::string, std::map<std::string, Cell>> cells;
  std::vector<std::string> cases;
  for (const ObjectiveSpec& spec : first.objectives)
    for (const std::string& stem : first.planner_stems) cases.push_back(spec.name + (stem.empty() ? "" : "_" + stem));
  const long long total = static_cast<long long>(plans.size() * cases.size() * first.seeds.size());
  long long done = 0;
  Json scene_list = Json::array();
  for (const PlanExperiment& plan : plans) {
    const PathScorer scorer(plan, orientations);
    for (size_t o = 0; o < plan.objectives.size(); ++o) {
      const ObjectiveSpec& spec = plan.objectives[o];
      for (size_t p = 0; p < plan.planners.size(); ++p) {
        const std::string& name = cases[o * plan.planners.size() + p];
        for (const std::uint64_t seed : plan.seeds) {
          PlanOptions options = plan.options;
          options.planner = plan.planners[p];
          const PlanResult result =
              PlanOnTaskPlane(*plan.plane, plan.goal, spec, plan.evaluation_j2, plan.normalised.get(), options, seed);
          const std::string stem = plan.scene_name + "_" + plan.RunStem(spec, p, seed);
          std::string path_csv = "x,y,z" + joint_header + "\n";
          for (const MotionSample& node : result.nodes) path_csv += SampleText(node) + "\n";
          WriteFileAtomically(context.out_dir + "/path_" + stem + ".csv", path_csv);
          std::vector<std::string> row = {plan.scene_name,
                                          spec.name,
                                          CsvField(PlannerText(options.planner)),
                                          std::to_string(seed),
                                          OutcomeName(result.outcome),
                                          result.reached() ? "1" : "0"};
          Cell* cell[2] = {&cells[plan.scene_name][name], &cells["all"][name]};
          for (Cell* c : cell) ++c->runs;
          if (result.reached()) {
            const PathMetrics metrics = EvaluatePath(plan.chain, result.dense, result.nodes, plan.evaluation_j2,
                                                     plan.normalised.get(), spacing);
            const std::vector<MotionSample> waypoints = ResampleByArcLength(result.dense, spacing);
            std::string text = "x,y,z" + joint_header;
            for (const std::string& m : measures) text += "," + m;
            text += "\n";
            std::vector<double> sum(measures.size(), 0.0), least(measures.size(), INFINITY);
            for (const MotionSample& waypoint : waypoints) {
              const std::vector<double> score = scorer.Score(waypoint);
              text += SampleText(waypoint);
              for (size_t m = 0; m < measures.size(); ++m) {
                text += "," + FormatNumber(score[m]);
                sum[m] += score[m];
                least[m] = std::min(least[m], score[m]);
              }
              text += "\n";
            }
            WriteFileAtomically(context.out_dir + "/waypoints_" + stem + ".csv", text);
            row.insert(row.end(), {FormatNumber(metrics.j1), FormatNumber(metrics.j2), FormatNumber(metrics.length),
                                   std::to_string(waypoints.size())});
            for (Cell* c : cell) {
              ++c->reached;
              c->values["J1"].push_back(metrics.j1);
              c->values["J2"].push_back(metrics.j2);
            }
            for (size_t m = 0; m < measures.size(); ++m) {
              const double mean = sum[m] / waypoints.size();
              row.push_back(FormatNumber(mean));
              row.push_back(FormatNumber(least[m]));
              for (Cell* c : cell) {
                c->values["mean_" + measures[m]].push_back(mean);
                c->values["min_" + measures[m]].push_back(least[m]);
              }
            }
          } else {
            row.resize(columns.size() - 1);
          }
          row.push_back(FormatNumber(result.seconds));
          rows.Row(row);
          std::fprintf(stderr, "[%lld/%lld] %s %s seed %llu: %s\n", ++done, total, plan.scene_name.c_str(),
                       name.c_str(), static_cast<unsigned long long>(seed),
                       result.reached() ? "reached" : OutcomeName(result.outcome));
        }
      }
    }
    scene_list.push_back({{"name", plan.scene_name}, {"obstacles", SceneJson(plan.scene)}});
  }

  // table.csv and table.md: medians over the paths that reached the goal, per scene and over all.
  std::string table_csv = "scene,objective,reached,runs";
  for (const std::string& column : summarised) table_csv += "," + column;
  table_csv += "\n";
  Json table = Json::object(), planners = Json::array();
  std::vector<std::string> scene_order = {"all"};
  for (const PlanExperiment& plan : plans) scene_order.push_back(plan.scene_name);
  for (const std::string& scene : scene_order) {
    for (const std::string& name : cases) {
      Cell& cell = cells[scene][name];
      Json medians = Json::object();
      table_csv += scene + "," + name + "," + std::to_string(cell.reached) + "," + std::to_string(cell.runs);
      for (const std::string& column : summarised) {
        const double median = Median(cell.values[column]);
        medians[column] = Number(median);
        table_csv += "," + FormatNumber(median);
      }
      table_csv += "\n";
      medians["reached"] = cell.reached;
      medians["runs"] = cell.runs;
      table[scene][name] = medians;
    }
  }
  for (const PlannerChoice& planner : first.planners) planners.push_back(PlannerText(planner));
  WriteFileAtomically(context.out_dir + "/table.csv", table_csv);

  auto fixed = [](double value, int digits) {
    if (!std::isfinite(value)) return std::string("–");
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return std::string(text);
  };
  std::string markdown = "Medians over every path that reached the goal (" + std::to_string(plans.size()) +
                         " scenes x " + std::to_string(first.seeds.size()) +
                         " seeds; each path's mean and minimum over waypoints every " + fixed(spacing, 2) +
                         " m; R over " + std::to_string(orientations) + " orientations).\n\n" +
                         "| objective | reached | J1 [rad] | mean p~ | mean R | min R | mean w | min w | mean 1/k |\n"
                         "|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : cases) {
    Cell& cell = cells["all"][name];
    auto median = [&](const char* column) { return Median(cell.values[column]); };
    markdown += "| " + name + " | " + std::to_string(cell.reached) + "/" + std::to_string(cell.runs) + " | " +
                fixed(median("J1"), 2) + " | " + fixed(median("mean_density"), 3) + " | " +
                fixed(median("mean_reachability"), 3) + " | " + fixed(median("min_reachability"), 3) + " | " +
                fixed(median("mean_manipulability"), 3) + " | " + fixed(median("min_manipulability"), 3) + " | " +
                fixed(median("mean_inverse_condition"), 3) + " |\n";
  }
  markdown += "\nPer scene: mean p~ / mean R / mean w (medians over the seeds).\n\n| scene |";
  for (const std::string& name : cases) markdown += " " + name + " |";
  markdown += "\n|---|";
  for (size_t k = 0; k < cases.size(); ++k) markdown += "---|";
  markdown += "\n";
  for (const PlanExperiment& plan : plans) {
    markdown += "| " + plan.scene_name + " |";
    for (const std::string& name : cases) {
      Cell& cell = cells[plan.scene_name][name];
      markdown += " " + fixed(Median(cell.values["mean_density"]), 3) + " / " +
                  fixed(Median(cell.values["mean_reachability"]), 3) + " / " +
                  fixed(Median(cell.values["mean_manipulability"]), 3) + " |";
    }
    markdown += "\n";
  }
  WriteFileAtomically(context.out_dir + "/table.md", markdown);
  std::printf("%s", markdown.c_str());

  const Eigen::Vector3d flange = first.chain.Position(first.plane->options().start_joints);
  const Json summary = {
      {"config", config.source()},
      {"plan", plan_path},
      {"scoring", {{"spacing_m", spacing}, {"orientations", orientations}}},
      {"objectives", Json::parse(ObjectivesJson(first.objectives))},
      {"planners", planners},
      {"seeds", first.seeds},
      {"scenes", scene_list},
      {"table", table},
      {"measures", Json::parse(first.measures_description)},
      {"goal", {{"center", {first.goal.center.x(), first.goal.center.y()}}, {"radius", first.goal.radius}}},
      {"start_flange", {flange.x(), flange.y(), flange.z()}}};
  WriteFileAtomically(context.out_dir + "/summary.json", summary.dump(2) + "\n");
  return 0;
}

}  // namespace wsd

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
#include "wsd/dexterity/maps_experiment.h"
#include "wsd/harness/plan_experiment.h"
#include "wsd/harness/records.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/planning/path_metrics.h"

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
      CsvNumber(sample.point.x()) + "," + CsvNumber(sample.point.y()) + "," + CsvNumber(sample.point.z());
  for (int i = 0; i < sample.joints.size(); ++i) text += "," + CsvNumber(sample.joints[i]);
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

int RunDexterityMapsKind(const ConfigNode& config, const ExperimentContext& context) {
  const DexterityMapsExperiment experiment = DexterityMapsExperiment::FromConfig(config);
  if (!PrepareOutput(context, config)) return 0;
  return RunDexterityMaps(experiment, context.out_dir);
}

int RunDexterityPathsKind(const ConfigNode& config, const ExperimentContext& context) {
  config.RequireOnlyKeys({"kind", "name", "description", "plan", "scoring"});
  const ConfigNode plan_node = config["plan"];
  const std::string plan_path =
      (std::filesystem::path(config.source()).parent_path() / plan_node.AsString()).lexically_normal().string();
  if (!std::filesystem::is_regular_file(plan_path)) plan_node.Fail("not a readable plan config");
  const ConfigNode plan_config = ConfigNode::LoadFile(plan_path);
  if (plan_config.Get("kind", "plan") != "plan") plan_config["kind"].Fail("the scored config must be of kind plan");
  const ConfigNode scoring = config["scoring"];
  if (!scoring.IsNull()) scoring.RequireOnlyKeys({"spacing", "orientations"});
  const double spacing = scoring.Get("spacing", 0.1);
  if (!(spacing > 0.0)) scoring["spacing"].Fail("must be positive (metres)");
  const int orientations = scoring.Has("orientations") ? scoring["orientations"].AsInt32() : 512;
  if (orientations < 1) scoring["orientations"].Fail("the orientation set needs at least 1 rotation");
  const PlanExperiment plan = PlanExperiment::FromConfig(plan_config);
  if (!plan.task_plane) plan_config["task"].Fail("dexterity paths are scored on the task plane (space: task-plane)");
  if (!PrepareOutput(context, config)) return 0;

  const PathScorer scorer(plan, orientations);
  const std::vector<std::string>& measures = PathMeasureNames();
  std::vector<std::string> columns = {"planner", "seed", "status", "reached", "J1", "J2", "length_m", "waypoints"};
  for (const std::string& m : measures) {
    columns.push_back("mean_" + m);
    columns.push_back("min_" + m);
  }
  columns.push_back("planning_seconds");
  CsvWriter rows(context.out_dir + "/rows.csv", columns);
  std::string joint_header;
  for (int i = 1; i <= plan.chain.dof(); ++i) joint_header += ",q" + std::to_string(i);

  Json planners = Json::object(), table = Json::object();
  std::string table_csv = "planner,reached,runs,J1,J2";
  for (const std::string& m : measures) table_csv += ",mean_" + m + ",min_" + m;
  table_csv += "\n";
  std::printf("%-12s %7s %6s %6s %8s %8s %8s %8s %8s\n", "planner", "reached", "J1", "J2", "mean_p~", "mean_R",
              "mean_w", "min_w", "mean_1/k");
  const long long total = static_cast<long long>(plan.planners.size() * plan.seeds.size());
  long long done = 0;
  for (const ObjectiveSpec& spec : plan.planners) {
    std::map<std::string, std::vector<double>> by_column;
    int reached = 0;
    for (const std::uint64_t seed : plan.seeds) {
      const PlanResult result =
          PlanOnTaskPlane(*plan.plane, plan.goal, spec, plan.evaluation_j2, plan.normalised.get(), plan.rrtstar, seed);
      const std::string stem = spec.name + "_" + std::to_string(seed);
      std::string path_csv = "x,y,z" + joint_header + "\n";
      for (const MotionSample& node : result.nodes) path_csv += SampleText(node) + "\n";
      WriteFileAtomically(context.out_dir + "/path_" + stem + ".csv", path_csv);
      std::vector<std::string> row = {spec.name, std::to_string(seed), CsvField(result.status),
                                      result.reached ? "1" : "0"};
      if (result.reached) {
        ++reached;
        const PathMetrics metrics =
            EvaluatePath(plan.chain, result.dense, result.nodes, plan.evaluation_j2, plan.normalised.get(), spacing);
        const std::vector<MotionSample> waypoints = ResampleByArcLength(result.dense, spacing);
        std::string text = "x,y,z" + joint_header;
        for (const std::string& m : measures) text += "," + m;
        text += "\n";
        std::vector<double> sum(measures.size(), 0.0), least(measures.size(), INFINITY);
        for (const MotionSample& waypoint : waypoints) {
          const std::vector<double> score = scorer.Score(waypoint);
          text += SampleText(waypoint);
          for (size_t m = 0; m < measures.size(); ++m) {
            text += "," + CsvNumber(score[m]);
            sum[m] += score[m];
            least[m] = std::min(least[m], score[m]);
          }
          text += "\n";
        }
        WriteFileAtomically(context.out_dir + "/waypoints_" + stem + ".csv", text);
        row.insert(row.end(), {CsvNumber(metrics.j1), CsvNumber(metrics.j2), CsvNumber(metrics.length),
                               std::to_string(waypoints.size())});
        by_column["J1"].push_back(metrics.j1);
        by_column["J2"].push_back(metrics.j2);
        for (size_t m = 0; m < measures.size(); ++m) {
          const double mean = sum[m] / waypoints.size();
          row.push_back(CsvNumber(mean));
          row.push_back(CsvNumber(least[m]));
          by_column["mean_" + measures[m]].push_back(mean);
          by_column["min_" + measures[m]].push_back(least[m]);
        }
      } else {
        row.resize(columns.size() - 1);
      }
      row.push_back(CsvNumber(result.seconds));
      rows.Row(row);
      std::fprintf(stderr, "[%lld/%lld] %s seed %llu: %s\n", ++done, total, spec.name.c_str(),
                   static_cast<unsigned long long>(seed), result.reached ? "reached" : result.status.c_str());
    }
    Json medians = Json::object();
    table_csv += spec.name + "," + std::to_string(reached) + "," + std::to_string(plan.seeds.size());
    for (const std::string& column : std::vector<std::string>(columns.begin() + 4, columns.end() - 1)) {
      if (column == "length_m" || column == "waypoints") continue;
      const double median = Median(by_column[column]);
      medians[column] = Number(median);
      table_csv += "," + CsvNumber(median);
    }
    table_csv += "\n";
    table[spec.name] = medians;
    planners[spec.name] = {{"reached", reached}, {"runs", plan.seeds.size()}};
    auto value = [&](const char* column) { return Median(by_column[column]); };
    std::printf("%-12s %3d/%-3zu %6.2f %6.1f %8.3f %8.3f %8.3f %8.3f %8.3f\n", spec.name.c_str(), reached,
                plan.seeds.size(), value("J1"), value("J2"), value("mean_density"), value("mean_reachability"),
                value("mean_manipulability"), value("min_manipulability"), value("mean_inverse_condition"));
  }
  WriteFileAtomically(context.out_dir + "/table.csv", table_csv);

  Json obstacles = Json::array();
  for (const Obstacle& obstacle : plan.scene.obstacles()) {
    const std::vector<double> center = {obstacle.center.x(), obstacle.center.y()};
    if (obstacle.type == Obstacle::Type::kDisc) {
      obstacles.push_back({{"type", "disc"}, {"center", center}, {"radius", obstacle.radius}});
    } else {
      obstacles.push_back({{"type", "box"}, {"center", center}, {"size", {obstacle.size.x(), obstacle.size.y()}}});
    }
  }
  const Eigen::Vector3d flange = plan.chain.Position(plan.plane->options().start_joints);
  const Json summary = {
      {"config", config.source()},
      {"plan", plan_path},
      {"scoring", {{"spacing_m", spacing}, {"orientations", orientations}}},
      {"planners", planners},
      {"seeds", plan.seeds},
      {"table", table},
      {"goal", {{"center", {plan.goal.center.x(), plan.goal.center.y()}}, {"radius", plan.goal.radius}}},
      {"scene", {{"obstacles", obstacles}}},
      {"start_flange", {flange.x(), flange.y(), flange.z()}}};
  WriteFileAtomically(context.out_dir + "/summary.json", summary.dump(2) + "\n");
  return 0;
}

}  // namespace wsd

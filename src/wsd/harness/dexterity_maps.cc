#include "wsd/harness/dexterity_maps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "wsd/core/angles.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/core/parallel.h"
#include "wsd/core/timing.h"
#include "wsd/density/density_method.h"
#include "wsd/dexterity/plane_maps.h"
#include "wsd/harness/records.h"
#include "wsd/kinematics/dexterity_cost.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/kinematics/ur_ik.h"
#include "wsd/planning/scene.h"

namespace wsd {
namespace {

using Json = nlohmann::json;

struct DexterityMapsExperiment {
  Chain chain = Chain::Planar("none", {Joint{}});
  std::shared_ptr<const DensityMethod> density;        // the `density` measure's method (validated)
  std::shared_ptr<const DensityMethod> reach_density;  // the `reach_density` measure's (weight: manipulability)
  Vector6d start_joints = Vector6d::Zero();
  double joint_limit = 2.0 * M_PI;  // R and branches: |θ_i| ≤ joint_limit
  PlaneGrid grid;
  int row_blocks = 1;
  int orientations = 512;
  long long mc_samples = 100000000;
  double mc_slab = 0.02;
  std::uint64_t mc_seed = 1;
  std::vector<std::string> measures;
  Scene scene;
};

bool Wanted(const DexterityMapsExperiment& experiment, const std::string& measure) {
  return std::find(experiment.measures.begin(), experiment.measures.end(), measure) != experiment.measures.end();
}

// Parses and validates everything (the robot is `chain` when given, else the config's); throws
// InputError on bad input.
DexterityMapsExperiment FromConfig(const ConfigNode& config, const Chain* chain = nullptr) {
  config.RequireOnlyKeys({"kind", "name", "description", "robot", "density", "reach_density", "task", "grid",
                          "row_blocks", "orientations", "monte_carlo", "measures", "scene"});
  DexterityMapsExperiment experiment;
  const ConfigNode robot = config["robot"];
  experiment.chain = chain ? *chain : robot.IsMap() ? RobotFromConfig(robot) : ResolveConfigRobot(robot);
  std::string why;
  if (!UrIk::IsUrFamily(experiment.chain, &why)) robot.Fail("dexterity maps need a UR-family robot: " + why);

  const ConfigNode measures = config["measures"];
  const std::vector<std::string>& names = DexterityMeasureNames();
  if (measures.IsNull()) {
    experiment.measures = names;
  } else {
    if (!measures.IsSequence() || measures.size() == 0) measures.Fail("expected a non-empty list of measures");
    std::string valid;
    for (const std::string& name : names) valid += (valid.empty() ? "" : ", ") + name;
    for (size_t i = 0; i < measures.size(); ++i) {
      const std::string name = measures[i].AsString();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        measures[i].Fail("unknown dexterity measure (valid: " + valid + ")");
      }
      if (std::find(experiment.measures.begin(), experiment.measures.end(), name) != experiment.measures.end()) {
        measures[i].Fail("measure listed twice");
      }
      experiment.measures.push_back(name);
    }
  }
  if (Wanted(experiment, "density")) experiment.density = DensityMethodFromConfig(config["density"], experiment.chain);
  if (Wanted(experiment, "reach_density")) {
    // Default: maxent of order 6 from weighted Monte Carlo moments (docs/mathematics.md, "Reachability
    // without inverse kinematics").
    const ConfigNode given = config["reach_density"];
    const ConfigNode node =
        given.IsNull()
            ? ConfigNode::Parse("{method: maxent, order: 6, weight: manipulability, samples: 4000000}", config.source())
            : given;
    experiment.reach_density = DensityMethodFromConfig(node, experiment.chain);
    if (experiment.reach_density->selection().options.Format("weight") != "manipulability")
      node.Fail("the reachability density needs a method with weight: manipulability (e.g. maxent)");
  }

  const ConfigNode task = config["task"];
  if (!task.IsMap()) task.Fail("task is a map {plane_z, start_joints_deg, joint_limits_deg}");
  task.RequireOnlyKeys({"plane_z", "start_joints_deg", "joint_limits_deg"});
  const ConfigNode start = task["start_joints_deg"];
  const std::vector<double> degrees = start.AsDoubles();
  if (degrees.size() != 6) start.Fail("expected 6 joint angles in degrees");
  for (int i = 0; i < 6; ++i) experiment.start_joints[i] = Radians(degrees[i]);
  experiment.joint_limit = Radians(task.Get("joint_limits_deg", 360.0));
  if (!(experiment.joint_limit > 0.0 && experiment.joint_limit <= 2.0 * M_PI)) {
    task["joint_limits_deg"].Fail("must lie in (0, 360] degrees");
  }
  for (int i = 0; i < 6; ++i) {
    if (std::abs(experiment.start_joints[i]) > experiment.joint_limit) {
      start.Fail("joint " + std::to_string(i + 1) + " is outside the joint limits");
    }
  }
  experiment.grid.z = task["plane_z"].AsDouble();
  const double start_z = experiment.chain.Position(experiment.start_joints).z();
  if (std::abs(start_z - experiment.grid.z) > 1e-3) {
    task["plane_z"].Fail("the start's flange is at z = " + ToText(start_z) + " m, not on the plane");
  }

  const ConfigNode grid = config["grid"];
  if (!grid.IsNull()) grid.RequireOnlyKeys({"step", "half_width"});
  experiment.grid.step = grid.Get("step", 0.02);
  experiment.grid.half_width = grid.Get("half_width", 1.46);
  if (!(experiment.grid.step > 0.0)) grid["step"].Fail("must be positive (metres)");
  if (!(experiment.grid.half_width > 0.0)) grid["half_width"].Fail("must be positive (metres)");
  if (2.0 * experiment.grid.half_width / experiment.grid.step > 4000.0) {
    grid["step"].Fail("gives more than 4001 x 4001 grid points");
  }
  if (config.Has("row_blocks")) {
    experiment.row_blocks = config["row_blocks"].AsInt32();
    if (experiment.row_blocks < 1 || experiment.row_blocks > experiment.grid.nx())
      config["row_blocks"].Fail("must be from 1 to the grid's " + std::to_string(experiment.grid.nx()) + " rows");
  }
  if (config.Has("orientations")) {
    experiment.orientations = config["orientations"].AsInt32();
    if (experiment.orientations < 1) config["orientations"].Fail("the orientation set needs at least 1 rotation");
  }

  const ConfigNode monte_carlo = config["monte_carlo"];
  if (!monte_carlo.IsNull()) monte_carlo.RequireOnlyKeys({"samples", "slab", "seed"});
  experiment.mc_samples = monte_carlo.Get("samples", experiment.mc_samples);
  experiment.mc_slab = monte_carlo.Get("slab", experiment.mc_slab);
  const long long seed = monte_carlo.Get("seed", 1LL);
  if (experiment.mc_samples < 1) monte_carlo["samples"].Fail("must be at least 1");
  if (!(experiment.mc_slab > 0.0)) monte_carlo["slab"].Fail("must be positive (metres)");
  if (seed < 0) monte_carlo["seed"].Fail("must be non-negative");
  experiment.mc_seed = static_cast<std::uint64_t>(seed);
  experiment.scene = SceneFromConfig(config["scene"]);
  // Work and memory of the whole experiment, stated before anything runs (kinematics/dexterity_cost.h).
  const double points = GridPoints(experiment.grid.half_width, experiment.grid.step);
  if (Wanted(experiment, "reachability"))
    CheckResources(ReachabilityCost(points, experiment.orientations), config.source(),
                   config.Has("orientations") ? "orientations" : "grid.step",
                   ToText(experiment.orientations) + " orientations on " + ToText(points) + " points",
                   "the reachability map");
  if (Wanted(experiment, "solution_count_mc"))
    CheckResources(MonteCarloMapCost(static_cast<double>(experiment.mc_samples), experiment.chain.dof(), points),
                   config.source(), "monte_carlo.samples", ToText(experiment.mc_samples),
                   "the Monte Carlo solution-count map");
  if (Wanted(experiment, "density_mc"))
    CheckResources(MonteCarloMapCost(static_cast<double>(experiment.mc_samples), experiment.chain.dof(), points),
                   config.source(), "monte_carlo.samples", ToText(experiment.mc_samples),
                   "the Monte Carlo density map");
  return experiment;
}

// The groups of measures one run computes, in the order of the run list.
constexpr const char* kTaskGroup = "task-orientation";
const std::vector<std::string> kTaskMeasures = {"manipulability", "inverse_condition", "manipulability_branch",
                                                "inverse_condition_branch"};

struct MapRun {
  std::string group;  // kTaskGroup, reachability, density, density_mc, solution_count_mc or reach_density
  int first_row = 0, rows = 0;
};

// The values of run `run` (its index in the whole run list), read by FinishDexterityMaps.
std::string MapFile(long long run) { return "map_" + std::to_string(run) + ".csv"; }

// The run list: the row-wise groups in `blocks` runs of consecutive grid rows, then the whole-grid ones.
std::vector<MapRun> MapRuns(const DexterityMapsExperiment& experiment, int blocks) {
  std::vector<MapRun> runs;
  const int nx = experiment.grid.nx();
  for (const std::string group : {kTaskGroup, "reachability"}) {
    if (group != kTaskGroup && !Wanted(experiment, group)) continue;
    for (int b = 0; b < blocks; ++b) {
      const int first = static_cast<int>(static_cast<long long>(nx) * b / blocks);
      runs.push_back({group, first, static_cast<int>(static_cast<long long>(nx) * (b + 1) / blocks) - first});
    }
  }
  for (const char* group : {"density", "density_mc", "solution_count_mc", "reach_density"})
    if (Wanted(experiment, group)) runs.push_back({group, 0, nx});
  return runs;
}

// The values of the run's measures at its points (grid order), by measure name.
std::map<std::string, std::vector<double>> Compute(const DexterityMapsExperiment& e, const MapRun& run) {
  const PlaneGrid& grid = e.grid;
  std::map<std::string, std::vector<double>> values;
  if (run.group == "density") {
    values["density"] = DensityMap(*e.density->Estimate(e.chain, nullptr).density, grid);
    return values;
  }
  if (run.group == "density_mc") {
    values["density_mc"] = MonteCarloDensityMap(e.chain, grid, e.mc_slab, e.mc_samples, e.mc_seed);
    return values;
  }
  if (run.group == "solution_count_mc") {
    values["solution_count_mc"] =
        MonteCarloDensityMap(e.chain, grid, e.mc_slab, e.mc_samples, e.mc_seed, SampleWeight::kManipulability);
    return values;
  }
  if (run.group == "reach_density") {
    values["reach_density"] = DensityMap(*e.reach_density->Estimate(e.chain, nullptr).density, grid);
    return values;
  }
  const UrDexterity dexterity(e.chain, JointLimits(6, {-e.joint_limit, e.joint_limit}));
  if (run.group == "reachability") {
    values["reachability"] =
        ReachabilityMap(dexterity, grid, SuperFibonacciRotations(e.orientations), run.first_row, run.rows);
    return values;
  }
  const Eigen::Matrix3d task_rotation = e.chain.Pose(e.start_joints).linear();
  const int branch = UrIk(e.chain).BranchOf(e.start_joints);
  const std::vector<PointDexterity> task =
      TaskOrientationMap(dexterity, grid, task_rotation, branch, run.first_row, run.rows);
  const auto field = [&](double PointDexterity::*member) {
    std::vector<double> column(task.size());
    for (size_t k = 0; k < task.size(); ++k) column[k] = task[k].*member;
    return column;
  };
  std::vector<double> branches(task.size());
  for (size_t k = 0; k < task.size(); ++k) branches[k] = task[k].branches;
  values["branches"] = branches;
  const std::map<std::string, double PointDexterity::*> members = {
      {"manipulability", &PointDexterity::manipulability},
      {"inverse_condition", &PointDexterity::inverse_condition},
      {"manipulability_branch", &PointDexterity::branch_manipulability},
      {"inverse_condition_branch", &PointDexterity::branch_inverse_condition}};
  for (const auto& [name, member] : members)
    if (Wanted(e, name)) values[name] = field(member);
  return values;
}

class DexterityMapsPlan : public RunPlan {
 public:
  DexterityMapsPlan(const ConfigNode& config, const ExperimentContext& context)
      : name_(context.name), experiment_(FromConfig(config)), runs_(MapRuns(experiment_, experiment_.row_blocks)) {}

  long long size() const override { return static_cast<long long>(runs_.size()); }
  std::vector<std::string> ParameterColumns() const override { return {"experiment", "group", "first_row", "rows"}; }
  std::vector<std::string> ResultColumns() const override { return {"measures", "time_s", "points", "threads"}; }
  std::vector<std::string> Describe(long long index) const override {
    const MapRun& run = runs_[static_cast<size_t>(index)];
    return {name_, run.group, std::to_string(run.first_row), std::to_string(run.rows)};
  }

  // A run's map; the first run's also maps_plan.json, which every run of a process writes first.
  std::vector<std::string> Artifacts(long long index, long long run) const override {
    if (index == 0) return {MapFile(run), "maps_plan.json"};
    return {MapFile(run)};
  }

  RunResult Run(long long index, const ExperimentContext& context) override {
    if (!plan_written_) WritePlan(context.out_dir);
    plan_written_ = true;
    const MapRun& run = runs_[static_cast<size_t>(index)];
    const Stopwatch watch;
    const std::map<std::string, std::vector<double>> values = Compute(experiment_, run);
    const double seconds = watch.Seconds();
    std::string text, names;
    for (const auto& [name, column] : values) names += (names.empty() ? "" : " ") + name;
    for (const auto& [name, column] : values) text += (text.empty() ? "" : ",") + name;
    text += "\n";
    const size_t points = values.begin()->second.size();
    for (size_t k = 0; k < points; ++k) {
      bool first = true;
      for (const auto& [name, column] : values) {
        text += (first ? "" : ",") + FormatNumber(column[k]);
        first = false;
      }
      text += "\n";
    }
    WriteFileAtomically(context.out_dir + "/" + MapFile(context.run), text);
    std::fprintf(stderr, "dexterity-maps: %s, rows %d-%d (%zu points): %.2f s\n", run.group.c_str(), run.first_row,
                 run.first_row + run.rows - 1, points, seconds);
    RunResult result;
    result.values = {names, FormatNumber(seconds), std::to_string(points), std::to_string(WorkerCount())};
    return result;
  }

 private:
  // maps_plan.json: what FinishDexterityMaps needs besides the runs; the same in every shard.
  void WritePlan(const std::string& out_dir) const {
    const DexterityMapsExperiment& e = experiment_;
    const Eigen::Vector3d flange = e.chain.Position(e.start_joints);
    const Json plan = {{"measures", e.measures},
                       {"grid", {{"plane_z", e.grid.z}, {"step", e.grid.step}, {"half_width", e.grid.half_width}}},
                       {"orientations", e.orientations},
                       {"joint_limit_deg", Degrees(e.joint_limit)},
                       {"planner_branch", UrIk(e.chain).BranchOf(e.start_joints)},
                       {"monte_carlo", {{"samples", e.mc_samples}, {"slab", e.mc_slab}, {"seed", e.mc_seed}}},
                       {"scene", {{"obstacles", SceneJson(e.scene)}}},
                       {"start_flange", {flange.x(), flange.y(), flange.z()}}};
    WriteFileAtomically(out_dir + "/maps_plan.json", plan.dump(2) + "\n");
  }

  std::string name_;
  DexterityMapsExperiment experiment_;
  std::vector<MapRun> runs_;
  bool plan_written_ = false;
};

}  // namespace

std::unique_ptr<RunPlan> MakeDexterityMapsPlan(const ConfigNode& config, const ExperimentContext& context) {
  return std::make_unique<DexterityMapsPlan>(config, context);
}

DexterityMaps ComputeDexterityMaps(const ConfigNode& config, const Chain* chain) {
  const DexterityMapsExperiment experiment = FromConfig(config, chain);
  DexterityMaps maps;
  maps.grid = experiment.grid;
  maps.measures = experiment.measures;
  for (const MapRun& run : MapRuns(experiment, 1))
    for (auto& [name, column] : Compute(experiment, run)) maps.values[name] = std::move(column);
  return maps;
}

}  // namespace wsd

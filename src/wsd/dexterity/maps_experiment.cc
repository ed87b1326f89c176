#include "wsd/dexterity/maps_experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "wsd/core/angles.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/core/parallel.h"
#include "wsd/core/registry.h"
#include "wsd/core/timing.h"
#include "wsd/density/density_method.h"
#include "wsd/dexterity/rank_correlation.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

using Json = nlohmann::json;

constexpr int kDisagreementsPerPair = 5;

struct Maps {
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, double> seconds;
  std::vector<long long> reachable;  // grid indices with branches >= 1
};

bool Wanted(const DexterityMapsExperiment& experiment, const std::string& measure) {
  return std::find(experiment.measures.begin(), experiment.measures.end(), measure) != experiment.measures.end();
}

Maps ComputeMaps(const DexterityMapsExperiment& experiment) {
  const Chain& chain = experiment.chain;
  const PlaneGrid& grid = experiment.grid;
  Maps maps;
  const UrDexterity dexterity(chain, JointLimits(6, {-experiment.joint_limit, experiment.joint_limit}));
  const Eigen::Matrix3d task_rotation = chain.Pose(experiment.start_joints).linear();
  const int branch = UrIk(chain).BranchOf(experiment.start_joints);
  auto progress = [&](const char* what, double seconds) {
    std::fprintf(stderr, "dexterity-maps: %s on %lld points: %.2f s\n", what, grid.size(), seconds);
  };

  Stopwatch task_watch;
  const std::vector<PointDexterity> task = TaskOrientationMap(dexterity, grid, task_rotation, branch);
  const double task_seconds = task_watch.Seconds();
  progress("task-orientation measures", task_seconds);
  for (long long k = 0; k < grid.size(); ++k) {
    if (task[k].branches > 0) maps.reachable.push_back(k);
  }
  auto field = [&](double PointDexterity::*member) {
    std::vector<double> values(task.size());
    for (size_t k = 0; k < task.size(); ++k) values[k] = task[k].*member;
    return values;
  };
  std::vector<double> branches(task.size());
  for (size_t k = 0; k < task.size(); ++k) branches[k] = task[k].branches;
  const std::map<std::string, std::vector<double>> task_maps = {
      {"branches", branches},
      {"manipulability", field(&PointDexterity::manipulability)},
      {"inverse_condition", field(&PointDexterity::inverse_condition)},
      {"manipulability_branch", field(&PointDexterity::branch_manipulability)},
      {"inverse_condition_branch", field(&PointDexterity::branch_inverse_condition)}};
  for (const auto& [name, values] : task_maps) {
    if (!Wanted(experiment, name)) continue;
    maps.values[name] = values;
    maps.seconds[name] = task_seconds;
  }
  if (Wanted(experiment, "reachability")) {
    Stopwatch watch;
    maps.values["reachability"] = ReachabilityMap(dexterity, grid, SuperFibonacciRotations(experiment.orientations));
    maps.seconds["reachability"] = watch.Seconds();
    progress(("reachability index, " + std::to_string(experiment.orientations) + " orientations").c_str(),
             maps.seconds["reachability"]);
  }
  if (Wanted(experiment, "density")) {
    Stopwatch watch;
    const DensityEstimate density = experiment.density->Estimate(chain, nullptr);
    maps.values["density"] = DensityMap(*density.density, grid);
    maps.seconds["density"] = watch.Seconds();
    progress(("density (" + experiment.density->selection().name + " fit and evaluation)").c_str(),
             maps.seconds["density"]);
  }
  if (Wanted(experiment, "density_mc")) {
    Stopwatch watch;
    maps.values["density_mc"] =
        MonteCarloDensityMap(chain, grid, experiment.mc_slab, experiment.mc_samples, experiment.mc_seed);
    maps.seconds["density_mc"] = watch.Seconds();
    progress(("Monte Carlo density, " + std::to_string(experiment.mc_samples) + " samples").c_str(),
             maps.seconds["density_mc"]);
  }
  return maps;
}

struct Agreement {
  std::string a, b;
  double spearman = NAN;
  struct Point {
    long long index;
    double quantile_a, quantile_b;
  };
  std::vector<Point> disagreements;
};

Agreement Compare(const Maps& maps, const std::string& a, const std::string& b) {
  Agreement agreement;
  agreement.a = a;
  agreement.b = b;
  std::vector<double> va, vb;
  for (const long long k : maps.reachable) {
    va.push_back(maps.values.at(a)[k]);
    vb.push_back(maps.values.at(b)[k]);
  }
  if (va.size() < 2) return agreement;
  agreement.spearman = SpearmanCorrelation(va, vb);
  const std::vector<double> ra = AverageRanks(va), rb = AverageRanks(vb);
  const double scale = 1.0 / (va.size() - 1.0);
  std::vector<size_t> order(va.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return std::abs(ra[x] - rb[x]) > std::abs(ra[y] - rb[y]); });
  for (size_t n = 0; n < order.size() && n < kDisagreementsPerPair; ++n) {
    const size_t k = order[n];
    agreement.disagreements.push_back({maps.reachable[k], (ra[k] - 1.0) * scale, (rb[k] - 1.0) * scale});
  }
  return agreement;
}

}  // namespace

DexterityMapsExperiment DexterityMapsExperiment::FromConfig(const ConfigNode& config) {
  config.RequireOnlyKeys({"kind", "name", "description", "robot", "density", "task", "grid", "orientations",
                          "monte_carlo", "measures", "scene"});
  DexterityMapsExperiment experiment;
  experiment.source = config.source();
  const ConfigNode robot = config["robot"];
  experiment.chain = robot.IsMap() ? RobotFromConfig(robot) : ResolveConfigRobot(robot);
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
  return experiment;
}

int RunDexterityMaps(const DexterityMapsExperiment& experiment, const std::string& out_dir) {
  const PlaneGrid& grid = experiment.grid;
  const Maps maps = ComputeMaps(experiment);

  std::string text = "x,y";
  for (const std::string& name : experiment.measures) text += "," + name;
  text += "\n";
  for (long long k = 0; k < grid.size(); ++k) {
    const Eigen::Vector3d point = grid.Point(k);
    text += FormatNumber(point.x()) + "," + FormatNumber(point.y());
    for (const std::string& name : experiment.measures) text += "," + FormatNumber(maps.values.at(name)[k]);
    text += "\n";
  }
  WriteFileAtomically(out_dir + "/maps.csv", text);

  std::string rows = "measure,seconds,points,threads\n";
  for (const std::string& name : experiment.measures) {
    rows += name + "," + FormatNumber(maps.seconds.at(name)) + "," + std::to_string(grid.size()) + "," +
            std::to_string(WorkerCount()) + "\n";
  }
  WriteFileAtomically(out_dir + "/rows.csv", rows);

  std::string correlations = "measure_a,measure_b,spearman,points\n";
  std::string disagreements = "measure_a,measure_b,order,x,y,value_a,value_b,quantile_a,quantile_b\n";
  Json correlation_json = Json::array();
  std::printf("Spearman rank correlations over the reachable region (%zu points):\n", maps.reachable.size());
  for (size_t i = 0; i < experiment.measures.size(); ++i) {
    for (size_t j = i + 1; j < experiment.measures.size(); ++j) {
      const std::string &a = experiment.measures[i], &b = experiment.measures[j];
      const Agreement agreement = Compare(maps, a, b);
      correlations +=
          a + "," + b + "," + FormatNumber(agreement.spearman) + "," + std::to_string(maps.reachable.size()) + "\n";
      Json worst = Json::array();
      for (size_t n = 0; n < agreement.disagreements.size(); ++n) {
        const Agreement::Point& p = agreement.disagreements[n];
        const Eigen::Vector3d point = grid.Point(p.index);
        disagreements += a + "," + b + "," + std::to_string(n + 1) + "," + FormatNumber(point.x()) + "," +
                         FormatNumber(point.y()) + "," + FormatNumber(maps.values.at(a)[p.index]) + "," +
                         FormatNumber(maps.values.at(b)[p.index]) + "," + FormatNumber(p.quantile_a) + "," +
                         FormatNumber(p.quantile_b) + "\n";
        worst.push_back(
            {{"x", point.x()}, {"y", point.y()}, {"quantile_a", p.quantile_a}, {"quantile_b", p.quantile_b}});
      }
      correlation_json.push_back({{"measure_a", a},
                                  {"measure_b", b},
                                  {"spearman", std::isfinite(agreement.spearman) ? Json(agreement.spearman) : Json()},
                                  {"largest_disagreements", worst}});
      std::printf("  %-24s %-24s %+.3f", a.c_str(), b.c_str(), agreement.spearman);
      if (!agreement.disagreements.empty()) {
        const Agreement::Point& p = agreement.disagreements.front();
        const Eigen::Vector3d point = grid.Point(p.index);
        std::printf("   most apart at (%+.2f, %+.2f): quantiles %.2f vs %.2f", point.x(), point.y(), p.quantile_a,
                    p.quantile_b);
      }
      std::printf("\n");
    }
  }
  WriteFileAtomically(out_dir + "/correlations.csv", correlations);
  WriteFileAtomically(out_dir + "/disagreements.csv", disagreements);

  const Eigen::Vector3d flange = experiment.chain.Position(experiment.start_joints);
  Json seconds = Json::object();
  for (const auto& [name, value] : maps.seconds) seconds[name] = value;
  Json summary = {
      {"config", experiment.source},
      {"grid",
       {{"plane_z", grid.z},
        {"step", grid.step},
        {"half_width", grid.half_width},
        {"points_per_side", grid.nx()},
        {"points", grid.size()}}},
      {"orientations", experiment.orientations},
      {"orientation_set", "super-Fibonacci"},
      {"joint_limit_deg", Degrees(experiment.joint_limit)},
      {"planner_branch", UrIk(experiment.chain).BranchOf(experiment.start_joints)},
      {"reachable_points", maps.reachable.size()},
      {"threads", WorkerCount()},
      {"seconds", seconds},
      {"monte_carlo", {{"samples", experiment.mc_samples}, {"slab", experiment.mc_slab}, {"seed", experiment.mc_seed}}},
      {"correlations", correlation_json},
      {"scene", {{"obstacles", SceneJson(experiment.scene)}}},
      {"start_flange", {flange.x(), flange.y(), flange.z()}}};
  WriteFileAtomically(out_dir + "/summary.json", summary.dump(2) + "\n");
  return 0;
}

}  // namespace wsd

#include "wsd/harness/plan_experiment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "wsd/core/angles.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/format.h"
#include "wsd/core/resource_limits.h"
#include "wsd/density/density_method.h"
#include "wsd/harness/plan_choices.h"
#include "wsd/harness/records.h"
#include "wsd/kinematics/dexterity_cost.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/planning/scene_generator.h"
#include "wsd/planning/spline.h"

namespace wsd {
namespace {

using Json = nlohmann::json;

Eigen::VectorXd ReadJoints(const ConfigNode& node, int dof) {
  const std::vector<double> degrees = node.AsDoubles();
  if (static_cast<int>(degrees.size()) != dof)
    node.Fail("expected " + std::to_string(dof) + " joint angles in degrees");
  Eigen::VectorXd joints(dof);
  for (int i = 0; i < dof; ++i) joints[i] = Radians(degrees[i]);
  return joints;
}

// The densities of a plan that are given, not fitted: a registry beside density/density_method.h's
// (whose methods fit), each entry reading its block at once. Any other `method` is a density method.
struct GivenDensity {
  const char* method;
  std::vector<std::string> keys;  // the block's keys
  std::shared_ptr<const ScalarField> (*read)(const ConfigNode& node, Json* description);
};

// The mixture file named by `file`: relative to the config file's folder, then to the working
// folder, as a robot file is (kinematics/robot_file.h ResolveConfigRobot).
std::shared_ptr<const ScalarField> ReadMixtureFile(const ConfigNode& node, Json* description) {
  const std::string name = node["file"].AsString();
  const std::filesystem::path beside_config = std::filesystem::path(node.source()).parent_path() / name;
  const GaussianMixture mixture =
      GaussianMixture::ReadJsonFile(PathExists(beside_config.string()) ? beside_config.string() : name);
  if (mixture.dim() != 3) node["file"].Fail("the mixture must be 3-D (the end-effector point)");
  (*description)["file"] = node["file"].AsString();
  return std::make_shared<WorkspaceDensityField>(std::make_shared<MixtureDensity>(mixture));
}

std::shared_ptr<const ScalarField> UniformDensity(const ConfigNode&, Json*) {
  return std::make_shared<FunctionField>([](const Eigen::Vector3d&) { return 0.0; });
}

const std::vector<GivenDensity>& GivenDensities() {
  static const std::vector<GivenDensity> entries = {{"mixture-file", {"method", "file"}, ReadMixtureFile},
                                                    {"uniform", {"method"}, UniformDensity}};
  return entries;
}

// Validates the density block; a given density is read at once, a density method is validated and
// kept for PrepareDensity.
void ReadDensity(const ConfigNode& node, PlanExperiment* experiment) {
  if (!node.IsMap()) node.Fail("density is a map {method: a density method | mixture-file | uniform, ...}");
  const std::string method = node["method"].AsString();
  Json description = {{"method", method}};
  const auto given = std::find_if(GivenDensities().begin(), GivenDensities().end(),
                                  [&](const GivenDensity& entry) { return method == entry.method; });
  if (given != GivenDensities().end()) {
    node.RequireOnlyKeys(given->keys);
    experiment->density = given->read(node, &description);
  } else {
    if (experiment->chain.task_dim() != 3)
      node["method"].Fail("a workspace density for planning needs a spatial (dh) chain");
    experiment->pending_density = DensityMethodFromConfig(node, experiment->chain);
    for (const auto& [name, value] : experiment->pending_density->selection().options.values())
      std::visit([&, key = name](const auto& v) { description[key] = v; }, value);
  }
  experiment->density_description = description.dump();
}

// p_max over the planning region (scalar_field.h): the task-plane annulus, one full turn, or the
// joint box through forward kinematics. *values receives log p at every point the search evaluated.
double FindLogMax(const PlanExperiment& experiment, Eigen::VectorXd* argmax, std::vector<double>* values) {
  const ScalarField& density = *experiment.density;
  auto logged = [&](const Eigen::Vector3d& point) { return values->emplace_back(density.LogValue(point)); };
  if (experiment.task_plane) {
    const TaskPlaneModel& plane = *experiment.plane;
    Eigen::Vector2d lo(plane.start().psi - M_PI, plane.rho_min()), hi(plane.start().psi + M_PI, plane.rho_max());
    return MaximiseLogField(
        [&](const Eigen::VectorXd& u) {
          return logged(plane.Point({u[0], u[1]}));
        },
        lo, hi, 360 * 120, 1, argmax);
  }
  const Chain& chain = experiment.chain;
  Eigen::VectorXd lo(chain.dof()), hi(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    std::tie(lo[i], hi[i]) = std::make_pair(chain.joint(i).lower, chain.joint(i).upper);
  return MaximiseLogField([&](const Eigen::VectorXd& q) { return logged(chain.Position(q)); }, lo, hi, 20000, 1,
                          argmax);
}

// A density field the objectives cannot weigh: p_max not finite (p zero, or NaN, on the whole
// region), or p̃ = p / p_max below e^kUnderflowLog — a double's exp underflows — at all but a
// fraction kMinResolvedFraction of the search points, so J2 is dominated by a density too narrow
// for the region (a covariance of 1e-300 gave J2 = 1e301). A std::runtime_error naming the cause:
// every run of the plan fails with it.
constexpr double kUnderflowLog = -708.0;
constexpr double kMinResolvedFraction = 1e-3;
void RefuseDegenerateField(double log_max, const std::vector<double>& values) {
  if (!std::isfinite(log_max))
    throw std::runtime_error("degenerate density: log p is " + FormatNumber(log_max) +
                             " at every point of the planning region (the density is zero or not a number there)");
  const long long resolved =
      std::count_if(values.begin(), values.end(), [&](double value) { return value - log_max >= kUnderflowLog; });
  if (resolved < kMinResolvedFraction * static_cast<double>(values.size()))
    throw std::runtime_error("degenerate density: p / p_max underflows (below e^-708) at " +
                             std::to_string(values.size() - resolved) + " of " + std::to_string(values.size()) +
                             " search points of the planning region (p_max = e^" + FormatNumber(log_max) +
                             "): the density is too narrow for the region");
}

void ReadTask(const ConfigNode& config, PlanExperiment* experiment) {
  const ConfigNode task = config["task"];
  if (!task.IsMap()) task.Fail("task is a map {space: task-plane | joint, ...}");
  const std::string space = task.Get("space", "task-plane");
  const Chain& chain = experiment->chain;
  experiment->goal = GoalFromConfig(task["goal"]);
  const ConfigNode start_node = task["start_joints_deg"];
  const Eigen::VectorXd start = ReadJoints(start_node, chain.dof());
  if (space == "task-plane") {
    task.RequireOnlyKeys(
        {"space", "plane_z", "start_joints_deg", "goal", "joint_limits_deg", "resolution", "max_joint_step_deg"});
    std::string why;
    if (!UrIk::IsUrFamily(chain, &why)) config["robot"].Fail("task-plane planning needs a UR-family robot: " + why);
    TaskPlaneOptions options;
    options.plane_z = task["plane_z"].AsDouble();
    options.start_joints = start;
    const double limit = Radians(task.Get("joint_limits_deg", 360.0));
    if (!(limit > 0.0 && limit <= 2.0 * M_PI)) task["joint_limits_deg"].Fail("must lie in (0, 360] degrees");
    options.limits.assign(6, {-limit, limit});
    options.resolution = task.Get("resolution", 0.01);
    if (!(options.resolution > 0.0)) task["resolution"].Fail("must be positive (metres)");
    options.max_joint_step = Radians(task.Get("max_joint_step_deg", 11.5));
    if (!(options.max_joint_step > 0.0)) task["max_joint_step_deg"].Fail("must be positive (degrees)");
    for (int i = 0; i < 6; ++i) {
      if (std::abs(start[i]) > limit)
        start_node.Fail("joint " + std::to_string(i + 1) + " is outside the joint limits");
    }
    const Eigen::Isometry3d start_pose = chain.Pose(start);
    if (std::abs(start_pose.translation().z() - options.plane_z) > 1e-3) {
      task["plane_z"].Fail("the start's flange is at z = " + ToText(start_pose.translation().z()) +
                           " m, not on the plane");
    }
    if (experiment->generate) {
      // The annulus of the plane without obstacles bounds where they are drawn.
      const TaskPlaneModel open(chain, options, Scene());
      const PlaneRegion region{open.rho_min(), open.rho_max(), start_pose.translation().head<2>(), experiment->goal};
      try {
        experiment->scene = GenerateScene(*experiment->generate, region);
      } catch (const InputError& error) {
        config["scene"]["generate"].Fail(error.problem());
      }
    }
    if (experiment->scene.PointInCollision(start_pose.translation().head<2>())) {
      start_node.Fail("the start's flange (x, y) lies inside an obstacle");
    }
    experiment->plane = std::make_unique<TaskPlaneModel>(chain, options, experiment->scene);
    const TaskPlaneModel& plane = *experiment->plane;
    // Some valid state inside the goal disc, on any sheet: a polar grid of the disc.
    bool reachable = false;
    const GoalDisc& goal = experiment->goal;
    for (int ring = 0; ring <= 20 && !reachable; ++ring) {
      for (int spoke = 0; spoke < 36 && !reachable; ++spoke) {
        const double r = goal.radius * ring / 20.0, angle = 2.0 * M_PI * spoke / 36.0;
        const Eigen::Vector2d point = goal.center + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        const double base = std::atan2(point.y(), point.x());
        for (int sheet = -2; sheet <= 2 && !reachable; ++sheet) {
          const PolarState state{base + 2.0 * M_PI * sheet, point.norm()};
          reachable = state.psi >= plane.psi_min() && state.psi <= plane.psi_max() && plane.Valid(state);
        }
      }
    }
    if (!reachable) task["goal"].Fail("no point of the goal disc is reachable (IK, joint limits, obstacles)");
  } else if (space == "joint") {
    task.RequireOnlyKeys({"space", "start_joints_deg", "goal", "resolution_deg", "resample_spacing"});
    if (experiment->generate) config["scene"]["generate"].Fail("generated scenes are for the task plane only");
    for (int i = 0; i < chain.dof(); ++i) {
      if (start[i] < chain.joint(i).lower || start[i] > chain.joint(i).upper) {
        start_node.Fail("joint " + std::to_string(i + 1) + " is outside the joint limits");
      }
    }
    if (experiment->scene.ChainInCollision(chain, start)) start_node.Fail("the start configuration is in collision");
    experiment->task_plane = false;
    experiment->joint_problem = std::make_unique<JointSpaceProblem>(
        JointSpaceProblem{chain, experiment->scene, start, experiment->goal, Radians(task.Get("resolution_deg", 0.5))});
  } else {
    task["space"].Fail("unknown task space (valid: task-plane, joint)");
  }
}

// "1.2e+09" style for estimates in messages.
std::string Estimate(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

void RequireWithin(const ConfigNode& node, double estimate, double limit, const std::string& what,
                   const std::string& hint = "") {
  if (estimate > limit) {
    node.Fail("estimated " + Estimate(estimate) + " " + what + " exceeds the limit " + Estimate(limit) + hint);
  }
}

// The resource bounds of plan_experiment.h, from the inputs alone (before any fit or plan).
void CheckBudget(const ConfigNode& config, const PlanExperiment& experiment) {
  const ConfigNode budget = config["budget"], steering = config["steering"], task = config["task"],
                   trajectory = config["trajectory"];
  const double memory = experiment.memory_gb * 1e9;
  const std::string memory_hint = " (raise it with --max-memory or limits.memory)";
  RequireWithin(budget["iterations"], experiment.options.iterations * kBytesPerIteration, memory,
                "bytes of tree memory", memory_hint);
  // The longest path the region allows, and the motion check step, in the range's unit.
  double extent = 0.0, step = 0.0;
  const char* resolution_key = "resolution";
  if (experiment.task_plane) {
    const TaskPlaneModel& plane = *experiment.plane;
    extent = plane.rho_max() * (plane.psi_max() - plane.psi_min()) + (plane.rho_max() - plane.rho_min());
    step = plane.options().resolution;
  } else {
    for (int i = 0; i < experiment.chain.dof(); ++i)
      extent += experiment.chain.joint(i).upper - experiment.chain.joint(i).lower;
    step = experiment.joint_problem->resolution;
    resolution_key = "resolution_deg";
  }
  RequireWithin(task[resolution_key], experiment.options.range / step, kMaxSamplesPerMotion,
                "motion check samples per motion (steering.range / task." + std::string(resolution_key) + ")");
  if (experiment.task_plane) {
    RequireWithin(steering["range"], extent / experiment.spacing, kMaxWaypoints,
                  "resampled waypoints (the longest path, " + Estimate(extent) + " m, / steering.range)");
  } else {
    // Joint space: the path's task-space length is at most the reach times the joint travel.
    double reach = experiment.chain.tool().norm();
    for (const Joint& joint : experiment.chain.joints()) {
      reach += joint.link.translation.norm();
      if (joint.type == JointType::kPrismatic) reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
    }
    RequireWithin(task["resample_spacing"], reach * extent / experiment.spacing, kMaxWaypoints,
                  "resampled waypoints (reach x joint travel / task.resample_spacing)");
  }
  // The objectives' own fields (jr's reachability grid over the annulus: dexterity/measure_fields.h).
  for (const ObjectiveSpec& spec : experiment.objectives) {
    if (!spec.field_maker || !experiment.task_plane) continue;
    const PlaneFieldOptions& options = experiment.measure_options;
    CheckResources(spec.field_maker->Cost(*experiment.plane, options), config.source(), "reachability.step",
                   ToText(options.step) + " m, " + ToText(options.orientations) + " orientations",
                   "the " + spec.objective + " objective's field");
  }
  if (experiment.simulate) {
    const double steps = experiment.leader.rate_hz * experiment.leader.max_time_s;
    RequireWithin(trajectory["rate_hz"], steps, kMaxSimulationSteps, "simulation steps (rate_hz x max_time_s)");
    RequireWithin(trajectory["log_every"], steps / experiment.leader.log_every * kBytesPerLogRow, memory,
                  "bytes of trajectory log", memory_hint);
  }
}

// The fit (fitted methods) and p_max of PrepareDensity.
void FitAndNormalise(PlanExperiment* experiment) {
  PlanExperiment& e = *experiment;
  Json description = Json::parse(e.density_description);
  if (e.pending_density) {
    const DensityEstimate fit = e.pending_density->Estimate(e.chain, nullptr);
    e.density = std::make_shared<WorkspaceDensityField>(fit.density);
    description["components"] = fit.density->components();
    description["converged"] = fit.converged;
    description["termination"] = fit.termination;
  }
  Eigen::VectorXd argmax;
  std::vector<double> values;
  const double log_max = FindLogMax(e, &argmax, &values);
  RefuseDegenerateField(log_max, values);
  e.normalised = std::make_unique<NormalisedField>(e.density, log_max);
  description["log_max"] = log_max;
  description["argmax_parameters"] = std::vector<double>(argmax.data(), argmax.data() + argmax.size());
  description["max_search"] = e.task_plane ? "grid 360 x 120 over (psi, rho) of the annulus + compass search"
                                           : "20000 random joint samples + compass search";
  e.density_description = description.dump();
}

}  // namespace

std::vector<std::string> PlanParameterColumns() { return {"objective", "gamma", "form", "planner", "seed"}; }

std::vector<std::string> PlanResultColumns() {
  return {"reached",
          "stopped_by",
          "J1",
          "J2",
          "J2_nodes",
          "J2_integral",
          "cost",
          "waypoints",
          "nodes",
          "length_m",
          "min_radius",
          "mean_radius",
          "mean_density",
          "mean_manipulability",
          "min_manipulability",
          "mean_inverse_condition",
          "planning_time_s",
          "iterations",
          "tree_edges",
          "trajectory_finished",
          "trajectory_duration_s",
          "max_tracking_error_rad",
          "ompl_status",
          "setup_time_s",
          "scene",
          "first_solution_time_s",
          "memory_mb",
          "anytime"};
}

std::string PlanExperiment::RunStem(const ObjectiveSpec& objective, size_t planner, std::uint64_t seed) const {
  const std::string& planner_stem = planner_stems[planner];
  return objective.name + (planner_stem.empty() ? "" : "_" + planner_stem) + "_" + std::to_string(seed);
}

// Objectives outermost, then planners, then seeds.
const ObjectiveSpec& PlanExperiment::RunObjective(long long index) const {
  return objectives[static_cast<size_t>(index) / seeds.size() / planners.size()];
}
size_t PlanExperiment::RunPlanner(long long index) const {
  return static_cast<size_t>(index) / seeds.size() % planners.size();
}
std::uint64_t PlanExperiment::RunSeed(long long index) const {
  return seeds[static_cast<size_t>(index) % seeds.size()];
}
std::string PlanExperiment::RunStem(long long index) const {
  return RunStem(RunObjective(index), RunPlanner(index), RunSeed(index));
}

PlanExperiment PlanExperiment::Parse(const ConfigNode& config) {
  RejectOldPlanKeys(config);
  config.RequireOnlyKeys({"kind", "name", "description", "robot", "density", "task", "scene", "objectives", "planners",
                          "budget", "steering", "seeds", "trajectory", "artifacts", "limits", "reachability"});
  PlanExperiment experiment;
  experiment.source = config.source();
  const ConfigNode robot = config["robot"];
  experiment.chain = robot.IsMap() ? RobotFromConfig(robot) : ResolveConfigRobot(robot);
  const ConfigNode scene = config["scene"];
  if (scene.IsMap() && scene.Has("generate")) {
    scene.RequireOnlyKeys({"name", "generate"});
    experiment.generate = std::make_unique<SceneGeneratorOptions>(SceneGeneratorFromConfig(scene["generate"]));
  } else {
    experiment.scene = SceneFromConfig(scene);
  }
  if (scene.IsMap()) experiment.scene_name = scene.Get("name", "");

  ReadBudget(config, &experiment.options, &experiment.anytime_s);
  experiment.artifacts = config.Get("artifacts", true);

  const ConfigNode task = config["task"];
  experiment.spacing = experiment.options.range;
  if (task.IsMap() && task.Get("space", "task-plane") == "joint") {
    experiment.spacing = task.Get("resample_spacing", 0.05);
    if (!(experiment.spacing > 0.0)) task["resample_spacing"].Fail("must be positive (metres)");
  }

  const ConfigNode reachability = config["reachability"];
  if (!reachability.IsNull()) reachability.RequireOnlyKeys({"orientations", "step"});
  if (reachability.Has("orientations"))
    experiment.measure_options.orientations = reachability["orientations"].AsInt32();
  if (experiment.measure_options.orientations < 1)
    reachability["orientations"].Fail("the orientation set needs at least 1 rotation");
  experiment.measure_options.step = reachability.Get("step", experiment.measure_options.step);
  if (!(experiment.measure_options.step > 0.0)) reachability["step"].Fail("must be positive (metres)");
  const bool joint_space = task.IsMap() && task.Get("space", "task-plane") == "joint";

  experiment.planners = ReadPlanners(config);  // first: an old objective entry under planners: names objectives:
  experiment.objectives = ReadObjectives(config, experiment.spacing, joint_space);
  experiment.planner_stems = PlannerStems(experiment.planners);
  // J2 of every path is evaluated under the first j2 objective (γ = 0.3 node form if there is none).
  const auto j2 = std::find_if(experiment.objectives.begin(), experiment.objectives.end(),
                               [](const ObjectiveSpec& spec) { return spec.weighs_density; });
  experiment.evaluation_j2 =
      j2 != experiment.objectives.end() ? *j2 : DensityObjective(0.3, J2Form::kNode, experiment.spacing);

  const ConfigNode seeds = config["seeds"];
  if (seeds.IsNull()) {
    experiment.seeds = {1};
  } else {
    if (!seeds.IsSequence() || seeds.size() == 0) seeds.Fail("expected a non-empty list of seeds");
    for (size_t i = 0; i < seeds.size(); ++i) {
      const long long seed = seeds[i].AsInt();
      if (seed < 0) seeds[i].Fail("seeds must be non-negative");
      // A seed given twice would run twice and write the same files twice.
      if (std::find(experiment.seeds.begin(), experiment.seeds.end(), static_cast<std::uint64_t>(seed)) !=
          experiment.seeds.end())
        seeds[i].Fail("this seed is already in the list (each seed once)");
      experiment.seeds.push_back(static_cast<std::uint64_t>(seed));
    }
  }
  const ConfigNode trajectory = config["trajectory"];
  if (!trajectory.IsNull()) trajectory.RequireOnlyKeys({"simulate", "rate_hz", "lag_s", "max_time_s", "log_every"});
  experiment.simulate = trajectory.Get("simulate", true);
  experiment.leader.rate_hz = trajectory.Get("rate_hz", 500.0);
  experiment.leader.lag_s = trajectory.Get("lag_s", 0.02);
  experiment.leader.max_time_s = trajectory.Get("max_time_s", 300.0);
  if (trajectory.Has("log_every")) experiment.leader.log_every = trajectory["log_every"].AsInt32();
  if (!(experiment.leader.rate_hz > 0.0)) trajectory["rate_hz"].Fail("must be positive");
  if (!(experiment.leader.lag_s > 0.0)) trajectory["lag_s"].Fail("must be positive");
  if (!(experiment.leader.max_time_s > 0.0)) trajectory["max_time_s"].Fail("must be positive");
  if (experiment.leader.log_every < 1) trajectory["log_every"].Fail("must be at least 1");
  if (experiment.chain.dof() != 6)
    experiment.leader.speed_limits = Eigen::VectorXd::Constant(experiment.chain.dof(), M_PI);

  // The one resource model (core/resource_limits.h): --max-memory, or the config's limits.memory.
  ApplyConfigLimits(config["limits"]);
  experiment.memory_gb = CurrentLimits().memory_bytes / 1e9;

  ReadTask(config, &experiment);
  CheckBudget(config, experiment);
  ReadDensity(config["density"], &experiment);
  return experiment;
}

void PlanExperiment::PrepareDensity() {
  if (!normalised) FitAndNormalise(this);
  for (ObjectiveSpec& spec : objectives) {
    if (!spec.field_maker) continue;
    auto made = fields.find(spec.objective);
    if (made == fields.end())
      made = fields.emplace(spec.objective, spec.field_maker->Make(*plane, measure_options)).first;
    spec.measure = made->second.field;
  }
  Json measures = Json::object();
  for (const auto& [name, field] : fields) measures[name] = Json::parse(field.description);
  measures_description = measures.dump();
}

PlanExperiment PlanExperiment::FromConfig(const ConfigNode& config) {
  PlanExperiment experiment = Parse(config);
  experiment.PrepareDensity();
  return experiment;
}

}  // namespace wsd

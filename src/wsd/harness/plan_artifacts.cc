#include "wsd/harness/plan_artifacts.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/harness/plan_choices.h"
#include "wsd/harness/records.h"
#include "wsd/planning/path_metrics.h"
#include "wsd/planning/spline.h"

namespace wsd {
namespace {
using Json = nlohmann::json;
}  // namespace

std::string SampleCsv(const MotionSample& sample) {
  std::string row =
      FormatNumber(sample.point.x()) + "," + FormatNumber(sample.point.y()) + "," + FormatNumber(sample.point.z());
  for (int i = 0; i < sample.joints.size(); ++i) row += "," + FormatNumber(sample.joints[i]);
  return row;
}

std::string JointHeader(const std::string& prefix, int dof) {
  std::string header;
  for (int i = 1; i <= dof; ++i) header += "," + prefix + std::to_string(i);
  return header;
}

std::string Value(double value) { return std::isfinite(value) ? FormatNumber(value) : ""; }

void WriteDensityPlane(const PlanExperiment& experiment, const std::string& path) {
  const double extent = experiment.plane->rho_max() + 0.1, step = 0.02;
  std::string text = "x,y,density\n";
  for (double y = -extent; y <= extent + 1e-9; y += step) {
    for (double x = -extent; x <= extent + 1e-9; x += step) {
      const Eigen::Vector3d point(x, y, experiment.plane->options().plane_z);
      text += FormatNumber(x) + "," + FormatNumber(y) + "," +
              FormatNumber(std::exp(experiment.normalised->LogNormalised(point))) + "\n";
    }
  }
  WriteFileAtomically(path, text);
}

std::string ObjectivesJson(const std::vector<ObjectiveSpec>& objectives) {
  Json json = Json::object();
  for (const ObjectiveSpec& spec : objectives)
    json[spec.name] = {{"name", spec.objective}, {"gamma", spec.gamma}, {"form", FormName(spec.form)}};
  return json.dump();
}

// The static description of summary.json (no timings, so every shard writes the same file).
std::string SummaryJson(const PlanExperiment& experiment) {
  Json summary;
  summary["config"] = experiment.source;
  summary["density"] = Json::parse(experiment.density_description);
  summary["evaluation"] = {{"gamma", experiment.evaluation_j2.gamma},
                           {"resample_spacing_m", experiment.spacing},
                           {"j2_objective", experiment.evaluation_j2.name}};
  if (experiment.task_plane) {
    const TaskPlaneModel& plane = *experiment.plane;
    summary["task_plane"] = {{"plane_z", plane.options().plane_z}, {"rho_min", plane.rho_min()},
                             {"rho_max", plane.rho_max()},         {"psi_start", plane.start().psi},
                             {"psi_min", plane.psi_min()},         {"psi_max", plane.psi_max()},
                             {"rho_start", plane.start().rho}};
  }
  summary["scene"] = {{"obstacles", SceneJson(experiment.scene)}};
  summary["goal"] = {{"center", {experiment.goal.center.x(), experiment.goal.center.y()}},
                     {"radius", experiment.goal.radius}};
  summary["objectives"] = Json::parse(ObjectivesJson(experiment.objectives));
  Json planners = Json::array();
  for (const PlannerChoice& planner : experiment.planners) planners.push_back(PlannerText(planner));
  summary["planners"] = planners;
  summary["measures"] = Json::parse(experiment.measures_description);
  summary["seeds"] = experiment.seeds;
  return summary.dump(2) + "\n";
}

void WritePathArtifacts(const PlanExperiment& experiment, const PlanResult& result, const std::string& stem,
                        const std::string& out_dir) {
  const Chain& chain = experiment.chain;
  std::string path_csv = "x,y,z" + JointHeader("q", chain.dof()) + ",density,manipulability,inverse_condition\n";
  for (const MotionSample& node : result.nodes) {
    const WaypointDexterity dexterity = DexterityAt(chain, experiment.normalised.get(), node);
    path_csv += SampleCsv(node) + "," + FormatNumber(dexterity.density) + "," + FormatNumber(dexterity.manipulability) +
                "," + FormatNumber(dexterity.inverse_condition) + "\n";
  }
  WriteFileAtomically(out_dir + "/path_" + stem + ".csv", path_csv);
  std::string tree_csv = "x1,y1,z1,x2,y2,z2\n";
  for (const TreeEdge& edge : result.tree) {
    tree_csv += FormatNumber(edge.from.x()) + "," + FormatNumber(edge.from.y()) + "," + FormatNumber(edge.from.z()) +
                "," + FormatNumber(edge.to.x()) + "," + FormatNumber(edge.to.y()) + "," + FormatNumber(edge.to.z()) +
                "\n";
  }
  WriteFileAtomically(out_dir + "/tree_" + stem + ".csv", tree_csv);
  std::string costs_csv = "iteration,J1,J2,cost\n";
  for (const CostRecord& record : result.costs) {
    costs_csv += std::to_string(record.iteration) + "," + FormatNumber(record.j1) + "," + FormatNumber(record.j2) +
                 "," + FormatNumber(record.cost) + "\n";
  }
  WriteFileAtomically(out_dir + "/costs_" + stem + ".csv", costs_csv);
}

// The virtual-leader simulation of a reached path: writes trajectory_<stem>.csv and returns the
// finished, duration and maximum tracking error values (empty when there is no trajectory).
std::vector<std::string> SimulatePath(const PlanExperiment& experiment, const PlanResult& result,
                                      const std::string& stem, const std::string& out_dir) {
  if (!experiment.simulate || !result.reached()) return {"", "", ""};
  std::vector<Eigen::VectorXd> waypoints;
  for (const MotionSample& w : ResampleByArcLength(result.dense, experiment.spacing)) waypoints.push_back(w.joints);
  if (waypoints.size() < 2) return {"", "", ""};
  const int dof = experiment.chain.dof();
  const JointSpline spline(waypoints);
  const TrajectoryLog log = SimulateVirtualLeader(spline, waypoints.front(), experiment.leader);
  std::string text = "t,s" + JointHeader("leader_q", dof) + JointHeader("robot_q", dof) + "\n";
  for (size_t k = 0; k < log.time.size(); ++k) {
    text += FormatNumber(log.time[k]) + "," + FormatNumber(log.s[k]);
    for (int i = 0; i < dof; ++i) text += "," + FormatNumber(log.leader[k][i]);
    for (int i = 0; i < dof; ++i) text += "," + FormatNumber(log.robot[k][i]);
    text += "\n";
  }
  WriteFileAtomically(out_dir + "/trajectory_" + stem + ".csv", text);
  return {log.finished ? "1" : "0", Value(log.duration), Value(log.max_tracking_error)};
}

}  // namespace wsd

#include "wsd/kinematics/robot_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "wsd/core/angles.h"
#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/kinematics/urdf_robot.h"

namespace wsd {
namespace {

// A finite length within ±kMaxRobotLength metres (non-finite or absurd geometry fails up front,
// before it can become non-finite moments).
double ReadLength(const ConfigNode& node, double fallback) {
  const double value = node.IsNull() ? fallback : node.AsDouble();
  if (!std::isfinite(value) || std::fabs(value) > kMaxRobotLength) {
    node.Fail("a length must be finite and within ±" + ToText(kMaxRobotLength) + " m");
  }
  return value;
}

// A finite angle in degrees within ±kMaxRobotAngleDegrees, returned in radians.
double ReadAngle(const ConfigNode& node) {
  if (node.IsNull()) return 0.0;
  const double value = node.AsDouble();
  if (!std::isfinite(value) || std::fabs(value) > kMaxRobotAngleDegrees) {
    node.Fail("an angle must be finite and within ±" + ToText(kMaxRobotAngleDegrees) + " degrees");
  }
  return Radians(value);
}

}  // namespace

std::pair<double, double> JointLimitsFromConfig(const ConfigNode& node) {
  const std::vector<double> limits = node.AsDoubles();
  if (limits.size() != 2) node.Fail("limits must be [lower, upper] in degrees");
  if (!std::isfinite(limits[0]) || !std::isfinite(limits[1])) node.Fail("limits must be finite");
  if (!(limits[0] < limits[1])) node.Fail("lower limit must be below upper limit");
  if (limits[1] - limits[0] > 720.0) node.Fail("a joint range wider than 720 degrees is not supported");
  if (std::fabs(limits[0]) > kMaxRobotAngleDegrees || std::fabs(limits[1]) > kMaxRobotAngleDegrees) {
    node.Fail("limits must be within ±" + ToText(kMaxRobotAngleDegrees) + " degrees");
  }
  const std::pair<double, double> radians(Radians(limits[0]), Radians(limits[1]));
  if (!(radians.second - radians.first > kMinJointWidthRadians)) {
    node.Fail("the joint range is narrower than " + ToText(kMinJointWidthRadians) + " rad once in radians");
  }
  return radians;
}

namespace {

void ReadLimits(const ConfigNode& node, Joint* joint) {
  if (node.IsNull()) return;  // default ±180°
  std::tie(joint->lower, joint->upper) = JointLimitsFromConfig(node);
}

void ReadDistribution(const ConfigNode& node) {
  if (node.IsNull()) return;
  node.RequireOnlyKeys({"type"});
  const std::string type = node["type"].AsString();
  if (type != "uniform") node["type"].Fail("unknown joint distribution (valid: uniform)");
}

}  // namespace

Chain RobotFromConfig(const ConfigNode& node) {
  if (!node.IsMap()) node.Fail("a robot file must be a map with keys name, convention, joints (or urdf)");
  if (node.Has("urdf")) return UrdfRobotFromConfig(node);
  node.RequireOnlyKeys({"name", "convention", "joints", "tool"});
  const std::string name = node.Get("name", "robot");
  const ConfigNode convention_node = node["convention"];
  const std::string convention = convention_node.AsString();
  if (convention != "dh" && convention != "planar") convention_node.Fail("unknown convention (valid: dh, planar)");
  const bool planar = convention == "planar";

  const ConfigNode joints_node = node["joints"];
  if (!joints_node.IsSequence() || joints_node.size() == 0) joints_node.Fail("joints must be a non-empty list");
  if (joints_node.size() > static_cast<size_t>(kMaxRobotJoints)) {
    throw InputError(joints_node.source(), joints_node.path(), ToText(joints_node.size()) + " joints",
                     "a robot has at most " + ToText(kMaxRobotJoints) + " joints");
  }
  std::vector<Joint> joints;
  for (size_t i = 0; i < joints_node.size(); ++i) {
    const ConfigNode entry = joints_node[i];
    Joint joint;
    if (planar) {
      entry.RequireOnlyKeys({"length", "limits", "distribution"});
      const ConfigNode length = entry["length"];
      joint = PlanarJoint(ReadLength(length, length.AsDouble()));
      if (!(joint.link.translation.y() > 0.0)) length.Fail("link length must be positive");
    } else {
      entry.RequireOnlyKeys({"d", "a", "alpha", "offset", "limits", "distribution"});
      joint = DhJoint(ReadLength(entry["d"], 0.0), ReadLength(entry["a"], 0.0), ReadAngle(entry["alpha"]),
                      ReadAngle(entry["offset"]));
    }
    ReadLimits(entry["limits"], &joint);
    ReadDistribution(entry["distribution"]);
    joints.push_back(joint);
  }

  Eigen::Vector3d tool = Eigen::Vector3d::Zero();
  const ConfigNode tool_node = node["tool"];
  if (!tool_node.IsNull()) {
    const std::vector<double> values = tool_node.AsDoubles();
    const size_t expected = planar ? 2 : 3;
    if (values.size() != expected) tool_node.Fail("tool must have " + std::to_string(expected) + " coordinates");
    for (size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i]) || std::fabs(values[i]) > kMaxRobotLength) {
        tool_node.Fail("tool coordinates must be finite and within ±" + ToText(kMaxRobotLength) + " m");
      }
      tool[i] = values[i];
    }
  }
  if (planar) return Chain::Planar(name, joints, tool.head<2>());
  return Chain(name, joints, tool);
}

bool IsUrdfPath(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".urdf" || extension == ".xml";
}

Chain LoadRobotFile(const std::string& path) {
  if (IsUrdfPath(path)) return LoadUrdfFile(path);
  return RobotFromConfig(ConfigNode::LoadFile(path));
}

bool MakePreset(const std::string& name, Chain* chain) {
  if (name == "ur10e") {
    const double d[6] = {0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655};
    const double a[6] = {0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0};
    const double alpha_deg[6] = {90.0, 0.0, 0.0, 90.0, -90.0, 0.0};
    std::vector<Joint> joints;
    for (int i = 0; i < 6; ++i) joints.push_back(DhJoint(d[i], a[i], Radians(alpha_deg[i])));
    *chain = Chain("ur10e", joints, Eigen::Vector3d::Zero());
    return true;
  }
  if (name.rfind("planar-", 0) == 0) {
    const std::string count_text = name.substr(7);
    // At most two digits: planar-99999999999 is no preset (and no int).
    if (count_text.empty() || count_text.size() > 2 || count_text.find_first_not_of("0123456789") != std::string::npos)
      return false;
    const int links = std::stoi(count_text);
    if (links < 1 || links > 64) return false;
    *chain = Chain::Planar(name, std::vector<Joint>(links, PlanarJoint(1.0 / links)));
    return true;
  }
  return false;
}

std::vector<std::string> PresetNames() { return {"ur10e", "planar-N (N = 1 ... 64)"}; }

Chain ResolveRobot(const std::string& name_or_path, const std::string& flag) {
  Chain chain = Chain::Planar("", {Joint{}});
  if (MakePreset(name_or_path, &chain)) return chain;
  if (PathExists(name_or_path)) return LoadRobotFile(name_or_path);  // never opened here: a FIFO must not block
  throw InputError("command line", flag, name_or_path,
                   "neither a preset (ur10e, planar-N for N = 1 ... 64) nor a readable robot file");
}

Chain ResolveConfigRobot(const ConfigNode& node) {
  const std::string name = node.AsString();
  Chain chain = Chain::Planar("", {Joint{}});
  if (MakePreset(name, &chain)) return chain;
  const std::filesystem::path relative = std::filesystem::path(node.source()).parent_path() / name;
  if (PathExists(relative.string())) return LoadRobotFile(relative.string());
  if (PathExists(name)) return LoadRobotFile(name);
  node.Fail("neither a preset (ur10e, planar-N for N = 1 ... 64) nor a robot file");
}

Eigen::VectorXd Ur10eStartJoints() {
  Eigen::VectorXd q(6);
  q << 0.0, 0.0, -15.0, -75.0, 90.0, 225.0;
  return q * (M_PI / 180.0);
}

}  // namespace wsd

// Robots from YAML files (docs/formats.md, "Robot file"; degrees and metres) and built-in presets.
//
//   name: my-arm
//   convention: dh            # dh | planar
//   joints:                   # base to tip
//     - {d: 0.1807, a: 0.0, alpha: 90, offset: 0, limits: [-180, 180]}
//   tool: [0, 0, 0]           # optional; planar: [x, y]
//   planar joints: {length: 1.0, limits: [-90, 90]}; optional per joint: distribution: {type: uniform}
// or a YAML naming a URDF (urdf_robot.h):  {name: panda, urdf: panda.urdf, base: LINK, tip: LINK}
//
// Every problem is an InputError naming the file, the key path and the value. Guards: at most
// kMaxRobotJoints joints; lengths finite within ±kMaxRobotLength m; angles finite within
// ±kMaxRobotAngleDegrees; a joint range that is empty once converted to radians is rejected.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wsd/kinematics/chain.h"

namespace wsd {

class ConfigNode;

constexpr int kMaxRobotJoints = 64;
constexpr double kMaxRobotLength = 1000.0;      // [m]
constexpr double kMaxRobotAngleDegrees = 1e4;   // [deg]
constexpr double kMinJointWidthRadians = 1e-9;  // [rad]

// A robot YAML, or a URDF when the path ends in .urdf (urdf_robot.h: base the root link, tip the
// only leaf).
Chain LoadRobotFile(const std::string& path);
bool IsUrdfPath(const std::string& path);
Chain RobotFromConfig(const ConfigNode& node);

// Presets: "ur10e" (manufacturer DH, docs/mathematics.md, "The UR10e / PASS experiment", limits ±180°) and "planar-N"
// (N ≥ 1 links of length 1/N m, limits ±180°). Returns false when `name` is not a preset.
bool MakePreset(const std::string& name, Chain* chain);
std::vector<std::string> PresetNames();  // for help texts: "ur10e", "planar-N"

// A preset name or a robot file path; `flag` names the option in errors ("--robot").
Chain ResolveRobot(const std::string& name_or_path, const std::string& flag = "--robot");

// One joint's `[lower, upper]` in degrees (a robot file's `limits`, a config's `limits_deg`), in radians:
// finite, lower < upper, within ±kMaxRobotAngleDegrees, at most 720° wide and not empty in radians.
std::pair<double, double> JointLimitsFromConfig(const ConfigNode& node);

// A robot named in a config file: a preset, or a robot file path relative to the config file's
// folder (node.source()), then to the working directory. Errors name the config file and key.
Chain ResolveConfigRobot(const ConfigNode& node);

// The UR10e start configuration of the PASS experiment, [0, 0, −15, −75, 90, 225]° (radians).
Eigen::VectorXd Ur10eStartJoints();

}  // namespace wsd

// One entry of an experiment's `robots:` list (the moments and density kinds):
//
//   robots: [ur10e, ../robots/arm.yaml, {robot: planar-3, label: planar-3 ±90, limits_deg: [-90, 90]}]
//
// A preset or robot file (kinematics/robot_file.h ResolveConfigRobot), or a map with `robot`, an
// optional `label` (the rows' `robot` column; default the chain's name) and optional `limits_deg`:
// one [lower, upper] for every joint, or one per joint, replacing the robot's limits. Two entries of
// one label would give two runs one key, which the engine refuses (run_list.h).
#pragma once

#include <string>

#include "wsd/kinematics/chain.h"

namespace wsd {

class ConfigNode;

struct RobotEntry {
  std::string label;
  Chain chain;
};

RobotEntry RobotEntryFromConfig(const ConfigNode& node);

}  // namespace wsd

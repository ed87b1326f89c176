#include "wsd/harness/robot_entry.h"

#include <utility>
#include <vector>

#include "wsd/core/config_node.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {

RobotEntry RobotEntryFromConfig(const ConfigNode& node) {
  if (node.IsScalar()) {
    Chain chain = ResolveConfigRobot(node);
    return {chain.name(), chain};
  }
  node.RequireOnlyKeys({"robot", "label", "limits_deg"});
  Chain chain = ResolveConfigRobot(node["robot"]);
  const ConfigNode limits = node["limits_deg"];
  if (!limits.IsNull()) {
    std::vector<std::pair<double, double>> ranges;
    const bool one_for_all = limits.IsSequence() && limits.size() == 2 && limits[0].IsScalar();
    if (!one_for_all && limits.size() != static_cast<size_t>(chain.dof()))
      limits.Fail("give one [lower, upper] for all joints or one per joint (" + std::to_string(chain.dof()) + ")");
    for (int i = 0; i < chain.dof(); ++i) {
      const ConfigNode entry = one_for_all ? limits : limits[i];
      ranges.push_back(JointLimitsFromConfig(entry));
    }
    chain = chain.WithLimits(ranges);
  }
  return {node.Get("label", chain.name()), chain};
}

}  // namespace wsd

#include "wsd/cli/commands.h"

namespace wsd {

const std::vector<CommandEntry>& Commands() {
  static const std::vector<CommandEntry> commands = {
      {"moments", "workspace moments of a robot by one back end, as CSV", MomentsCommand},
      {"density", "a Gaussian-mixture workspace density (AGM-HOM or a baseline), as mixture JSON", DensityCommand},
      {"plan", "RRT* with the J1 and J2 costs on the task plane or in joint space (kind: plan YAML)", PlanCommand},
      {"run", "an experiment or sweep from YAML, into results/<experiment>/<UTC stamp>/", RunCommand},
      {"merge", "the results folders of a sweep's shards into one (every run exactly once)", MergeCommand},
      {"reach", "solution-count and capability maps without inverse kinematics, and pose queries", ReachCommand},
  };
  return commands;
}

}  // namespace wsd

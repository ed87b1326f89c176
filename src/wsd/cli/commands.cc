#include "wsd/cli/commands.h"

namespace wsd {

const std::vector<CommandEntry>& Commands() {
  static const std::vector<CommandEntry> commands = {
      {"moments", "workspace moments of a robot by one back end, as CSV", MomentsCommand},
      {"density", "a Gaussian-mixture workspace density (AGM-HOM or a baseline), as mixture JSON", DensityCommand},
      {"run", "an experiment or sweep from YAML, into results/<experiment>/<UTC stamp>/", RunCommand},
  };
  return commands;
}

}  // namespace wsd

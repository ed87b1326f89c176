#include "wsd/cli/commands.h"

namespace wsd {

const std::vector<CommandEntry>& Commands() {
  static const std::vector<CommandEntry> commands = {
      {"moments", "workspace moments of a robot by one back end, as CSV", MomentsCommand},
      {"run", "an experiment or sweep from YAML, into results/<experiment>/<UTC stamp>/", RunCommand},
  };
  return commands;
}

}  // namespace wsd

// wsd run FILE [--out DIR]
#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/harness/experiment.h"

namespace wsd {

int RunCommand(const Args& args) {
  ArgParser parser("wsd run FILE [--out DIR]",
                   "Runs an experiment or sweep described by a YAML file (its `kind` picks the runner)\n"
                   "and writes rows.csv, meta.json and per-run artifacts to DIR, by default\n"
                   "results/<experiment>/<UTC stamp>/. Example:\n"
                   "  wsd run experiments/moment_accuracy/experiment.yaml");
  parser.Positional("FILE", "experiment YAML").Option("--out", "DIR", "output folder", "", true);
  if (!parser.Parse(args)) return 0;
  return RunExperimentFile(parser.String("FILE"), parser.FlagSet("--out") ? parser.String("--out") : "");
}

}  // namespace wsd

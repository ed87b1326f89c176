// wsd merge OUT DIR... [--force]
#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/harness/results_folder.h"

namespace wsd {

int MergeCommand(const Args& args) {
  ArgParser parser("wsd merge OUT DIR... [--force]",
                   "Merges the results folders of the shards of one sweep (wsd run --shard K/N) into OUT:\n"
                   "rows.csv in run order, the shards' artifacts and a merged meta.json. The shards must\n"
                   "share one config hash and build (else exit 2), and every run must be recorded exactly\n"
                   "once (else the missing and duplicated runs are listed and the exit code is 1). Example:\n"
                   "  wsd merge results/sweep part0 part1 part2");
  parser.Positional("OUT", "output folder (new or empty; not one of the shards)")
      .Rest("DIR", "the shards' results folders (only read)")
      .Flag("--force", "replace the results in OUT");
  if (!parser.Parse(args)) return 0;
  return MergeResults(parser.String("OUT"), parser.RestValues(), parser.FlagSet("--force"));
}

}  // namespace wsd

// wsd run FILE [--out DIR] [--list] [--shard K/N] [--resume DIR [--retry-failed]] [--max-runs N] [--force]
#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/harness/run_engine.h"

namespace wsd {

int RunCommand(const Args& args) {
  ArgParser parser(
      "wsd run FILE [--out DIR] [--list] [--shard K/N] [--resume DIR [--retry-failed]] [--max-runs N] [--force]",
      "Runs an experiment or sweep described by a YAML file (its `kind` picks the runner; a `sweep:`\n"
      "block maps key paths to lists) and writes rows.csv (one row per run), meta.json and per-run\n"
      "artifacts to DIR, by default results/<experiment>/<UTC stamp>/. Progress goes to stderr.\n"
      "Examples:\n"
      "  wsd run experiments/moment_accuracy/experiment.yaml\n"
      "  wsd run sweep.yaml --list                       # index and key of every run, and the count\n"
      "  wsd run sweep.yaml --shard 0/4 --out part0      # runs i with i mod 4 = 0\n"
      "  wsd run sweep.yaml --resume part0               # after a crash: finish the missing runs");
  parser.Positional("FILE", "experiment YAML")
      .Option("--out", "DIR", "output folder (must be new or empty)", "", true)
      .Flag("--list", "print the run list (index, key) and its count; run nothing")
      .Option("--shard", "K/N", "run only runs i with i mod N = K (0 <= K < N)", "", true)
      .Option("--resume", "DIR", "continue the results folder DIR (same config): skip recorded runs", "", true)
      .Flag("--retry-failed", "with --resume: also re-run the runs recorded as failed")
      .Option("--max-runs", "N", "refuse lists longer than N runs (per shard)",
              std::to_string(RunOptions::kDefaultMaxRuns))
      .Flag("--force", "replace the results in an existing --out folder");
  if (!parser.Parse(args)) return 0;
  // Contradictions are refused, never resolved by ignoring a flag.
  const auto conflict = [&](const std::string& a, const std::string& b, const std::string& why) {
    if (parser.FlagSet(a) && parser.FlagSet(b))
      throw InputError("command line", a, parser.FlagSet(a) && a != "--list" && a != "--force" ? parser.String(a) : "",
                       "cannot be combined with " + b + " (" + why + ")");
  };
  conflict("--list", "--out", "--list writes nothing");
  conflict("--list", "--resume", "--list writes nothing");
  conflict("--list", "--force", "--list writes nothing");
  conflict("--list", "--retry-failed", "--list runs nothing");
  conflict("--resume", "--out", "--resume DIR writes into DIR");
  conflict("--resume", "--force", "--resume keeps the recorded runs; --force would replace them");
  if (parser.FlagSet("--retry-failed") && !parser.FlagSet("--resume"))
    throw InputError("command line", "--retry-failed", "", "needs --resume DIR");
  if (parser.FlagSet("--force") && !parser.FlagSet("--out"))
    throw InputError("command line", "--force", "", "needs --out DIR (a default folder is always new)");
  RunOptions options;
  options.file = parser.String("FILE");
  if (parser.FlagSet("--out")) options.out_dir = parser.String("--out");
  if (parser.FlagSet("--resume")) options.resume_dir = parser.String("--resume");
  if (parser.FlagSet("--shard")) ParseShard(parser.String("--shard"), &options);
  options.list = parser.FlagSet("--list");
  options.retry_failed = parser.FlagSet("--retry-failed");
  options.force = parser.FlagSet("--force");
  options.max_runs = parser.Int("--max-runs");
  if (options.max_runs < 1)
    throw InputError("command line", "--max-runs", parser.String("--max-runs"), "must be at least 1");
  return RunExperimentFile(options);
}

}  // namespace wsd

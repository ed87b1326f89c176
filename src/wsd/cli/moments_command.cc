// wsd moments --robot ROBOT --order D --backend NAME [--samples N] [--seed S] [--sampler pseudo|sobol]
//             [--cells C] [--angular-nodes A] [--out FILE]
#include <cstdio>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"

namespace wsd {

int MomentsCommand(const Args& args) {
  std::string backends;
  for (const std::string& name : MomentBackend::Names()) backends += (backends.empty() ? "" : ", ") + name;
  ArgParser parser("wsd moments --robot ROBOT --order D --backend NAME [options]",
                   "Raw moments E[x^k], |k| <= D, of the end-effector position, as the CSV\n"
                   "kx,ky,kz,value,stderr (planar: kx,ky,value,stderr). Example:\n"
                   "  wsd moments --robot ur10e --order 4 --backend exact --out ur10e_d4.csv");
  parser.Option("--robot", "ROBOT", "preset (ur10e, planar-N) or robot YAML file")
      .Option("--order", "D", "highest moment order, 1 ... " + std::to_string(kMaxMomentOrder))
      .Option("--backend", "NAME", "moment back end: " + backends, "exact")
      .Option("--samples", "N", "monte-carlo: number of samples", "100000")
      .Option("--seed", "S", "monte-carlo: seed", "1")
      .Option("--sampler", "KIND", "monte-carlo: pseudo or sobol", "pseudo")
      .Option("--cells", "C", "convolution: grid cells per axis", "64")
      .Option("--angular-nodes", "A", "convolution: nodes per joint angle (0: from the order)", "0")
      .Option("--out", "FILE", "write the CSV here instead of stdout", "", true);
  if (!parser.Parse(args)) return 0;

  const long long order = parser.Int("--order");
  ValidateMomentOrder(order, "command line", "--order");
  MomentOptions options;
  options.samples = parser.Int("--samples");
  const long long seed = parser.Int("--seed");
  if (seed < 0) throw InputError("command line", "--seed", ToText(seed), "must be non-negative");
  options.seed = static_cast<std::uint64_t>(seed);
  options.sampler = parser.String("--sampler");
  options.cells = parser.Int32("--cells");
  options.angular_nodes = parser.Int32("--angular-nodes");
  const auto backend = MomentBackend::Create(parser.String("--backend"), options);
  const Chain chain = ResolveRobot(parser.String("--robot"));

  const std::string csv = backend->Compute(chain, static_cast<int>(order)).moments.ToCsv();
  if (parser.FlagSet("--out")) WriteFileAtomically(parser.String("--out"), csv, "--out");
  else std::fputs(csv.c_str(), stdout);
  return 0;
}

}  // namespace wsd

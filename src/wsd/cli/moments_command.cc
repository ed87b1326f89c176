// wsd moments --robot ROBOT --order D --backend NAME [back-end options] [--out FILE]
// The back-end options are the flags of the moment back-end registry (MomentBackends()).
#include <cstdio>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/kinematics/pose_weight.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_cost.h"

namespace wsd {

int MomentsCommand(const Args& args) {
  const Registry<MomentBackend>& backends = MomentBackends();
  ArgParser parser("wsd moments --robot ROBOT --order D --backend NAME [options]",
                   "Raw moments E[x^k], |k| <= D, of the end-effector position, as the CSV\n"
                   "kx,ky,kz,value,stderr (planar: kx,ky,value,stderr). Example:\n"
                   "  wsd moments --robot ur10e --order 4 --backend exact --out ur10e_d4.csv\n"
                   "With --weight manipulability the moments are those of the manipulability-weighted\n"
                   "measure, E[w x^k] / E[w], and the total E[w] goes to stderr (docs/mathematics.md).\n\n"
                   "moment back ends and their options:\n" +
                       backends.Help());
  parser.Option("--robot", "ROBOT", "preset (ur10e, planar-N) or robot YAML file")
      .Option("--order", "D", "highest moment order, 1 ... " + std::to_string(kMaxMomentOrder))
      .Option("--backend", "NAME", "moment back end (see above)", "exact");
  AddRegistryOptions(backends, &parser);
  parser.Option("--out", "FILE", "write the CSV here instead of stdout", "", true);
  if (!parser.Parse(args)) return 0;
  if (parser.FlagSet("--out")) RefuseOutputOverInputs(parser.String("--out"), {parser.String("--robot")}, "--out");

  const long long order = parser.Int("--order");
  ValidateMomentOrder(order, "command line", "--order");
  const OptionOrigin origin = OptionOrigin::Flags("--backend");
  const Selection selection = backends.Select(parser.String("--backend"), RegistryFlags(backends, parser), origin);
  const auto backend = backends.Create(selection);
  const Chain chain = ResolveRobot(parser.String("--robot"));
  CheckMomentCost(selection, origin, chain, static_cast<int>(order));

  std::string csv;
  try {
    const MomentResult result = backend->Compute(chain, static_cast<int>(order));
    const MomentSet& moments = result.moments;
    if (!moments.values().allFinite()) throw std::runtime_error("the moments of " + chain.name() + " are not finite");
    csv = moments.ToCsv();
    if (selection.options.Has("weight") && selection.options.Text("weight") != "none") {
      std::fprintf(stderr, "wsd moments: total weight E[w] = %.10g (stderr %.3g); |Q| E[w] = %.10g\n",
                   result.total_weight, result.total_weight_stderr, JointBoxVolume(chain) * result.total_weight);
    }
  } catch (const InputError& error) {
    RethrowLocated(error, origin);
  }
  if (parser.FlagSet("--out"))
    WriteFileAtomically(parser.String("--out"), csv, "--out");
  else
    std::fputs(csv.c_str(), stdout);
  return 0;
}

}  // namespace wsd

// wsd density --robot ROBOT [--method agm-hom|gaussian|batch|em] [--order D] [--depth S]
//             [--fitter NAME] [--beta B] [--components K] [--batches b] [--samples N] [--seed S]
//             [--out FILE] [--metrics] [--reference-samples N] [--grid-cells C]
#include <cstdio>
#include <nlohmann/json.hpp>
#include <iostream>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/density/accuracy.h"
#include "wsd/gmm/mixture_fitter.h"
#include "wsd/gmm/mixture_moments.h"
#include "wsd/gmm/workspace_density.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/monte_carlo_backend.h"
#include "wsd/moments/moment_recursion.h"

namespace wsd {
namespace {

long long NonNegative(const ArgParser& parser, const std::string& flag) {
  const long long value = parser.Int(flag);
  if (value < 0) throw InputError("command line", flag, ToText(value), "must be non-negative");
  return value;
}

}  // namespace

int DensityCommand(const Args& args) {
  std::string fitters;
  for (const std::string& name : MixtureFitter::Names()) fitters += (fitters.empty() ? "" : ", ") + name;
  ArgParser parser("wsd density --robot ROBOT [--method M] [--order D] [--depth S] [options]",
                   "A Gaussian-mixture workspace density as mixture JSON (base frame, metres). Example:\n"
                   "  wsd density --robot ur10e --order 4 --depth 2 --fitter ceres --out ur10e.json --metrics");
  parser.Option("--robot", "ROBOT", "preset (ur10e, planar-N) or robot YAML file")
      .Option("--method", "M", "agm-hom, gaussian, batch or em", "agm-hom")
      .Option("--order", "D", "agm-hom: moment order, 2 ... " + std::to_string(kMaxMomentOrder), "4")
      .Option("--depth", "S", "agm-hom: split/fit levels, (2r)^S components", "2")
      .Option("--fitter", "NAME", "agm-hom: " + fitters, "ceres")
      .Option("--beta", "B", "agm-hom: split factor in (0, 1)", "0.5")
      .Option("--components", "K", "em: mixture components", "36")
      .Option("--batches", "b", "batch: batches per joint (b^n components)", "2")
      .Option("--samples", "N", "em: Monte Carlo training samples", "200000")
      .Option("--seed", "S", "em: seed of the training samples and k-means++", "1")
      .Option("--out", "FILE", "write the mixture JSON here instead of stdout", "", true)
      .Flag("--metrics", "print metrics as `name value` lines (stdout with --out, else stderr)")
      .Option("--reference-samples", "N", "metrics: Monte Carlo reference size (seed = --seed + 1000003)", "1000000")
      .Option("--grid-cells", "C", "metrics: grid cells per axis", "32");
  if (!parser.Parse(args)) return 0;

  const Chain chain = ResolveRobot(parser.String("--robot"));
  DensitySpec spec;
  spec.method = parser.String("--method");
  spec.order = parser.Int32("--order");
  spec.depth = parser.Int32("--depth");
  spec.fitter = parser.String("--fitter");
  spec.beta = parser.Double("--beta");
  spec.components = parser.Int32("--components");
  spec.batches = parser.Int32("--batches");
  spec.samples = parser.Int("--samples");
  spec.seed = static_cast<std::uint64_t>(NonNegative(parser, "--seed"));
  const long long reference_samples = parser.Int("--reference-samples");
  if (reference_samples < 1 || reference_samples > kMaxHeldSamples)
    throw InputError("command line", "--reference-samples", ToText(reference_samples), "must be from 1 to " + ToText(kMaxHeldSamples));
  const long long grid_cells = parser.Int("--grid-cells");
  if (grid_cells < 1 || grid_cells > 256) throw InputError("command line", "--grid-cells", ToText(grid_cells), "must be 1 ... 256");
  try {
    ValidateDensitySpec(chain, spec);
  } catch (const InputError& error) {
    RethrowLocated(error, OptionOrigin::Flags("--method"));
  }

  const WorkspaceDensity density = BuildWorkspaceDensity(chain, spec);
  const std::string meta = nlohmann::ordered_json{{"robot", chain.name()},
                                                  {"method", spec.method},
                                                  {"seconds", density.seconds},
                                                  {"termination", density.termination}}.dump();
  const std::string json = density.mixture.ToJson(meta);
  if (parser.FlagSet("--out")) WriteFileAtomically(parser.String("--out"), json, "--out");
  else std::fputs(json.c_str(), stdout);

  if (parser.FlagSet("--metrics")) {
    const Eigen::MatrixXd reference = SampleWorkspace(chain, reference_samples, spec.seed + 1000003);
    const DensityAccuracy accuracy = MeasureAccuracy(
        [&](const Eigen::MatrixXd& points) { return density.mixture.LogDensities(points); }, reference,
        static_cast<int>(grid_cells));
    const int order = std::max(2, spec.order);
    const MomentSet exact = ChainMoments(chain, order, UniformCharacteristics(chain, order));
    const std::vector<double> moment_errors = MaxRelativeErrorPerOrder(MixtureMoments(density.mixture, order), exact);
    std::FILE* stream = parser.FlagSet("--out") ? stdout : stderr;
    std::fprintf(stream, "components %d\nseconds %.6g\niterations %d\nconverged %d\n", density.mixture.size(),
                 density.seconds, density.iterations, density.converged ? 1 : 0);
    std::fprintf(stream, "log_likelihood %.6f\nhellinger %.6f\ntotal_variation %.6f\nkl %.6f\nise %.6g\n",
                 accuracy.log_likelihood, accuracy.hellinger, accuracy.total_variation, accuracy.kl, accuracy.ise);
    for (size_t d = 0; d < moment_errors.size(); ++d) std::fprintf(stream, "moment_error_%zu %.3g\n", d + 1, moment_errors[d]);
  }
  return 0;
}

}  // namespace wsd

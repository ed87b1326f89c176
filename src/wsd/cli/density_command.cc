// wsd density --robot ROBOT [--method NAME] [method options] [--out FILE] [--metrics]
//             [--reference-samples N] [--grid-cells C]
// The methods and their options are those of the density family (DensityMethods()); every one but histogram writes a
// file.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/density/accuracy.h"
#include "wsd/density/density_method.h"
#include "wsd/gmm/mixture_moments.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_recursion.h"
#include "wsd/moments/monte_carlo_backend.h"

namespace wsd {

int DensityCommand(const Args& args) {
  const Registry<DensityMethod>& methods = DensityMethods();
  ArgParser parser(
      "wsd density --robot ROBOT [--method NAME] [options]",
      "A workspace density as mixture JSON, or the max-entropy density file (base frame, metres). Examples:\n"
      "  wsd density --robot ur10e --order 4 --depth 2 --fitter ceres --out ur10e.json --metrics\n"
      "  wsd density --robot ur10e --method maxent --order 8 --out ur10e_maxent.json --metrics\n\n"
      "density methods and their options (every one but histogram writes a file):\n" +
          methods.Help());
  parser.Option("--robot", "ROBOT", "preset (ur10e, planar-N) or robot YAML file")
      .Option("--method", "NAME", "density method (see above)", "agm-hom");
  AddRegistryOptions(methods, &parser);
  parser.Option("--out", "FILE", "write the density file here instead of stdout", "", true)
      .Flag("--metrics", "print metrics as `name value` lines (stdout with --out, else stderr)")
      .Option("--reference-samples", "N",
              "metrics: Monte Carlo reference size (seed = the method's seed, else 1, + 1000003)", "1000000")
      .Option("--grid-cells", "C", "metrics: grid cells per axis", "32");
  if (!parser.Parse(args)) return 0;
  if (parser.FlagSet("--out")) RefuseOutputOverInputs(parser.String("--out"), {parser.String("--robot")}, "--out");

  const Chain chain = ResolveRobot(parser.String("--robot"));
  const OptionOrigin origin = OptionOrigin::Flags("--method");
  const Selection selection = methods.Select(parser.String("--method"), RegistryFlags(methods, parser), origin);
  const std::unique_ptr<DensityMethod> method = methods.Create(selection);
  const long long reference_samples = parser.Int("--reference-samples");
  if (reference_samples < 1 || reference_samples > kMaxHeldSamples)
    throw InputError("command line", "--reference-samples", ToText(reference_samples),
                     "must be from 1 to " + ToText(kMaxHeldSamples));
  const long long grid_cells = parser.Int("--grid-cells");
  if (grid_cells < 1 || grid_cells > 256)
    throw InputError("command line", "--grid-cells", ToText(grid_cells), "must be 1 ... 256");
  // Nothing given is silently ignored: the metrics' options without --metrics, and a method option
  // the chosen configuration does not use (maxent's --samples and --seed without Monte Carlo moments).
  for (const char* flag : {"--reference-samples", "--grid-cells"})
    if (parser.FlagSet(flag) && !parser.FlagSet("--metrics"))
      throw InputError("command line", flag, parser.String(flag), "is an option of --metrics, which is not given");
  for (const OptionSpec& option : selection.entry->options)
    if (parser.FlagSet(FlagName(option.name)) && method->OptionColumn(option.name).empty())
      throw InputError("command line", FlagName(option.name), parser.String(FlagName(option.name)),
                       "is not used by " + selection.name + " as configured, so it would be ignored");
  try {
    method->Validate(chain);
  } catch (const InputError& error) {
    RethrowLocated(error, origin);
  }
  if (!method->WritesFile()) {
    throw InputError("command line", "--method", selection.name,
                     "gives no density file to write; use it in a density experiment (kind: density)");
  }
  const DensityEstimate density = method->Estimate(chain, nullptr);
  const GaussianMixture* mixture = density.density->mixture();
  nlohmann::ordered_json meta_json{{"robot", chain.name()},
                                   {"method", selection.entry->name},
                                   {"seconds", density.seconds},
                                   {"termination", density.termination}};
  if (density.solution_count_scale) meta_json["solution_count_scale"] = *density.solution_count_scale;
  const std::string meta = meta_json.dump();
  const std::string json = density.density->ToJson(meta);
  if (parser.FlagSet("--out"))
    WriteFileAtomically(parser.String("--out"), json, "--out");
  else
    std::fputs(json.c_str(), stdout);

  if (parser.FlagSet("--metrics")) {
    const std::uint64_t seed =
        selection.options.Has("seed") ? static_cast<std::uint64_t>(selection.options.Int("seed")) : 1;
    const Eigen::MatrixXd reference = SampleWorkspace(chain, reference_samples, seed + 1000003);
    const DensityAccuracy accuracy =
        MeasureAccuracy([&](const Eigen::MatrixXd& points) { return density.density->LogDensities(points); }, reference,
                        static_cast<int>(grid_cells));
    std::FILE* stream = parser.FlagSet("--out") ? stdout : stderr;
    std::fprintf(stream, "components %lld\nseconds %.6g\niterations %d\nconverged %d\n", density.density->components(),
                 density.seconds, density.iterations, density.converged ? 1 : 0);
    std::fprintf(stream, "log_likelihood %.6f\nhellinger %.6f\ntotal_variation %.6f\nkl %.6f\nise %.6g\n",
                 accuracy.log_likelihood, accuracy.hellinger, accuracy.total_variation, accuracy.kl, accuracy.ise);
    // A mixture's moment errors to the method's `order` option (4 for methods without one); maxent
    // matches its moments by construction and reports its basis-moment mismatch on the validation rule.
    if (mixture != nullptr) {
      const int order = static_cast<int>(selection.options.Has("order") ? selection.options.Int("order") : 4);
      const MomentSet exact = ChainMoments(chain, order, UniformCharacteristics(chain, order));
      const std::vector<double> moment_errors = MaxRelativeErrorPerOrder(MixtureMoments(*mixture, order), exact);
      for (size_t d = 0; d < moment_errors.size(); ++d)
        std::fprintf(stream, "moment_error_%zu %.3g\n", d + 1, moment_errors[d]);
    } else if (density.final_residual) {
      std::fprintf(stream, "moment_mismatch %.3g\n", *density.final_residual);
    }
  }
  return 0;
}

}  // namespace wsd

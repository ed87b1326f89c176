// wsd reach --robot ROBOT --cell H [--samples N] [--seed S] [--sampler pseudo|sobol]
//           [--orientation-cells K] [--weight manipulability|none] --out DIR
// wsd reach --map FILE --position X,Y[,Z] [--quaternion W,X,Y,Z | --angle DEG]
#include <Eigen/Geometry>
#include <cstdio>
#include <sstream>

#include "wsd/cli/args.h"
#include "wsd/cli/commands.h"
#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/format.h"
#include "wsd/core/parse.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/reach/reach_map.h"
#include "wsd/reach/reach_map_file.h"

namespace wsd {
namespace {

// "a,b,c" as `count` finite numbers (count 0: 2 or 3), else an InputError naming the flag.
std::vector<double> NumberList(const std::string& text, const std::string& flag, size_t count) {
  std::vector<double> values;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    const ParsedNumber number = ParseNumber(item);
    if (!number.value) throw InputError("command line", flag, text, "expected numbers separated by commas");
    values.push_back(*number.value);
  }
  const bool fits = count == 0 ? values.size() == 2 || values.size() == 3 : values.size() == count;
  if (!fits) {
    throw InputError("command line", flag, text,
                     "expected " + (count == 0 ? std::string("2 (planar) or 3") : std::to_string(count)) + " numbers");
  }
  return values;
}

int Query(const ArgParser& parser) {
  const std::string path = parser.String("--map");
  const CapabilityFile map = CapabilityFile::Read(path);
  const std::vector<double> position = NumberList(parser.String("--position"), "--position", map.planar ? 2 : 3);
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  if (map.planar) {
    if (parser.FlagSet("--quaternion"))
      throw InputError("command line", "--quaternion", parser.String("--quaternion"), "a planar map takes --angle DEG");
    if (parser.FlagSet("--angle"))
      rotation =
          Eigen::AngleAxisd(parser.Double("--angle") * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    if (parser.FlagSet("--angle"))
      throw InputError("command line", "--angle", parser.String("--angle"), "a spatial map takes --quaternion W,X,Y,Z");
    if (parser.FlagSet("--quaternion")) {
      const std::vector<double> q = NumberList(parser.String("--quaternion"), "--quaternion", 4);
      const Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
      if (!(quaternion.norm() > 1e-12))
        throw InputError("command line", "--quaternion", parser.String("--quaternion"), "is not a rotation (norm 0)");
      rotation = quaternion.normalized().toRotationMatrix();
    }
  }
  const Eigen::Vector3d point(position[0], position[1], map.planar ? 0.0 : position[2]);
  const double count = map.SolutionCount(point, rotation);
  std::printf("solution_count,reachable\n%s,%s\n", FormatNumber(count).c_str(), count > 0.0 ? "yes" : "no");
  CheckStdout();
  return 0;
}

}  // namespace

int ReachCommand(const Args& args) {
  ArgParser parser(
      "wsd reach --robot ROBOT --cell H [options] --out DIR   |   wsd reach --map FILE --position X,Y,Z [--quaternion "
      "W,X,Y,Z]",
      "Solution-count and capability maps without inverse kinematics (docs/mathematics.md, \"Reachability\n"
      "without inverse kinematics\"): joint samples weighted by their manipulability, binned by tool point and\n"
      "tool rotation. Writes DIR/positions.csv (x,y,z,S,S_stderr,R_bins,samples: S the mean IK solution count\n"
      "of the cell) and DIR/capability.h5 (docs/formats.md, \"Reach maps\"). With --map: the estimated solution\n"
      "count of one pose from a capability.h5, and whether the map reaches it. Examples:\n"
      "  wsd reach --robot ur10e --cell 0.05 --samples 1e9 --out /tmp/ur10e-reach\n"
      "  wsd reach --map /tmp/ur10e-reach/capability.h5 --position 0.5,0.2,0.4 --quaternion 1,0,0,0");
  parser.Option("--robot", "ROBOT", "preset (ur10e, planar-N), robot YAML or URDF", "", true)
      .Option("--cell", "H", "position cell edge [m]", "", true)
      .Option("--samples", "N", "joint samples", "1e7")
      .Option("--seed", "S", "seed of the samples", "1")
      .Option("--sampler", "NAME", "pseudo or sobol", "pseudo")
      .Option("--orientation-cells", "K", "orientation cells: 72, 576, 4608, 36864 (planar: 1 ... 3600; 0: none)", "72")
      .Option("--weight", "NAME", "manipulability (solution counts) or none (FK hit counts)", "manipulability")
      .Option("--out", "DIR", "output folder (created; positions.csv and capability.h5 are replaced)", "", true)
      .Option("--map", "FILE", "a capability.h5 to query", "", true)
      .Option("--position", "X,Y[,Z]", "the query's tool point [m]", "", true)
      .Option("--quaternion", "W,X,Y,Z", "the query's tool rotation (default: identity)", "", true)
      .Option("--angle", "DEG", "planar maps: the query's tool angle", "", true);
  if (!parser.Parse(args)) return 0;
  if (parser.FlagSet("--map")) {
    for (const char* flag : {"--robot", "--cell", "--out"})
      if (parser.FlagSet(flag)) throw InputError("command line", flag, parser.String(flag), "not with --map (a query)");
    if (!parser.FlagSet("--position"))
      throw InputError("command line", "--position", "", "a query (--map) needs --position");
    return Query(parser);
  }
  for (const char* flag : {"--robot", "--cell", "--out"})
    if (!parser.FlagSet(flag)) throw InputError("command line", flag, "", "is required to build a map");
  for (const char* flag : {"--position", "--quaternion", "--angle"})
    if (parser.FlagSet(flag)) throw InputError("command line", flag, parser.String(flag), "only with --map (a query)");

  ReachMapOptions options;
  options.cell = parser.Double("--cell");
  options.samples = parser.Int("--samples");
  const long long seed = parser.Int("--seed");
  if (seed < 0) throw InputError("command line", "--seed", parser.String("--seed"), "must be non-negative");
  options.seed = static_cast<std::uint64_t>(seed);
  const std::string sampler = parser.String("--sampler");
  if (sampler != "pseudo" && sampler != "sobol")
    throw InputError("command line", "--sampler", sampler, "expected pseudo or sobol");
  options.sampler = sampler == "sobol" ? Sampler::kSobol : Sampler::kPseudo;
  options.orientation_cells = parser.Int("--orientation-cells");
  options.weight = ParseSampleWeight(parser.String("--weight"), "command line", "--weight");
  const Chain chain = ResolveRobot(parser.String("--robot"));
  try {
    ValidateReachMapOptions(chain, options);
  } catch (const InputError& error) {
    const std::string flag =
        "--" + (error.key() == "orientation_cells" ? std::string("orientation-cells") : error.key());
    throw InputError("command line", flag, parser.String(flag), error.problem());
  }
  CheckResources(ReachMapCost(chain, options), "command line", "--cell", parser.String("--cell"),
                 "the reach map of " + chain.name());
  const std::string out = parser.String("--out");
  RefuseOutputOverInputs(out, {parser.String("--robot")}, "--out");
  MakeDirectories(out, "--out");
  const FolderLock lock(out, "--out");
  const Stopwatch clock;
  const ReachMap map = BuildReachMap(chain, options);
  const double seconds = clock.Seconds();
  WriteReachMap(map, chain.name(), out);
  long long hit = 0;
  for (long long c = 0; c < map.grid.size(); ++c) hit += map.hits[c] > 0;
  std::fprintf(stderr, "wsd reach: %lld samples in %.3g s (%.3g M/s), %lld of %lld cells hit: %s\n", options.samples,
               seconds, options.samples / seconds * 1e-6, hit, map.grid.size(), ShownPath(out).c_str());
  return 0;
}

}  // namespace wsd

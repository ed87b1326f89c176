#include "wsd/harness/moments_experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/harness/records.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_cost.h"

namespace wsd {
namespace {

struct RobotCase {
  std::string label;
  Chain chain;
};

struct BackendCase {
  Selection selection;      // name and options, validated by the registry
  OptionOrigin origin;      // the config entry, for errors a back end raises while computing
  std::vector<int> orders;  // empty: all orders of the experiment
  bool random = false;
};

RobotCase ParseRobot(const ConfigNode& node) {
  if (node.IsScalar()) {
    Chain chain = ResolveConfigRobot(node);
    return {chain.name(), chain};
  }
  node.RequireOnlyKeys({"robot", "label", "limits_deg"});
  Chain chain = ResolveConfigRobot(node["robot"]);
  const ConfigNode limits = node["limits_deg"];
  if (!limits.IsNull()) {
    std::vector<std::pair<double, double>> ranges;
    const bool one_for_all = limits.IsSequence() && limits.size() == 2 && limits[0].IsScalar();
    if (!one_for_all && limits.size() != static_cast<size_t>(chain.dof()))
      limits.Fail("give one [lower, upper] for all joints or one per joint (" + std::to_string(chain.dof()) + ")");
    for (int i = 0; i < chain.dof(); ++i) {
      const ConfigNode entry = one_for_all ? limits : limits[i];
      const std::vector<double> pair = entry.AsDoubles();
      if (pair.size() != 2) entry.Fail("limits must be [lower, upper] in degrees");
      if (!(pair[0] < pair[1])) entry.Fail("lower limit must be below upper limit");
      ranges.emplace_back(pair[0] * M_PI / 180.0, pair[1] * M_PI / 180.0);
    }
    chain = chain.WithLimits(ranges);
  }
  return {node.Get("label", chain.name()), chain};
}

std::vector<ConfigNode> Values(const ConfigNode& node) {
  std::vector<ConfigNode> values;
  if (node.IsSequence()) for (size_t i = 0; i < node.size(); ++i) values.push_back(node[i]);
  else if (!node.IsNull()) values.push_back(node);
  return values;
}

std::vector<int> ParseOrders(const ConfigNode& node) {
  std::vector<int> orders;
  for (const ConfigNode& value : Values(node)) {
    const long long order = value.AsInt();
    ValidateMomentOrder(order, value.source(), value.path());
    orders.push_back(static_cast<int>(order));
  }
  return orders;
}

// One case per combination of list-valued options (MomentBackends().Expand); the seed of a random
// back end is the experiment's unless the entry gives its own.
std::vector<BackendCase> ParseBackend(const ConfigNode& node, std::uint64_t seed) {
  const std::vector<int> orders = node.IsMap() ? ParseOrders(node["orders"]) : std::vector<int>{};
  std::vector<BackendCase> cases;
  for (Selection& selection : MomentBackends().Expand(node, {"orders"})) {
    if (selection.options.Has("seed") && !node.Has("seed"))
      selection.options.Set("seed", static_cast<long long>(seed));
    cases.push_back({selection, OptionOrigin::Config(node), orders, false});
  }
  return cases;
}

std::string JointsText(const Chain& chain) { return std::to_string(chain.dof()); }

}  // namespace

int RunMomentsExperiment(const ConfigNode& config, const ExperimentContext& context) {
  config.RequireOnlyKeys({"kind", "name", "description", "robots", "orders", "backends", "repetitions", "seed"});
  const std::string& experiment = context.name;

  // Validate everything before the first run.
  std::vector<RobotCase> robots;
  const ConfigNode robots_node = config["robots"];
  if (!robots_node.IsSequence() || robots_node.size() == 0) robots_node.Fail("robots must be a non-empty list");
  for (size_t i = 0; i < robots_node.size(); ++i) robots.push_back(ParseRobot(robots_node[i]));
  const std::vector<int> orders = ParseOrders(config["orders"]);
  if (orders.empty()) config["orders"].Fail("orders must be a non-empty list");
  const long long repetitions = config.Get("repetitions", 1);
  if (repetitions < 1) config["repetitions"].Fail("must be at least 1");
  const long long seed = config.Get("seed", 1);
  if (seed < 0) config["seed"].Fail("must be non-negative");
  std::vector<BackendCase> backends;
  const ConfigNode backends_node = config["backends"];
  if (!backends_node.IsSequence() || backends_node.size() == 0) backends_node.Fail("backends must be a non-empty list");
  for (size_t i = 0; i < backends_node.size(); ++i) {
    for (BackendCase& item : ParseBackend(backends_node[i], static_cast<std::uint64_t>(seed))) {
      item.selection.name = MomentBackends().Create(item.selection)->name();
      item.random = item.selection.options.Has("seed");
      backends.push_back(item);
    }
  }
  const int max_order = *std::max_element(orders.begin(), orders.end());
  // Every run's memory and the whole sweep's work, before the first run (docs/limits.md,
  // "Resource guards")..
  double operations = 0.0;
  for (const RobotCase& robot : robots)
    for (int order : orders)
      for (const BackendCase& item : backends) {
        if (!item.orders.empty() && !std::count(item.orders.begin(), item.orders.end(), order)) continue;
        CheckMomentCost(item.selection, item.origin, robot.chain, order);
        operations += (EstimateMomentCost(item.selection, robot.chain, order).operations + kOperationsPerRun) *
                      static_cast<double>(repetitions);
      }
  CheckResources({0.0, operations}, config.source(), repetitions > 1 ? "repetitions" : "backends",
                 repetitions > 1 ? ToText(repetitions) : ToText(backends.size()) + " cases",
                 "the whole sweep of " + ToText(robots.size()) + " robots x " + ToText(orders.size()) + " orders x " +
                     ToText(backends.size()) + " back-end cases x " + ToText(repetitions) + " repetitions");

  if (!PrepareOutput(context, config, "{\"seed\": " + std::to_string(seed) + "}")) return 0;
  // The option columns are the registry's options (the seed has its own column, after repetition).
  std::vector<std::string> option_columns;
  for (const OptionSpec& spec : MomentBackends().AllOptions())
    if (spec.name != "seed") option_columns.push_back(spec.name);
  std::vector<std::string> columns = {"experiment", "robot", "joints", "order", "backend"};
  columns.insert(columns.end(), option_columns.begin(), option_columns.end());
  columns.insert(columns.end(), {"repetition", "seed", "evaluations", "time_s", "exact_time_s"});
  for (int d = 1; d <= max_order; ++d) columns.push_back("err_" + std::to_string(d));
  columns.insert(columns.end(), {"max_abs_z", "status", "error"});
  CsvWriter rows(context.out_dir + "/rows.csv", columns);

  long long total = 0, done = 0;
  for (size_t r = 0; r < robots.size(); ++r)
    for (int order : orders)
      for (const BackendCase& item : backends)
        if (item.orders.empty() || std::count(item.orders.begin(), item.orders.end(), order)) total += repetitions;

  const auto exact = MomentBackend::Create("exact");
  int failures = 0, unsupported_runs = 0;
  for (const RobotCase& robot : robots) {
    for (int order : orders) {
      Stopwatch exact_clock;
      const MomentSet reference = exact->Compute(robot.chain, order).moments;
      const double exact_time = exact_clock.Seconds();
      for (const BackendCase& item : backends) {
        if (!item.orders.empty() && !std::count(item.orders.begin(), item.orders.end(), order)) continue;
        for (long long repetition = 0; repetition < repetitions; ++repetition) {
          Selection selection = item.selection;
          if (item.random) {
            const auto base = static_cast<std::uint64_t>(selection.options.Int("seed"));
            selection.options.Set("seed", static_cast<long long>(base + static_cast<std::uint64_t>(repetition)));
          }
          const OptionValues& options = selection.options;
          std::vector<std::string> row = {experiment, robot.label, JointsText(robot.chain), std::to_string(order),
                                          selection.name};
          for (const std::string& column : option_columns) row.push_back(options.Format(column));
          row.insert(row.end(), {std::to_string(repetition), options.Format("seed")});
          std::string status = "ok", error;
          try {
            const auto backend = MomentBackends().Create(selection);
            Stopwatch clock;
            const MomentResult result = [&] {
              try {
                return backend->Compute(robot.chain, order);
              } catch (const InputError& error) {
                RethrowLocated(error, item.origin);
              }
            }();
            const double seconds = clock.Seconds();
            const std::vector<double> errors = MaxRelativeErrorPerOrder(result.moments, reference);
            double max_z = 0.0;
            for (int i = 1; i < reference.size(); ++i) {
              const double se = result.moments.standard_errors()[i];
              if (se > 0.0) max_z = std::max(max_z, std::fabs(result.moments.values()[i] - reference.values()[i]) / se);
            }
            row.insert(row.end(), {std::to_string(result.evaluations), CsvNumber(seconds), CsvNumber(exact_time)});
            for (int d = 1; d <= max_order; ++d) row.push_back(d <= order ? CsvNumber(errors[d - 1]) : "");
            row.push_back(item.random ? CsvNumber(max_z) : "");
          } catch (const UnsupportedError& unsupported) {  // the back end cannot serve this chain
            status = "unsupported";
            error = unsupported.what();
            ++unsupported_runs;
            row.resize(columns.size() - 2);
          } catch (const std::exception& failure) {
            status = "failed";
            error = failure.what();
            ++failures;
            row.resize(columns.size() - 2);
          }
          row.push_back(status);
          row.push_back(error);
          rows.Row(row);
          std::fprintf(stderr, "[%lld/%lld] %s order %d %s%s: %s\n", ++done, total, robot.label.c_str(), order,
                       selection.name.c_str(), item.random ? (" N=" + options.Format("samples")).c_str() : "",
                       status.c_str());
        }
      }
    }
  }
  std::fprintf(stderr, "wrote %s/rows.csv (%lld runs, %d failed, %d unsupported)\n", context.out_dir.c_str(), done,
               failures, unsupported_runs);
  return failures ? 1 : 0;
}

}  // namespace wsd

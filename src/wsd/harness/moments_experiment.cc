#include "wsd/harness/moments_experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/resource_limits.h"
#include "wsd/core/timing.h"
#include "wsd/harness/records.h"
#include "wsd/harness/robot_entry.h"
#include "wsd/moments/moment_backend.h"
#include "wsd/moments/moment_cost.h"

namespace wsd {
namespace {

struct BackendCase {
  Selection selection;      // name and options, validated by the registry
  OptionOrigin origin;      // the config entry, for errors a back end raises while computing
  std::vector<int> orders;  // empty: all orders of the experiment
  bool random = false;
};

std::vector<ConfigNode> Values(const ConfigNode& node) {
  std::vector<ConfigNode> values;
  if (node.IsSequence())
    for (size_t i = 0; i < node.size(); ++i) values.push_back(node[i]);
  else if (!node.IsNull())
    values.push_back(node);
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
    // The kind scores back ends against the exact recursion of the plain measure.
    if (selection.options.Has("weight") && selection.options.Text("weight") != "none") {
      throw InputError(node.source(), node.path() + ".weight", selection.options.Text("weight"),
                       "the moments kind measures back ends against the exact recursion, which has no weight "
                       "(weighted moments: wsd moments --weight, or kind: reach-maps)");
    }
    if (selection.options.Has("seed") && !node.Has("seed")) selection.options.Set("seed", static_cast<long long>(seed));
    cases.push_back({selection, OptionOrigin::Config(node), orders, false});
  }
  return cases;
}

std::string JointsText(const Chain& chain) { return std::to_string(chain.dof()); }

// The runs of one config: robots × orders × back-end configurations (those that take the order)
// × repetitions, in that nesting order.
class MomentsPlan : public RunPlan {
 public:
  MomentsPlan(const ConfigNode& config, const ExperimentContext& context) : experiment_(context.name) {
    config.RequireOnlyKeys({"kind", "name", "description", "robots", "orders", "backends", "repetitions", "seed"});
    const ConfigNode robots_node = config["robots"];
    if (!robots_node.IsSequence() || robots_node.size() == 0) robots_node.Fail("robots must be a non-empty list");
    for (size_t i = 0; i < robots_node.size(); ++i) robots_.push_back(RobotEntryFromConfig(robots_node[i]));
    if (!config["orders"].IsSequence() || config["orders"].size() == 0)
      config["orders"].Fail("orders must be a non-empty list (write [4] for one order)");
    const std::vector<int> orders = ParseOrders(config["orders"]);
    repetitions_ = config.Get("repetitions", 1);
    if (repetitions_ < 1) config["repetitions"].Fail("must be at least 1");
    const long long seed = config.Get("seed", 1);
    if (seed < 0) config["seed"].Fail("must be non-negative");
    const ConfigNode backends_node = config["backends"];
    if (!backends_node.IsSequence() || backends_node.size() == 0)
      backends_node.Fail("backends must be a non-empty list");
    for (size_t i = 0; i < backends_node.size(); ++i) {
      for (BackendCase& item : ParseBackend(backends_node[i], static_cast<std::uint64_t>(seed))) {
        item.selection.name = MomentBackends().Create(item.selection)->name();
        item.random = item.selection.options.Has("seed");
        backends_.push_back(item);
      }
    }
    // The option columns are the registry's options (the seed has its own column, after repetition;
    // the weight is refused above).
    for (const OptionSpec& spec : MomentBackends().AllOptions())
      if (spec.name != "seed" && spec.name != "weight") option_columns_.push_back(spec.name);
    max_order_ = *std::max_element(orders.begin(), orders.end());
    for (size_t r = 0; r < robots_.size(); ++r)
      for (int order : orders)
        for (size_t b = 0; b < backends_.size(); ++b)
          if (backends_[b].orders.empty() || std::count(backends_[b].orders.begin(), backends_[b].orders.end(), order))
            cases_.push_back({r, order, b});
    // Every run's memory and the whole list's work, before the first run (docs/limits.md,
    // "Resource guards").
    double operations = 0.0;
    for (const Case& run : cases_) {
      const BackendCase& item = backends_[run.backend];
      CheckMomentCost(item.selection, item.origin, robots_[run.robot].chain, run.order);
      operations +=
          (EstimateMomentCost(item.selection, robots_[run.robot].chain, run.order).operations + kOperationsPerRun) *
          static_cast<double>(repetitions_);
    }
    CheckResources({0.0, operations}, config.source(), repetitions_ > 1 ? "repetitions" : "backends",
                   repetitions_ > 1 ? ToText(repetitions_) : ToText(backends_.size()) + " cases",
                   "the whole sweep of " + ToText(robots_.size()) + " robots x " + ToText(orders.size()) +
                       " orders x " + ToText(backends_.size()) + " back-end cases x " + ToText(repetitions_) +
                       " repetitions");
  }

  long long size() const override { return RunCountProduct(static_cast<long long>(cases_.size()), repetitions_); }

  std::vector<std::string> ParameterColumns() const override {
    std::vector<std::string> columns = {"experiment", "robot", "joints", "order", "backend"};
    columns.insert(columns.end(), option_columns_.begin(), option_columns_.end());
    columns.insert(columns.end(), {"repetition", "seed"});
    return columns;
  }

  std::vector<std::string> ResultColumns() const override {
    std::vector<std::string> columns = {"evaluations", "time_s", "exact_time_s"};
    for (int d = 1; d <= max_order_; ++d) columns.push_back("err_" + std::to_string(d));
    columns.push_back("max_abs_z");
    return columns;
  }

  std::vector<std::string> Describe(long long index) const override {
    const Case& run = cases_[static_cast<size_t>(index / repetitions_)];
    const Selection selection = RunSelection(run, index % repetitions_);
    std::vector<std::string> row = {experiment_, robots_[run.robot].label, JointsText(robots_[run.robot].chain),
                                    std::to_string(run.order), selection.name};
    for (const std::string& column : option_columns_) row.push_back(selection.options.Format(column));
    row.insert(row.end(), {std::to_string(index % repetitions_), selection.options.Format("seed")});
    return row;
  }

  // The resource model's operations of the run's back end (moments/moment_cost.h); the back end
  // is the family (one time per operation for each).
  RunWork WorkEstimate(long long index) const override {
    const Case& run = cases_[static_cast<size_t>(index / repetitions_)];
    const Selection& selection = backends_[run.backend].selection;
    return {EstimateMomentCost(selection, robots_[run.robot].chain, run.order).operations + kOperationsPerRun,
            selection.entry->name};
  }

  RunResult Run(long long index, const ExperimentContext&) override {
    const Case& run = cases_[static_cast<size_t>(index / repetitions_)];
    const BackendCase& item = backends_[run.backend];
    const RobotEntry& robot = robots_[run.robot];
    if (reference_robot_ != run.robot || reference_order_ != run.order) {  // runs come robot-, then order-major
      Stopwatch exact_clock;
      reference_.emplace(exact_->Compute(robot.chain, run.order).moments);
      exact_time_ = exact_clock.Seconds();
      reference_robot_ = run.robot;
      reference_order_ = run.order;
    }
    const auto backend = MomentBackends().Create(RunSelection(run, index % repetitions_));
    Stopwatch clock;
    const MomentResult result = [&] {
      try {
        return backend->Compute(robot.chain, run.order);
      } catch (const InputError& error) {
        RethrowLocated(error, item.origin);
      }
    }();
    const double seconds = clock.Seconds();
    const std::vector<double> errors = MaxRelativeErrorPerOrder(result.moments, *reference_);
    double max_z = 0.0;
    for (int i = 1; i < reference_->size(); ++i) {
      const double se = result.moments.standard_errors()[i];
      if (se > 0.0) max_z = std::max(max_z, std::fabs(result.moments.values()[i] - reference_->values()[i]) / se);
    }
    RunResult outcome;
    outcome.values = {std::to_string(result.evaluations), FormatNumber(seconds), FormatNumber(exact_time_)};
    for (int d = 1; d <= max_order_; ++d) outcome.values.push_back(d <= run.order ? FormatNumber(errors[d - 1]) : "");
    outcome.values.push_back(item.random ? FormatNumber(max_z) : "");
    return outcome;
  }

 private:
  struct Case {
    size_t robot;
    int order;
    size_t backend;
  };
  // The back end of a case at one repetition: random back ends take seed + repetition.
  Selection RunSelection(const Case& run, long long repetition) const {
    Selection selection = backends_[run.backend].selection;
    if (backends_[run.backend].random) {
      const auto base = static_cast<std::uint64_t>(selection.options.Int("seed"));
      selection.options.Set("seed", static_cast<long long>(base + static_cast<std::uint64_t>(repetition)));
    }
    return selection;
  }
  std::string experiment_;
  std::vector<RobotEntry> robots_;
  std::vector<BackendCase> backends_;
  std::vector<Case> cases_;
  std::vector<std::string> option_columns_;
  long long repetitions_ = 1;
  int max_order_ = 0;
  const std::unique_ptr<MomentBackend> exact_ = MomentBackend::Create("exact");
  size_t reference_robot_ = static_cast<size_t>(-1);
  int reference_order_ = -1;
  std::optional<MomentSet> reference_;
  double exact_time_ = 0.0;
};

}  // namespace

std::unique_ptr<RunPlan> MakeMomentsPlan(const ConfigNode& config, const ExperimentContext& context) {
  return std::make_unique<MomentsPlan>(config, context);
}

}  // namespace wsd

#include "wsd/planning/planner_run.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "wsd/core/interrupt.h"
#include "wsd/core/timing.h"
#include "wsd/planning/ompl_objective.h"

namespace wsd {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double PathCost(const ObjectiveSpec& spec, const NormalisedField* density, const std::vector<const ob::State*>& states,
                const MotionSampler& sampler) {
  if (spec.weighs_density && density == nullptr) return NAN;
  double cost = 0.0;
  std::vector<MotionSample> samples;
  for (size_t k = 1; k < states.size(); ++k) {
    if (!sampler(states[k - 1], states[k], &samples)) return INFINITY;
    cost += MotionCost(spec, density, samples);
  }
  return cost;
}

// The planner's iteration count, from its progress property "iterations INTEGER" (-1 if it has none).
long long Iterations(const ob::Planner& planner) {
  const auto& properties = planner.getPlannerProgressProperties();
  const auto found = properties.find("iterations INTEGER");
  return found == properties.end() ? -1 : std::stoll(found->second());
}

// The process's resident memory in MB (/proc/self/statm), NaN where it cannot be read.
double ResidentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  double pages_total = 0.0, pages_resident = 0.0;
  if (!(statm >> pages_total >> pages_resident)) return NAN;
  return pages_resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

// OMPL's status as the outcome (the same order, plan.h).
PlanOutcome OutcomeOf(const ob::PlannerStatus& status) {
  const auto type = static_cast<ob::PlannerStatus::StatusType>(status);
  static_assert(ob::PlannerStatus::TYPE_COUNT == static_cast<int>(PlanOutcome::kUnsupported));
  return static_cast<PlanOutcome>(type);
}

std::vector<const ob::State*> States(const og::PathGeometric& path) {
  std::vector<const ob::State*> states;
  for (size_t k = 0; k < path.getStateCount(); ++k) states.push_back(path.getState(k));
  return states;
}

}  // namespace

PlanResult RunPlanner(const ob::SpaceInformationPtr& si, const std::shared_ptr<ob::Goal>& goal,
                      const std::vector<double>& start, MotionCache* motions, const MotionSampler& sampler,
                      const StateSampler& state_sample, const ObjectiveSpec& objective, const ObjectiveSpec& record_j2,
                      const NormalisedField* density, const PlanOptions& options, std::uint64_t seed,
                      const JointHeuristic* heuristic, const MotionBound& bound) {
  PlanResult result;
  const OmplPlannerFactory& factory = *options.planner.factory;
  const PlannerTraits& traits = factory.traits();
  if (!PlannerServes(options.planner, objective.Symmetric(), goal->hasType(ob::GOAL_SAMPLEABLE_REGION),
                     &result.message)) {
    result.outcome = PlanOutcome::kUnsupported;
    return result;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(si->getStateSpace());
  for (size_t i = 0; i < start.size(); ++i) start_state[i] = start[i];
  pdef->addStartState(start_state);
  pdef->setGoal(goal);
  // The planners with bounded rewiring sample the informed set with PlaneRejectionSampler.
  ob::OptimizationObjectivePtr cost =
      std::make_shared<SampledObjective>(si, objective, motions, heuristic, bound, traits.bounded_rewiring);
  std::mutex serial;
  if (traits.threaded) {
    cost = std::make_shared<SerialObjective>(si, cost, &serial);
    si->setMotionValidator(std::make_shared<SerialMotionValidator>(si, si->getMotionValidator(), &serial));
  }
  pdef->setOptimizationObjective(cost);
  // wsd's settings where the class declares them (the config's parameters override them): the range
  // and goal bias of every planner; the traits' r-disc rewiring, r = min(range, r_RRT* (log n /
  // n)^(1/d)), with delayed collision checking, and informed (rejection) sampling given a heuristic:
  // once a path exists, samples whose heuristic start-to-goal cost exceeds the best cost are redrawn.
  const ob::PlannerPtr planner = factory.Create(
      si, seed, factory.Defaults(options.range, options.goal_bias, heuristic != nullptr), options.planner.params);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // A budget in iterations needs the planner's count, read between its steps; PRM* grows its
  // roadmap in a second thread, so it has only the time budget.
  const bool counts = Iterations(*planner) >= 0 && !traits.threaded;
  // Records between solve() calls need a planner that resumes.
  const bool chunked = counts && traits.resumes;

  // The anytime curve: every improvement the planner reports (OMPL's intermediate-solution callback
  // gives its own cost of the new best path) and, after every solve() call, wsd's cost of the
  // solution path when it differs from the last point. Recording time is not planning time.
  const double resident_before = ResidentMegabytes();
  const Stopwatch watch;
  double recording = 0.0;
  std::mutex anytime_mutex;
  auto elapsed = [&] { return watch.Seconds() - recording; };
  if (traits.reports) {
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost& cost) {
          const std::lock_guard<std::mutex> lock(anytime_mutex);
          result.anytime.push_back({elapsed(), cost.value()});
        });
  }
  // At the planning time when the solve() call ended (elapsed() would count the recording so far).
  auto note_solution = [&](double seconds, double cost) {
    if (result.anytime.empty() || std::abs(cost - result.anytime.back().cost) > 1e-9 * std::max(1.0, std::abs(cost)))
      result.anytime.push_back({seconds, cost});
  };

  const ObjectiveSpec j1_spec;
  ob::PlannerStatus status;
  og::PathGeometric best_path(si);
  double best_cost = INFINITY;
  std::atomic<bool> by_time{false}, by_iterations{false}, by_slice{false};
  // Each solve() call ends at the next record (record_every iterations, planners with a count), at
  // the end of a slice (planners that resume but report no improvements: their curve is sampled
  // there), at max_time_s, or when the planner stops by itself. A slice ends after 10 % more
  // iterations (at least one) for planners with a count — where solve() calls end changes what
  // some of them do (Lazy PRM* restarts its search), so they end at the same iterations in every
  // run of a seed — and after anytime_step_s for the others.
  const bool sliced = traits.resumes && !traits.reports;
  // The host's Ctrl-C (core/interrupt.h), checked between the planner's iterations on this thread
  // (PRM* evaluates the condition in its roadmap thread too): it ends solve() and then the run.
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> interrupted{false};
  auto check_interrupt = [&] {
    if (std::this_thread::get_id() != caller) return;
    try {
      CheckInterrupt();
    } catch (const Interrupted&) {
      interrupted = true;
    }
  };
  long long target = 0, record_at = 0;
  do {
    const long long done = counts ? Iterations(*planner) : 0;
    if (chunked && done >= record_at) record_at = std::min(options.iterations, record_at + options.record_every);
    target = chunked ? record_at : options.iterations;
    if (sliced && counts) target = std::min(target, std::max(done + 1, done + done / 10));
    const double slice_end = sliced && !counts ? elapsed() + options.anytime_step_s : INFINITY;
    by_iterations = by_slice = false;
    pdef->clearSolutionPaths();
    status = planner->solve(ob::PlannerTerminationCondition([&] {
      const double now = elapsed();
      if (now >= options.time_s) by_time = true;
      if (now >= slice_end) by_slice = true;
      if (counts && Iterations(*planner) >= target) by_iterations = true;
      check_interrupt();
      return by_time.load() || by_iterations.load() || by_slice.load() || interrupted.load();
    }));
    if (interrupted) throw Interrupted();
    const Stopwatch record_watch;
    CostRecord record;
    record.iteration = counts ? Iterations(*planner) : -1;
    record.seconds = elapsed();
    // The best exact path so far, kept here: a planner that stopped by itself may not hand its
    // solution to the next solve() call's problem again.
    if (pdef->hasExactSolution()) {
      const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
      const double cost = PathCost(objective, density, States(path), sampler);
      if (best_path.getStateCount() == 0 || cost < best_cost) {
        best_path = path;
        best_cost = cost;
        note_solution(record.seconds, cost);
      }
    }
    if (best_path.getStateCount() > 0) {
      record.j1 = PathCost(j1_spec, density, States(best_path), sampler);
      record.j2 = PathCost(record_j2, density, States(best_path), sampler);
      record.cost = best_cost;
    }
    result.costs.push_back(record);
    recording += record_watch.Seconds();
  } while (!by_time && (by_slice || (by_iterations && target < options.iterations)));
  result.seconds = elapsed();
  result.memory_mb = ResidentMegabytes() - resident_before;
  result.iterations = counts ? Iterations(*planner) : -1;
  result.stopped_by = by_time ? PlanStop::kTime : by_iterations ? PlanStop::kIterations : PlanStop::kPlanner;
  // The last solve() call may have ended without improving on the path kept from an earlier one.
  const bool reached = best_path.getStateCount() > 0;
  result.outcome = reached ? PlanOutcome::kExactSolution : OutcomeOf(status);
  if (!result.anytime.empty()) result.first_solution_s = result.anytime.front().seconds;
  if (!reached && pdef->hasSolution()) best_path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  const std::vector<const ob::State*> best = States(best_path);
  if (!best.empty()) {
    result.cost = PathCost(objective, density, best, sampler);
    std::vector<MotionSample> samples;
    result.nodes.push_back(state_sample(best.front()));
    result.dense.push_back(result.nodes.back());
    for (size_t k = 1; k < best.size(); ++k) {
      result.nodes.push_back(state_sample(best[k]));
      if (sampler(best[k - 1], best[k], &samples)) {
        result.dense.insert(result.dense.end(), samples.begin() + 1, samples.end());
      } else {
        result.dense.push_back(result.nodes.back());
      }
    }
  }
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  for (unsigned int v = 0; v < data.numVertices(); ++v) {
    std::vector<unsigned int> children;
    data.getEdges(v, children);
    const Eigen::Vector3d from = state_sample(data.getVertex(v).getState()).point;
    for (unsigned int child : children) {
      result.tree.push_back({from, state_sample(data.getVertex(child).getState()).point});
    }
  }
  // The planner lists its vertices in the order of its nearest-neighbour structure, which depends
  // on GNAT's random pivots: sorted, the same tree gives the same edge list in every process.
  std::sort(result.tree.begin(), result.tree.end(), [](const TreeEdge& a, const TreeEdge& b) {
    return std::lexicographical_compare(a.from.data(), a.from.data() + 3, b.from.data(), b.from.data() + 3) ||
           (a.from == b.from &&
            std::lexicographical_compare(a.to.data(), a.to.data() + 3, b.to.data(), b.to.data() + 3));
  });
  return result;
}

}  // namespace wsd

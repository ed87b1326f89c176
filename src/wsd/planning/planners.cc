#include "wsd/planning/planners.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdlib>
#include <initializer_list>
#include <map>
#include <memory>

#include "wsd/core/config_node.h"
#include "wsd/planning/ompl_planners.h"
#include "wsd/planning/plane_grid.h"

namespace wsd {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A planner class with its own generator `rng_`, seeded from the run's seed.
template <class Planner>
class Seeded : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint64_t seed) : Planner(si) {
    this->rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed * 2654435761ULL + 1));
  }
};

template <class Planner>
ob::PlannerPtr MakeSeeded(const ob::SpaceInformationPtr& si, std::uint64_t seed) {
  return std::make_shared<Seeded<Planner>>(si, seed);
}

// RRT* (and Informed RRT*, which runs RRT*'s loop) whose neighbourhoods leave out the neighbours
// whose motion costs cannot change the tree: the planner builds the same tree and computes fewer
// motion costs (docs/planning.md, "Planners"). RRT* adds a state x reached from its nearest tree
// state n at cost c_x = c(n) + c(n, x); with n among the neighbours v it makes x's parent the valid
// neighbour of least c(v) + c(v, x) (n is valid, so no v with c(v) + c(v, x) > c_x can be it), then
// rewires every v with c'_x + c(x, v) < c(v), c'_x x's cost through its parent. With the objective's
// lower bound b ≤ c (MotionCostBound):
//   - radius neighbourhoods (the default): the parent p is found here, examining the v in the order
//     of c(v) + b(v, x) while that is below the best valid c(v) + c(v, x) so far (motion costs and
//     checks go through the planner's objective and validator, whose results MotionCache keeps for
//     the planner's own calls); kept are p and every v with c'_x + b(x, v) < c(v);
//   - k-nearest neighbourhoods (use_k_nearest: a farther v may not be connected): kept are the v
//     with c(v) + b(v, x) ≤ c_x or L + b(x, v) < c(v), L = min(c_x, min_v c(v) + b(v, x)) ≤ c'_x.
// Nothing is left out without a bound or when n is not among the neighbours (a rewiring ball
// smaller than the step to x). The neighbours are exact: found on a grid of the plane where the
// space's metric is bounded below by the plane's (PlaneBoundedSpace; the task plane), else by GNAT.
template <class Base>
class BoundedRrtStar : public Seeded<Base> {
 public:
  BoundedRrtStar(const ob::SpaceInformationPtr& si, std::uint64_t seed)
      : Seeded<Base>(si, seed), neighbours_(std::make_shared<Neighbours>(si.get())) {
    this->nn_ = neighbours_;
  }
  void setup() override {
    Seeded<Base>::setup();
    neighbours_->SetObjective(this->opt_.get());
    // Cells of half the range (a rewiring ball, radius ≤ range, spans at most 5 × 5 of them), down
    // to an eighth of it where the tree is dense.
    if (const auto* plane = dynamic_cast<const PlaneBoundedSpace*>(this->si_->getStateSpace().get())) {
      const double cell = std::max(0.5 * this->getRange(), plane->PlaneRadius() / 1024.0);
      neighbours_->UsePlaneGrid(plane, cell, 0.25 * cell);
    }
  }

 private:
  using Motion = typename Base::Motion;

  class Neighbours : public ompl::NearestNeighbors<Motion*> {
   public:
    using typename ompl::NearestNeighbors<Motion*>::DistanceFunction;
    explicit Neighbours(const ob::SpaceInformation* si)
        : si_(si), all_(std::make_unique<ompl::NearestNeighborsGNAT<Motion*>>()) {}
    // Before the first motion is added.
    void UsePlaneGrid(const PlaneBoundedSpace* plane, double cell, double min_cell) {
      if (all_->size() != 0) return;
      using Grid = PlaneGridNeighbors<Motion*>;
      auto grid = std::make_unique<Grid>(
          [plane](Motion* const& motion) {
            const double* values = motion->state->template as<ob::RealVectorStateSpace::StateType>()->values;
            return typename Grid::Place{plane->PlanePoint(motion->state), {values[0], values[1]}};
          },
          [plane](const std::array<double, 2>& a, const std::array<double, 2>& b) {
            return plane->CoordinateDistance(a, b);
          },
          plane->ChordSpan(), plane->PlaneRadius(), cell, min_cell);
      grid->setDistanceFunction(this->distFun_);
      grid_ = grid.get();
      all_ = std::move(grid);
    }
    void SetObjective(const ob::OptimizationObjective* objective) {
      objective_ = objective;
      bound_ = dynamic_cast<const MotionCostBound*>(objective);
    }
    void setDistanceFunction(const DistanceFunction& distance) override {
      ompl::NearestNeighbors<Motion*>::setDistanceFunction(distance);
      all_->setDistanceFunction(distance);
    }
    bool reportsSortedResults() const override { return all_->reportsSortedResults(); }
    void clear() override { all_->clear(); }
    void add(Motion* const& motion) override { all_->add(motion); }
    void add(const std::vector<Motion*>& motions) override { all_->add(motions); }
    bool remove(Motion* const& motion) override { return all_->remove(motion); }
    Motion* nearest(Motion* const& motion) const override { return all_->nearest(motion); }
    void nearestK(Motion* const& motion, std::size_t k, std::vector<Motion*>& found) const override {
      all_->nearestK(motion, k, found);
      LeaveOut(motion, false, &found);
    }
    // On the grid the neighbours are sorted by distance (as GNAT sorts them) once the few that are
    // kept are known.
    void nearestR(Motion* const& motion, double radius, std::vector<Motion*>& found) const override {
      if (grid_ == nullptr) {
        all_->nearestR(motion, radius, found);
        LeaveOut(motion, true, &found);
        return;
      }
      grid_->Within(motion, radius, &found);
      LeaveOut(motion, true, &found);
      within_.clear();
      for (Motion* v : found) within_.emplace_back(this->distFun_(motion, v), v);
      std::stable_sort(
          within_.begin(), within_.end(),
          [](const std::pair<double, Motion*>& a, const std::pair<double, Motion*>& b) { return a.first < b.first; });
      for (std::size_t i = 0; i < found.size(); ++i) found[i] = within_[i].second;
    }
    std::size_t size() const override { return all_->size(); }
    void list(std::vector<Motion*>& motions) const override { all_->list(motions); }

   private:
    // The rules above, for RRT*'s query with the new motion x (its parent n and cost c_x set), on the
    // costs' values (they add and compare as numbers: MotionCostBound).
    void LeaveOut(const Motion* x, bool find_parent, std::vector<Motion*>* found) const {
      if (bound_ == nullptr || x->parent == nullptr ||
          std::find(found->begin(), found->end(), x->parent) == found->end())
        return;
      const std::size_t count = found->size();
      states_.resize(count);
      for (std::size_t i = 0; i < count; ++i) states_[i] = (*found)[i]->state;
      bound_->MotionCostLowerBounds(states_, x->state, false, &to_x_);
      through_.resize(count);
      for (std::size_t i = 0; i < count; ++i) through_[i] = (*found)[i]->cost.value() + to_x_[i];
      const double cost_x = x->cost.value();
      const Motion* parent = nullptr;
      double lowest = cost_x;  // find_parent: c'_x, else L
      if (find_parent) {
        parent = x->parent;
        order_.clear();
        for (std::size_t i = 0; i < count; ++i)
          if (through_[i] < cost_x) order_.push_back(i);
        std::sort(order_.begin(), order_.end(),
                  [&](std::size_t a, std::size_t b) { return through_[a] < through_[b]; });
        for (std::size_t i : order_) {
          if (!(through_[i] < lowest)) break;
          const Motion* v = (*found)[i];
          const double through = v->cost.value() + objective_->motionCost(v->state, x->state).value();
          if (through < lowest && si_->checkMotion(v->state, x->state)) {
            lowest = through;
            parent = v;
          }
        }
      } else {
        for (std::size_t i = 0; i < count; ++i) lowest = std::min(lowest, through_[i]);
      }
      // RRT* rewires a symmetric objective with c(v, x).
      const bool symmetric = objective_->isSymmetric();
      if (!symmetric) bound_->MotionCostLowerBounds(states_, x->state, true, &from_x_);
      const std::vector<double>& back = symmetric ? to_x_ : from_x_;
      std::size_t kept = 0;
      for (std::size_t i = 0; i < count; ++i) {
        Motion* v = (*found)[i];
        const bool may_be_parent = find_parent ? v == parent : v == x->parent || !(cost_x < through_[i]);
        const bool may_be_rewired = lowest + back[i] < v->cost.value();
        if (may_be_parent || may_be_rewired) (*found)[kept++] = v;
      }
      found->resize(kept);
    }

    const ob::SpaceInformation* si_;
    std::unique_ptr<ompl::NearestNeighbors<Motion*>> all_;  // GNAT, or the plane's grid …
    PlaneGridNeighbors<Motion*>* grid_ = nullptr;           // … then also here
    mutable std::vector<std::pair<double, Motion*>> within_;
    const ob::OptimizationObjective* objective_ = nullptr;
    const MotionCostBound* bound_ = nullptr;
    mutable std::vector<const ob::State*> states_;  // the neighbours' states
    mutable std::vector<double> to_x_, from_x_;     // b(v, x) and b(x, v) per neighbour
    mutable std::vector<double> through_;           // c(v) + b(v, x)
    mutable std::vector<std::size_t> order_;
  };

  std::shared_ptr<Neighbours> neighbours_;
};

template <class Planner>
ob::PlannerPtr MakeBounded(const ob::SpaceInformationPtr& si, std::uint64_t seed) {
  return std::make_shared<BoundedRrtStar<Planner>>(si, seed);
}

// Classes without a generator of their own draw every sample from wsd's seeded samplers.
template <class Planner>
ob::PlannerPtr MakePlain(const ob::SpaceInformationPtr& si, std::uint64_t) {
  return std::make_shared<Planner>(si);
}

// FMT* with a nearest-neighbour structure that draws no random numbers. OMPL's default, GNAT, picks
// its pivots with an OMPL generator wsd cannot seed, and with it two FMT* runs of one seed built
// different trees (FMT* relies on the order of the neighbourhoods the structure returns); with a
// linear scan they agree. It costs O(n) a query, n the samples so far.
class DeterministicFmt : public og::FMT {
 public:
  explicit DeterministicFmt(const ob::SpaceInformationPtr& si) : og::FMT(si) {
    nn_ = std::make_shared<ompl::NearestNeighborsLinear<Motion*>>();
  }
};

ob::PlannerPtr MakeFmt(const ob::SpaceInformationPtr& si, std::uint64_t) {
  return std::make_shared<DeterministicFmt>(si);
}

struct PlannerKind {
  const char* name;
  const char* help;
  OmplPlannerFactory::Make make;
  PlannerTraits traits;
};

// The traits of each class (ompl_planners.h). RRT#'s intermediate costs are its lazily propagated
// estimates, sometimes below the cost of the path it returns, and AIT* reports only when solve()
// returns, so their curves are sampled between solve() calls instead; LBT-RRT refuses a second
// solve() call (its start is consumed), FMT* is one batch.
PlannerTraits Traits(std::initializer_list<bool PlannerTraits::*> set) {
  PlannerTraits traits;
  for (bool PlannerTraits::*flag : set) traits.*flag = true;
  return traits;
}

const std::vector<PlannerKind>& Kinds() {
  using T = PlannerTraits;
  static const std::vector<PlannerKind> kinds = {
      {"rrt-star", "RRT* (Karaman & Frazzoli 2011)", MakeBounded<og::RRTstar>,
       Traits({&T::resumes, &T::reports, &T::rdisc_rewiring, &T::informed_sampling, &T::bounded_rewiring})},
      {"informed-rrt-star", "Informed RRT* (Gammell et al. 2014)", MakeBounded<og::InformedRRTstar>,
       Traits({&T::resumes, &T::reports, &T::rdisc_rewiring, &T::bounded_rewiring})},
      {"rrt-sharp", "RRT# (Arslan & Tsiotras 2013)", MakeSeeded<og::RRTsharp>,
       Traits({&T::resumes, &T::rdisc_rewiring})},
      {"lbt-rrt",
       "LBT-RRT, (1 + epsilon)-asymptotically near-optimal; stops at its first solution (Salzman & "
       "Halperin 2014)",
       MakeSeeded<og::LBTRRT>, Traits({})},
      {"fmt-star", "FMT*, one batch of num_samples samples (Janson et al. 2015)", MakeFmt,
       Traits({&T::symmetric_costs_only, &T::sampleable_goal_only})},
      {"prm-star", "PRM* (Karaman & Frazzoli 2011)", MakeSeeded<og::PRMstar>,
       Traits({&T::symmetric_costs_only, &T::sampleable_goal_only, &T::threaded, &T::resumes})},
      {"lazy-prm-star", "Lazy PRM* (Bohlin & Kavraki 2000, with the PRM* radius)", MakePlain<og::LazyPRMstar>,
       Traits({&T::symmetric_costs_only, &T::sampleable_goal_only, &T::resumes})},
      {"bit-star", "BIT* (Gammell et al. 2015)", MakePlain<og::BITstar>,
       Traits({&T::sampleable_goal_only, &T::resumes, &T::reports})},
      {"abit-star", "ABIT* (Strub & Gammell 2020)", MakePlain<og::ABITstar>,
       Traits({&T::sampleable_goal_only, &T::resumes, &T::reports})},
      {"ait-star", "AIT* (Strub & Gammell 2020)", MakePlain<og::AITstar>,
       Traits({&T::sampleable_goal_only, &T::resumes})},
  };
  return kinds;
}

const PlannerKind& KindOf(const std::string& name) {
  for (const PlannerKind& kind : Kinds())
    if (name == kind.name) return kind;
  WSD_CHECK(false, "not a planner: " + name);
  return Kinds().front();
}

// A planner of `kind` on a unit square, for its ParamSet (OMPL's defaults and value checks).
ob::PlannerPtr Probe(const PlannerKind& kind) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  return kind.make(std::make_shared<ob::SpaceInformation>(space), 0);
}

}  // namespace

ob::PlannerPtr OmplPlannerFactory::Create(const ob::SpaceInformationPtr& si, std::uint64_t seed,
                                          const std::vector<std::pair<std::string, std::string>>& defaults,
                                          const std::vector<std::pair<std::string, std::string>>& params) const {
  const ob::PlannerPtr planner = make_(si, seed);
  ob::ParamSet& set = planner->params();
  for (const auto& [key, value] : defaults)
    if (set.hasParam(key)) set.setParam(key, value);
  for (const auto& [key, value] : params) WSD_CHECK(set.setParam(key, value), "unchecked parameter " + key);
  return planner;
}

std::vector<std::pair<std::string, std::string>> OmplPlannerFactory::Defaults(double range, double goal_bias,
                                                                              bool have_heuristic) const {
  std::vector<std::pair<std::string, std::string>> defaults = {{"range", FormatOptionValue(range)},
                                                               {"goal_bias", FormatOptionValue(goal_bias)}};
  if (traits_.rdisc_rewiring)
    defaults.insert(defaults.end(), {{"use_k_nearest", "0"}, {"delay_collision_checking", "1"}});
  if (traits_.informed_sampling) defaults.push_back({"informed_sampling", have_heuristic ? "1" : "0"});
  return defaults;
}

const Registry<OmplPlannerFactory>& Planners() {
  static const Registry<OmplPlannerFactory> registry = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::vector<Registry<OmplPlannerFactory>::Entry> entries;
    for (const PlannerKind& kind : Kinds()) {
      EntrySpec spec;
      spec.name = kind.name;
      spec.help = kind.help;
      const ob::PlannerPtr probe = Probe(kind);
      for (const auto& [name, parameter] : probe->params().getParams()) {
        OptionSpec option;
        option.name = name;
        option.type = OptionType::kText;
        // A parameter whose default OMPL only fixes at setup (e.g. range) reads "0" before it.
        option.fallback = parameter->getValue().empty() ? "0" : parameter->getValue();
        option.help = "OMPL parameter" + (parameter->getRangeSuggestion().empty()
                                              ? std::string()
                                              : ", OMPL suggests " + parameter->getRangeSuggestion());
        spec.options.push_back(option);
      }
      const PlannerKind* chosen = &kind;
      entries.push_back({spec, [chosen](const Selection&) {
                           return std::make_unique<OmplPlannerFactory>(chosen->make, chosen->traits);
                         }});
    }
    return Registry<OmplPlannerFactory>("planner", std::move(entries));
  }();
  return registry;
}

namespace {

// The domain of a numeric OMPL parameter from its range suggestion "low:step:high" or "low:high":
// at least `low` (OMPL's smallest meaningful value: rewire_factor 1, samples 1 or 10, a bias 0),
// and at most `high` when that is 1 (a probability or a fraction: goal_bias, prune_threshold);
// other upper ends are only suggestions. Empty when the value is in its domain (or the parameter
// has no numeric suggestion), else the problem.
std::string OutsideSuggestedDomain(const std::string& suggestion, const std::string& value) {
  const size_t first = suggestion.find(':');
  if (first == std::string::npos) return "";
  const size_t last = suggestion.rfind(':');
  char* end = nullptr;
  const double low = std::strtod(suggestion.c_str(), &end);
  if (end != suggestion.c_str() + first) return "";
  const double high = std::strtod(suggestion.c_str() + last + 1, &end);
  if (*end != '\0') return "";
  const double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str()) return "";
  if (!(x >= low)) return "must be at least " + FormatOptionValue(low) + " (OMPL suggests " + suggestion + ")";
  if (high == 1.0 && !(x <= 1.0))
    return "must lie in [" + FormatOptionValue(low) + ", 1] (OMPL suggests " + suggestion + ")";
  return "";
}

}  // namespace

PlannerChoice CheckedPlanner(const std::string& name, const std::vector<std::pair<std::string, std::string>>& params,
                             const OptionOrigin& origin) {
  std::map<std::string, std::string> given;
  for (const auto& [key, value] : params) {
    if (!given.emplace(key, value).second)
      throw InputError(origin.source, origin.Key(key), value, "the parameter is given twice");
  }
  const Selection selection = Planners().Select(name, given, origin);
  // The ParamSet's own check of each value (numbers, booleans, ranges), with OMPL's messages
  // silenced: a refusal is one InputError.
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const ob::PlannerPtr probe = Probe(KindOf(selection.entry->name));
  for (const auto& [key, value] : params) {
    bool accepted = false;
    try {
      accepted = probe->params().setParam(key, value);
    } catch (const std::exception&) {  // OMPL's conversions throw on text that is not a number
    }
    if (!accepted) {
      ompl::msg::setLogLevel(level);
      throw InputError(origin.source, origin.Key(key), value,
                       "the OMPL parameter of " + selection.entry->name + " refuses this value");
    }
    const std::string outside = OutsideSuggestedDomain(probe->params().getParam(key)->getRangeSuggestion(), value);
    if (!outside.empty()) {
      ompl::msg::setLogLevel(level);
      throw InputError(origin.source, origin.Key(key), value,
                       "the OMPL parameter of " + selection.entry->name + " " + outside);
    }
  }
  ompl::msg::setLogLevel(level);
  PlannerChoice choice;
  choice.name = selection.entry->name;
  choice.params = params;
  choice.factory = Planners().Create(selection);
  return choice;
}

PlannerChoice::PlannerChoice() : name("rrt-star"), factory(Planners().Create(Planners().Select("rrt-star"))) {}

std::vector<PlannerChoice> PlannersFromConfig(const ConfigNode& node) {
  if (node.IsScalar()) {
    OptionOrigin origin = OptionOrigin::Config(node);
    origin.name_key = node.path();
    return {CheckedPlanner(node.AsString(), {}, origin)};
  }
  if (!node.IsMap()) node.Fail("a planner is a name or a map {name: NAME, parameter: value, ...}");
  if (node.Has("cost")) node["cost"].Fail("an entry with cost: is an objective; use objectives:");
  if (node.Has("params")) {
    node["params"].Fail("the OMPL parameters are the entry's own keys: {name: " + node.Get("name", "NAME") +
                        ", parameter: value, ...}");
  }
  OptionOrigin origin = OptionOrigin::Config(node);
  std::vector<PlannerChoice> choices;
  // The registry expands list values and checks names and parameters; the ParamSet checks each value.
  for (const Selection& selection : Planners().Expand(node)) {
    std::vector<std::pair<std::string, std::string>> params;
    for (const std::string& key : node.Keys())
      if (key != "name") params.emplace_back(key, selection.options.Text(key));
    choices.push_back(CheckedPlanner(selection.entry->name, params, origin));
  }
  return choices;
}

bool PlannerServes(const PlannerChoice& planner, bool symmetric_costs, bool sampleable_goal, std::string* why) {
  const PlannerTraits& traits = planner.factory->traits();
  if (traits.symmetric_costs_only && !symmetric_costs) {
    *why = planner.name +
           " keeps an undirected roadmap and needs direction-independent motion costs (the j2 node form "
           "charges the motion's end)";
    return false;
  }
  if (traits.sampleable_goal_only && !sampleable_goal) {
    *why = planner.name + " needs a goal region it can sample (the joint-space goal, an end-effector disc, is not)";
    return false;
  }
  return true;
}

}  // namespace wsd

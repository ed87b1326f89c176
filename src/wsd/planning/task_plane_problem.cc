#include "wsd/planning/task_plane_problem.h"

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "wsd/planning/ompl_objective.h"
#include "wsd/planning/plan.h"
#include "wsd/planning/planner_run.h"

namespace wsd {

namespace ob = ompl::base;

PlanResult PlanOnTaskPlane(const TaskPlaneModel& model, const GoalDisc& goal, const ObjectiveSpec& objective,
                           const ObjectiveSpec& record_j2, const NormalisedField* density, const PlanOptions& options,
                           std::uint64_t seed) {
  const bool node_form = objective.weighs_density && objective.form == J2Form::kNode;
  auto space = std::make_shared<PolarPlaneSpace>(&model, node_form ? density : nullptr, seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const MotionSampler sampler = [&model, space](const ob::State* a, const ob::State* b,
                                                std::vector<MotionSample>* samples) {
    const PolarPlaneSpace::Known& from = space->Facts(a);
    const PolarPlaneSpace::Known& to = space->Facts(b);
    return from.valid && to.valid && model.SampleMotion(ToPolar(a), from.joints, ToPolar(b), to.joints, samples);
  };
  MotionCache motions(sampler, 2, objective, density);
  // The bound of MotionCostBound from the ends' joints: a sampled joint path is no shorter than its
  // chord ‖θ_b − θ_a‖ (shrunk by 1e-9 of itself against rounding), the node form's density term is
  // the end's, the integral form's is ≥ 0 (objectives.h).
  MotionBound bound;
  if (objective.WeighsOnlyDensity()) {
    bound = [&objective, space](const std::vector<const ob::State*>& others, const ob::State* x, bool from_x,
                                std::vector<double>* bounds) {
      const PolarPlaneSpace::Known& at_x = space->Facts(x);
      bounds->resize(others.size());
      for (size_t i = 0; i < others.size(); ++i) {
        const PolarPlaneSpace::Known& other = space->Facts(others[i]);
        double& b = (*bounds)[i];
        if (!at_x.valid || !other.valid) {
          b = INFINITY;
          continue;
        }
        b = (1.0 - 1e-9) * (at_x.joints - other.joints).norm();
        if (objective.weighs_density)
          b = objective.gamma * b + (1.0 - objective.gamma) * (from_x ? other : at_x).density_term;
      }
    };
  }
  // A valid state's joints are those the planner found (the tree's states: no IK for them here).
  const StateSampler state_sample = [&model, space](const ob::State* state) {
    const PolarPlaneSpace::Known& known = space->Facts(state);
    Vector6d joints = known.valid ? known.joints : Vector6d::Constant(NAN);
    if (!known.valid) model.Joints(ToPolar(state), &joints);
    return MotionSample{joints, model.Point(ToPolar(state))};
  };
  si->setStateValidityChecker([&model](const ob::State* state) { return model.Valid(ToPolar(state)); });
  si->setMotionValidator(std::make_shared<SampledMotionValidator>(si, &motions));
  si->setup();
  auto goal_region = std::make_shared<TaskPlaneGoal>(si, &model, goal, seed);
  JointHeuristic heuristic;
  // Informed sampling bounds each candidate by its cost from the start and to the goal, one
  // after the other: the start's joints and the last state's are kept.
  Vector6d start_joints = model.options().start_joints;
  model.Joints(model.start(), &start_joints);
  // Not locked: the objective's heuristics are its only users, called one at a time (SerialObjective
  // for the planners that call from two threads).
  struct LastJoints {
    PolarState state{NAN, NAN};
    bool solved = false;
    Vector6d joints;
  };
  auto last = std::make_shared<LastJoints>();
  heuristic.joints = [&model, start_joints, last](const ob::State* state, Eigen::VectorXd* q) {
    const PolarState polar = ToPolar(state);
    if (polar.psi == model.start().psi && polar.rho == model.start().rho) {
      *q = start_joints;
      return true;
    }
    if (polar.psi != last->state.psi || polar.rho != last->state.rho) {
      last->state = polar;
      last->solved = model.Joints(polar, &last->joints);
    }
    if (last->solved) *q = last->joints;
    return last->solved;
  };
  heuristic.goal_low = Eigen::VectorXd::Constant(6, INFINITY);
  heuristic.goal_high = Eigen::VectorXd::Constant(6, -INFINITY);
  {
    // The goal disc on every sheet, on a polar grid of 40 radii × 120 angles (plus the centre).
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j < (i == 0 ? 1 : 120); ++j) {
        const double r = goal.radius * i / 40.0, angle = 2.0 * M_PI * j / 120.0;
        const Eigen::Vector2d point = goal.center + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        const double base = std::atan2(point.y(), point.x());
        for (int k = -3; k <= 3; ++k) {
          const PolarState state{base + 2.0 * M_PI * k, point.norm()};
          if (state.psi < model.psi_min() || state.psi > model.psi_max()) continue;
          Vector6d joints;
          if (!model.Valid(state) || !model.Joints(state, &joints)) continue;
          heuristic.goal_low = heuristic.goal_low.cwiseMin(joints);
          heuristic.goal_high = heuristic.goal_high.cwiseMax(joints);
        }
      }
    }
  }
  const bool have_goal = (heuristic.goal_low.array() <= heuristic.goal_high.array()).all();
  // Grid points miss the disc's extreme joints by at most a step: widen the box by 0.02 rad.
  heuristic.goal_low.array() -= 0.02;
  heuristic.goal_high.array() += 0.02;
  // PlaneRejectionSampler's test. ĥ(x) = w (‖θ − θ_s‖ + ‖gap(θ)‖) (the objective's heuristics, gap
  // the distance to the goal box per joint; 0 where the IK fails) is at least w (‖·‖ + ‖·‖) of θ1,
  // θ5 and θ6 alone — norms over a subset of the same coordinates (shrunk by 1e-12 of themselves
  // against rounding) — so a draw whose θ1, θ5, θ6 bound reaches c is outside X(c), and θ2, θ3, θ4
  // (half the IK's cost) are not solved for it; for any other draw the IK's second stage gives the
  // heuristic its joints (`last`), so no stage is solved twice. A draw whose wrist stage fails or breaks a limit
  // has ĥ = 0 and is left to the full test; one whose elbow stage alone fails (its wrist bound
  // reaching c) would have ĥ = 0 too but is rejected here: on the PASS task no draw is (the state
  // box's ρ comes from the IK at every radius, the same about the base). Not with the IK's
  // refinement, which moves every joint.
  if (!model.refines()) {
    const double weight = objective.HeuristicWeight();
    const Vector6d low = heuristic.goal_low, high = heuristic.goal_high;
    heuristic.outside = [&model, start_joints, low, high, weight, last](const ob::State* state, double cost) {
      const PolarState polar = ToPolar(state);
      Vector6d joints;
      UrIk::Wrist wrist;
      if (!model.WristJoints(polar, &joints, &wrist)) return false;
      double to_start = 0.0, to_goal = 0.0;
      for (int i : {0, 4, 5}) {
        to_start += (joints[i] - start_joints[i]) * (joints[i] - start_joints[i]);
        const double gap = std::max({low[i] - joints[i], joints[i] - high[i], 0.0});
        to_goal += gap * gap;
      }
      if ((1.0 - 1e-12) * weight * (std::sqrt(to_start) + std::sqrt(to_goal)) >= cost) return true;
      last->state = polar;
      last->solved = model.JointsFromWrist(polar, wrist, &last->joints);
      return false;
    };
    heuristic.region = PlaneProposalRegion::Build(model, start_joints, low, high, weight);
  }
  return RunPlanner(si, goal_region, {model.start().psi, model.start().rho}, &motions, sampler, state_sample, objective,
                    record_j2, density, options, seed, have_goal ? &heuristic : nullptr, bound);
}

}  // namespace wsd

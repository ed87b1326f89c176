#include "wsd/planning/joint_space_problem.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "wsd/planning/ompl_objective.h"
#include "wsd/planning/plan.h"
#include "wsd/planning/planner_run.h"

namespace wsd {

namespace ob = ompl::base;

PlanResult PlanInJointSpace(const JointSpaceProblem& problem, const ObjectiveSpec& objective,
                            const ObjectiveSpec& record_j2, const NormalisedField* density, const PlanOptions& options,
                            std::uint64_t seed) {
  const Chain& chain = problem.chain;
  const int dof = chain.dof();
  auto space = std::make_shared<JointBoxSpace>(dof, seed);
  ob::RealVectorBounds bounds(dof);
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, chain.joint(i).lower);
    bounds.setHigh(i, chain.joint(i).upper);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto to_joints = [dof](const ob::State* state) {
    return Eigen::Map<const Eigen::VectorXd>(Values(state), dof).eval();
  };
  const MotionSampler direct = [&, to_joints](const ob::State* a, const ob::State* b,
                                              std::vector<MotionSample>* samples) {
    const Eigen::VectorXd qa = to_joints(a), qb = to_joints(b);
    const int steps = std::max(1, static_cast<int>(std::ceil((qb - qa).cwiseAbs().maxCoeff() / problem.resolution)));
    samples->clear();
    for (int k = 0; k <= steps; ++k) {
      const Eigen::VectorXd q = qa + (qb - qa) * (static_cast<double>(k) / steps);
      if (problem.scene.ChainInCollision(chain, q)) return false;
      samples->push_back({q, chain.Position(q)});
    }
    return true;
  };
  MotionCache motions(direct, dof, objective, density);
  // The bound of MotionCostBound: J1 of a linear motion is its chord ‖θ_b − θ_a‖ (shrunk by 1e-9 of
  // itself against rounding), a j2 density term is ≥ 0.
  MotionBound bound;
  if (objective.WeighsOnlyDensity()) {
    bound = [&objective, dof](const std::vector<const ob::State*>& others, const ob::State* x, bool,
                              std::vector<double>* bounds) {
      const Eigen::Map<const Eigen::VectorXd> at_x(Values(x), dof);
      bounds->resize(others.size());
      for (size_t i = 0; i < others.size(); ++i) {
        const double chord = (1.0 - 1e-9) * (at_x - Eigen::Map<const Eigen::VectorXd>(Values(others[i]), dof)).norm();
        (*bounds)[i] = objective.weighted ? objective.gamma * chord : chord;
      }
    };
  }
  const StateSampler state_sample = [&, to_joints](const ob::State* state) {
    const Eigen::VectorXd q = to_joints(state);
    return MotionSample{q, chain.Position(q)};
  };
  si->setStateValidityChecker(
      [&, to_joints](const ob::State* state) { return !problem.scene.ChainInCollision(chain, to_joints(state)); });
  si->setMotionValidator(std::make_shared<SampledMotionValidator>(si, &motions));
  si->setup();
  auto goal_region = std::make_shared<JointSpaceGoal>(si, &chain, problem.goal);
  return RunPlanner(si, goal_region, std::vector<double>(problem.start.data(), problem.start.data() + dof), &motions,
                    direct, state_sample, objective, record_j2, density, options, seed, nullptr, bound);
}

}  // namespace wsd

// The task plane of the PASS experiment (docs/mathematics.md, "Planning" and "The UR10e / PASS experiment"): the flange
// moves on the plane z = z0 with the tool orientation fixed to the start's, joints from the analytic UR-family IK on
// the start configuration's branch.
//
// State (ψ, ρ): the point x = (ρ cos ψ, ρ sin ψ, z0), with the azimuth ψ UNWRAPPED — the plane
// minus the base axis is not simply connected and UR joints span ±360°, so ψ and ψ + 2π are
// different states (different sheets, θ1 differing by 2π). Joints(ψ, ρ) takes each angle as the
// representative nearest to the start rotated by Δψ = ψ − ψ_start about the base axis, i.e. the
// reference θ_ref = θ_start + Δψ·(1, 0, 0, 0, 0, −s), s = sign of the tool z axis's vertical part
// (rotating the arm about the base changes only θ1 and, to keep the orientation, θ6). A state is
// valid when the IK succeeds, every joint is within its limits and x is outside every obstacle.
// The analytic IK is exact for a UR-family chain; the constructor checks its pose residual on a
// 24 × 16 grid of (ψ, ρ), and only if some residual exceeds 1e-9 are the analytic joints refined
// by damped least squares (dls_ik.h) whenever their residual does.
//
// Motions interpolate (ψ, ρ) linearly (arcs about the base axis, spirals in general) and are
// checked at m = ⌈√(Δρ² + (max ρ · Δψ)²) / resolution⌉ equal steps in t (that length bounds the
// arc length, so samples are at most `resolution` = 0.01 m apart in the plane): every sample
// valid and no joint changing by more than max_joint_step between samples (no branch jump).
// Distance(a, b) is the length metric of the plane's universal cover (the sheets of ψ glued at the
// base axis): the chord √(Δρ² + 4 ρ_a ρ_b sin²(Δψ/2)) when |Δψ| < π, else ρ_a + ρ_b (the shortest
// way round passes the axis). It is a true metric (symmetric, triangle inequality), so OMPL's
// GNAT nearest-neighbour search applies, and for short motions it agrees with their arc length
// √(Δρ² + (ρ̄ Δψ)²), ρ̄ = (ρ_a + ρ_b)/2, to second order.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <utility>
#include <vector>

#include "wsd/kinematics/chain.h"
#include "wsd/kinematics/ur_ik.h"
#include "wsd/planning/objectives.h"
#include "wsd/planning/scene.h"

namespace wsd {

struct TaskPlaneOptions {
  double plane_z = 0.0;                           // z0 [m]
  Vector6d start_joints = Vector6d::Zero();       // radians; its flange must lie on the plane
  std::vector<std::pair<double, double>> limits;  // per joint [rad]; empty: ±2π (UR hardware)
  double resolution = 0.01;                       // motion check spacing [m]
  double max_joint_step = 0.2;                    // largest joint change between samples [rad]
};

struct PolarState {
  double psi = 0.0;  // unwrapped azimuth [rad]
  double rho = 0.0;  // radius from the base axis [m]
};

class TaskPlaneModel {
 public:
  // Requires a UR-family chain (UrIk::IsUrFamily) and a start on its own branch; the caller
  // validates user input first (PlanExperiment::Parse in harness/plan_experiment.h).
  TaskPlaneModel(const Chain& chain, const TaskPlaneOptions& options, Scene scene);

  const Chain& chain() const { return chain_; }
  const Scene& scene() const { return scene_; }
  const TaskPlaneOptions& options() const { return options_; }
  PolarState start() const { return start_; }
  // State bounds: ρ over the reachable interval around ρ_start (IK success and joint limits at
  // ψ_start, scanned every 1 mm); ψ over the widest interval around ψ_start (within ± 2π) that
  // the joint limits allow at any of 16 radii in [ρ_min, ρ_max], scanned every 0.01 rad.
  double rho_min() const { return rho_min_; }
  double rho_max() const { return rho_max_; }
  double psi_min() const { return psi_min_; }
  double psi_max() const { return psi_max_; }
  // The area of the state box [ψ_min, ψ_max] × [ρ_min, ρ_max] in the metric of Distance, whose
  // area element is ρ dρ dψ: (ψ_max − ψ_min)(ρ_max² − ρ_min²)/2 (sheets counted separately).
  double Area() const;

  Eigen::Vector3d Point(const PolarState& state) const;
  // IK on the start branch with the representatives above; false if unreachable or out of limits.
  bool Joints(const PolarState& state, Vector6d* joints) const;
  // Joints in the IK's two stages (UrIk::SolveWrist), with the same joints bit for bit; both require
  // !refines() (the refinement moves every joint). The first: θ1, θ5 and θ6 of Joints(state)
  // (entries 0, 4 and 5 of *joints, the others left alone) with their limits, and the stage's *wrist;
  // false if Joints(state) fails for them. The second, from the first's *wrist: Joints(state).
  bool WristJoints(const PolarState& state, Vector6d* joints, UrIk::Wrist* wrist) const;
  bool JointsFromWrist(const PolarState& state, const UrIk::Wrist& wrist, Vector6d* joints) const;
  // Joints succeed and the point is outside every obstacle; `joints` (if given) receives them.
  bool Valid(const PolarState& state, Vector6d* joints = nullptr) const;
  bool refines() const { return refine_; }
  double Distance(const PolarState& a, const PolarState& b) const;
  // The samples a … b (both included) at the check resolution; false at the first check that fails
  // (samples then holds what was computed so far).
  bool SampleMotion(const PolarState& a, const PolarState& b, std::vector<MotionSample>* samples) const;
  // The same with the joints of both ends known (Joints(a), Joints(b) of two valid states): the
  // planner's motions join tree states, whose joints it keeps, so only the interior is solved.
  bool SampleMotion(const PolarState& a, const Vector6d& joints_a, const PolarState& b, const Vector6d& joints_b,
                    std::vector<MotionSample>* samples) const;

 private:
  // The state's target pose, and the IK's reference joints for it (the representatives above).
  Eigen::Isometry3d Target(const PolarState& state, Vector6d* reference) const;
  // Every joint of `indices` within its limits.
  bool WithinLimits(const Vector6d& joints, std::initializer_list<int> indices) const;
  // max(‖position error‖, max |rotation error|) of `joints` against the state's target pose.
  double Residual(const PolarState& state, const Vector6d& joints) const;

  Chain chain_;
  TaskPlaneOptions options_;
  Scene scene_;
  UrIk ik_;
  int branch_ = -1;
  bool refine_ = false;  // analytic residuals above 1e-9 were seen: refine by DLS
  Eigen::Isometry3d start_pose_;
  double theta6_sign_ = 1.0;
  PolarState start_;
  double rho_min_ = 0.0, rho_max_ = 0.0, psi_min_ = 0.0, psi_max_ = 0.0;
};

}  // namespace wsd

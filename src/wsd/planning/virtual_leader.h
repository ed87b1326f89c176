// The virtual-leader tracking controller (docs/mathematics.md, "Planning"; the paper's eqs. 24–27, with the corrected
// sign of the distance term) and a simulation of the robot following it.
//
//   leader        θ_l(s) = the joint spline, s ∈ [0, n]
//   progress      ṡ̄ = δ (n − s) − ε ‖θ_l(s) − θ‖,   ṡ = clamp(ṡ̄, ṡ_min, ṡ_max)
//   command       v = dθ_l/ds · ṡ + K (θ_l(s) − θ)
//   robot         each joint velocity command saturated at the speed limit, then a first-order lag
//                 τ θ̈ = v_sat − θ̇, integrated by explicit Euler at `rate_hz`.
// The feed-forward dθ_l/ds · ṡ is discretised as (θ_l(s_{k+1}) − θ_l(s_k)) / Δt, which sums exactly
// to the leader's displacement: with K₆₆ = 0 joint 6 has no feedback, and the plain Euler product
// would leave an O(Δt) drift e that stalls s short of n by ε‖e‖/δ.
// The simulation stops when n − s ≤ finish_tolerance (finished) or after max_time_s. The paper's
// gains: K = 0.25·I with K₆₆ = 0, δ = 0.1, ε = 1, ṡ ∈ [−1, 1]; UR10e speed limits 120, 120, 180,
// 180, 180, 180 °/s; 500 Hz.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "wsd/planning/spline.h"

namespace wsd {

struct LeaderOptions {
  Eigen::VectorXd gains;  // diag K; empty: 0.25 for every joint but the last (0)
  double delta = 0.1;     // δ
  double epsilon = 1.0;   // ε
  double sdot_min = -1.0, sdot_max = 1.0;
  Eigen::VectorXd speed_limits;  // rad/s; empty: UR10e's
  double rate_hz = 500.0;
  double lag_s = 0.02;  // τ of the joint velocity loop
  double max_time_s = 300.0;
  double finish_tolerance = 1e-3;
  int log_every = 10;  // log one step in this many (and the last)
};

struct TrajectoryLog {
  std::vector<double> time, s;
  std::vector<Eigen::VectorXd> leader, robot;
  bool finished = false;
  double duration = 0.0;            // simulated time at the end [s]
  double max_tracking_error = 0.0;  // max ‖θ_l − θ‖ over every step [rad]
};

// The robot starts at rest at `start` (normally θ_l(0)).
TrajectoryLog SimulateVirtualLeader(const JointSpline& spline, const Eigen::VectorXd& start,
                                    const LeaderOptions& options);

}  // namespace wsd

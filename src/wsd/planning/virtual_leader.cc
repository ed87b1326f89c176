#include "wsd/planning/virtual_leader.h"

#include <algorithm>
#include <cmath>

#include "wsd/core/errors.h"

namespace wsd {

TrajectoryLog SimulateVirtualLeader(const JointSpline& spline, const Eigen::VectorXd& start,
                                    const LeaderOptions& options) {
  const int dof = spline.dof();
  WSD_CHECK(start.size() == dof, "one start angle per joint");
  Eigen::VectorXd gains = options.gains;
  if (gains.size() == 0) {
    gains = Eigen::VectorXd::Constant(dof, 0.25);
    gains[dof - 1] = 0.0;
  }
  Eigen::VectorXd limits = options.speed_limits;
  if (limits.size() == 0) {
    limits = Eigen::VectorXd::Constant(dof, M_PI);
    limits.head(std::min(dof, 2)).setConstant(2.0 * M_PI / 3.0);
  }
  WSD_CHECK(gains.size() == dof && limits.size() == dof, "one gain and one speed limit per joint");
  const double n = spline.segments(), dt = 1.0 / options.rate_hz;
  const long long max_steps = static_cast<long long>(std::ceil(options.max_time_s * options.rate_hz));
  TrajectoryLog log;
  double s = 0.0;
  Eigen::VectorXd theta = start, theta_dot = Eigen::VectorXd::Zero(dof);
  for (long long step = 0;; ++step) {
    const Eigen::VectorXd leader = spline.Evaluate(s);
    const double error = (leader - theta).norm();
    log.max_tracking_error = std::max(log.max_tracking_error, error);
    log.finished = n - s <= options.finish_tolerance;
    const bool last = log.finished || step == max_steps;
    if (step % options.log_every == 0 || last) {
      log.time.push_back(step * dt);
      log.s.push_back(s);
      log.leader.push_back(leader);
      log.robot.push_back(theta);
    }
    if (last) {
      log.duration = step * dt;
      break;
    }
    const double s_dot =
        std::clamp(options.delta * (n - s) - options.epsilon * error, options.sdot_min, options.sdot_max);
    const double s_next = std::clamp(s + dt * s_dot, 0.0, n);
    const Eigen::VectorXd feed_forward = (spline.Evaluate(s_next) - leader) / dt;
    const Eigen::VectorXd command = feed_forward + gains.cwiseProduct(leader - theta);
    const Eigen::VectorXd saturated = command.cwiseMax(-limits).cwiseMin(limits);
    theta_dot += (dt / options.lag_s) * (saturated - theta_dot);
    theta += dt * theta_dot;
    s = s_next;
  }
  return log;
}

}  // namespace wsd

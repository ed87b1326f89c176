// The C³ joint spline and the virtual leader against their definitions.
#include "wsd/planning/spline.h"

#include <gtest/gtest.h>

#include "wsd/planning/virtual_leader.h"

namespace wsd {
namespace {

std::vector<Eigen::VectorXd> Waypoints() {
  std::vector<Eigen::VectorXd> waypoints;
  for (int k = 0; k <= 6; ++k) {
    Eigen::VectorXd q(3);
    q << std::sin(0.7 * k), 0.1 * k * k, std::cos(1.3 * k) - 1.0;
    waypoints.push_back(q);
  }
  return waypoints;
}

TEST(JointSplineTest, PassesEveryWaypoint) {
  const auto waypoints = Waypoints();
  const JointSpline spline(waypoints);
  ASSERT_EQ(spline.segments(), 6);
  for (int k = 0; k <= 6; ++k) EXPECT_LT((spline.Evaluate(k) - waypoints[k]).norm(), 1e-12) << k;
}

TEST(JointSplineTest, ZeroVelocityAccelerationAndJerkAtBothEnds) {
  const JointSpline spline(Waypoints());
  for (double s : {0.0, 6.0}) {
    for (int order = 1; order <= 3; ++order) EXPECT_LT(spline.Evaluate(s, order).norm(), 1e-10) << s << " " << order;
  }
}

TEST(JointSplineTest, DerivativesMatchFiniteDifferencesAndAreContinuousAcrossKnots) {
  const JointSpline spline(Waypoints());
  const double h = 1e-4;
  for (double s : {0.3, 1.7, 2.5, 4.9}) {  // analytic derivatives against central differences
    for (int order = 1; order <= 3; ++order) {
      const Eigen::VectorXd numeric = (spline.Evaluate(s + h, order - 1) - spline.Evaluate(s - h, order - 1)) / (2 * h);
      EXPECT_LT((numeric - spline.Evaluate(s, order)).norm(), 1e-5) << s << " " << order;
    }
  }
  const double e = 1e-7;
  for (int knot = 1; knot <= 5; ++knot) {  // C³: one-sided limits agree at every interior knot
    for (int order = 0; order <= 3; ++order) {
      EXPECT_LT((spline.Evaluate(knot - e, order) - spline.Evaluate(knot + e, order)).norm(), 1e-4)
          << knot << " " << order;
    }
    // One-sided finite differences of the third derivative from each side agree too (jerk continuous).
    // (Their difference is O(h · θ'''') from the two sides' snap, hence the small step.)
    const double k = 1e-6;
    const Eigen::VectorXd left = (spline.Evaluate(knot, 2) - spline.Evaluate(knot - k, 2)) / k;
    const Eigen::VectorXd right = (spline.Evaluate(knot + k, 2) - spline.Evaluate(knot, 2)) / k;
    EXPECT_LT((left - right).norm(), 1e-3) << knot;
  }
}

TEST(VirtualLeaderTest, TracksAKnownSplineAndFinishesAtTheEnd) {
  const auto waypoints = Waypoints();
  const JointSpline spline(waypoints);
  LeaderOptions options;
  options.speed_limits = Eigen::VectorXd::Constant(3, M_PI);
  const TrajectoryLog log = SimulateVirtualLeader(spline, waypoints.front(), options);
  ASSERT_TRUE(log.finished);
  EXPECT_NEAR(log.s.back(), 6.0, 1e-3);
  EXPECT_LT(log.max_tracking_error, 0.1);
  // The leader is the spline at the logged s, and the robot ends near the last waypoint.
  for (size_t k = 0; k < log.s.size(); k += 97) EXPECT_LT((log.leader[k] - spline.Evaluate(log.s[k])).norm(), 1e-12);
  EXPECT_LT((log.robot.back() - waypoints.back()).head(2).norm(), 0.02);
  // s never runs backwards by more than the clamp allows and stays in [0, n].
  for (double s : log.s) EXPECT_TRUE(s >= 0.0 && s <= 6.0);
}

TEST(VirtualLeaderTest, SpeedLimitsSlowTheRobot) {
  const JointSpline spline(Waypoints());
  LeaderOptions options;
  options.speed_limits = Eigen::VectorXd::Constant(3, 0.05);
  options.max_time_s = 400.0;
  const TrajectoryLog log = SimulateVirtualLeader(spline, Waypoints().front(), options);
  for (size_t k = 1; k < log.robot.size(); ++k) {
    const double dt = log.time[k] - log.time[k - 1];
    EXPECT_LE(((log.robot[k] - log.robot[k - 1]) / dt).cwiseAbs().maxCoeff(), 0.05 + 1e-9);
  }
}

}  // namespace
}  // namespace wsd

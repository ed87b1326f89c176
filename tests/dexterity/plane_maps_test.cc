// Plane maps: the same values for any thread count, and the grid's point order.
#include "wsd/dexterity/plane_maps.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

TEST(PlaneMapsTest, GridRunsXFastestFromMinusHalfWidth) {
  const PlaneGrid grid{0.4, 0.5, 1.0};
  ASSERT_EQ(grid.nx(), 5);
  EXPECT_EQ(grid.size(), 25);
  EXPECT_TRUE(grid.Point(0).isApprox(Eigen::Vector3d(-1.0, -1.0, 0.4)));
  EXPECT_TRUE(grid.Point(7).isApprox(Eigen::Vector3d(0.0, -0.5, 0.4)));
  EXPECT_TRUE(grid.Point(24).isApprox(Eigen::Vector3d(1.0, 1.0, 0.4)));
}

TEST(PlaneMapsTest, MapsDoNotDependOnTheThreadCount) {
  const Chain chain = ResolveRobot("ur10e");
  const UrDexterity dexterity(chain, JointLimits(6, {-M_PI, M_PI}));
  const PlaneGrid grid{0.4452, 0.25, 1.4};
  const std::vector<Eigen::Matrix3d> rotations = SuperFibonacciRotations(40);
  auto compute = [&](const char* threads) {
    setenv("WSD_THREADS", threads, 1);
    auto maps =
        std::make_pair(ReachabilityMap(dexterity, grid, rotations), MonteCarloDensityMap(chain, grid, 0.05, 300000, 9));
    unsetenv("WSD_THREADS");
    return maps;
  };
  const auto one = compute("1"), three = compute("3");
  EXPECT_EQ(one.first, three.first);
  EXPECT_EQ(one.second, three.second);
  double largest = 0.0;
  for (const double value : one.second) largest = std::max(largest, value);
  EXPECT_EQ(largest, 1.0);
}

}  // namespace
}  // namespace wsd

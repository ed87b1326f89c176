// Measure fields: bilinear interpolation is exact for a bilinear function; the manipulability field
// is log √det(JJᵀ) of the configuration that reaches the point (forward kinematics checks the IK),
// floored where nothing reaches.
#include "wsd/dexterity/measure_fields.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

TEST(GridFieldTest, InterpolatesABilinearFunctionExactly) {
  const PlaneGrid grid{0.3, 0.1, 0.5};
  auto f = [](double x, double y) { return 2.0 + 0.5 * x - 0.3 * y + 0.2 * x * y; };
  std::vector<double> values(grid.size());
  for (long long k = 0; k < grid.size(); ++k) values[k] = f(grid.Point(k).x(), grid.Point(k).y());
  const GridField field(grid, values, 1e-3);
  Xoshiro256 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const double x = rng.Uniform() - 0.5, y = rng.Uniform() - 0.5;
    EXPECT_NEAR(field.LogValue(Eigen::Vector3d(x, y, 0.3)), std::log(f(x, y)), 1e-12);
  }
  EXPECT_EQ(field.LogValue(Eigen::Vector3d(0.7, 0.0, 0.3)), std::log(1e-3));
}

TEST(ManipulabilityFieldTest, IsTheManipulabilityOfTheReachingConfiguration) {
  const Chain chain = ResolveRobot("ur10e");
  const Vector6d start = (Vector6d() << 0.0, 0.0, -15.0, -75.0, 90.0, 225.0).finished() * M_PI / 180.0;
  const Eigen::Isometry3d start_pose = chain.Pose(start);
  const int branch = UrIk(chain).BranchOf(start);
  const ManipulabilityField field(chain, start_pose.linear(), branch, 1e-6);
  // Rotating the start about the base axis keeps the orientation's z axis and moves the point on the plane.
  for (const double turn : {-2.0, -0.7, 0.4, 1.9}) {
    Vector6d q = start;
    q[0] += turn;
    q[5] -= turn;
    const Eigen::Isometry3d pose = chain.Pose(q);
    ASSERT_LT((pose.linear() - start_pose.linear()).norm(), 1e-9);
    EXPECT_NEAR(field.LogValue(pose.translation()), std::log(Manipulability(chain.Jacobian(q))), 1e-9);
  }
  EXPECT_EQ(field.LogValue(Eigen::Vector3d(2.0, 0.0, 0.4452)), std::log(1e-6));
}

}  // namespace
}  // namespace wsd

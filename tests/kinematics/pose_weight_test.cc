#include "wsd/kinematics/pose_weight.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

// The pose Jacobian by central differences of the forward kinematics alone: the linear rows from
// the tool point, the angular rows from vee(Ṙ Rᵀ) (planar: ω_z only).
Eigen::MatrixXd FiniteDifferencePoseJacobian(const Chain& chain, const Eigen::VectorXd& q) {
  const double h = 1e-6;
  const int rows = chain.planar() ? 3 : 6;
  Eigen::MatrixXd jacobian(rows, chain.dof());
  const Eigen::Matrix3d rotation = chain.Pose(q).linear();
  for (int i = 0; i < chain.dof(); ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::Isometry3d a = chain.Pose(plus), b = chain.Pose(minus);
    const Eigen::Vector3d velocity = (a.translation() - b.translation()) / (2 * h);
    const Eigen::Matrix3d skew = (a.linear() - b.linear()) / (2 * h) * rotation.transpose();
    const Eigen::Vector3d omega(0.5 * (skew(2, 1) - skew(1, 2)), 0.5 * (skew(0, 2) - skew(2, 0)),
                                0.5 * (skew(1, 0) - skew(0, 1)));
    if (chain.planar()) {
      jacobian.col(i) << velocity.x(), velocity.y(), omega.z();
    } else {
      jacobian.col(i) << velocity, omega;
    }
  }
  return jacobian;
}

double GramRoot(const Eigen::MatrixXd& jacobian) {
  return std::sqrt(std::max(0.0, (jacobian * jacobian.transpose()).determinant()));
}

Chain WithPrismaticJoint() {
  // A 6-joint arm whose third joint slides: the kernel's prismatic column [z; 0].
  std::vector<Joint> joints = {DhJoint(0.3, 0.0, M_PI / 2),  DhJoint(0.0, 0.5, 0.0),      DhJoint(0.1, 0.0, M_PI / 2),
                               DhJoint(0.4, 0.0, -M_PI / 2), DhJoint(0.0, 0.0, M_PI / 2), DhJoint(0.1, 0.0, 0.0)};
  joints[2].type = JointType::kPrismatic;
  joints[2].lower = 0.0;
  joints[2].upper = 0.5;
  return Chain("prismatic-6", joints, Eigen::Vector3d(0.0, 0.02, 0.05));
}

std::vector<Chain> Chains() {
  return {ResolveRobot("ur10e"),
          ResolveRobot("planar-3"),
          ResolveRobot("planar-5"),
          ResolveRobot(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.urdf"),
          ResolveRobot(std::string(WSD_SOURCE_DIR) + "/configs/robots/ur10e.urdf"),
          WithPrismaticJoint()};
}

TEST(PoseWeightTest, WeightMatchesFiniteDifferencesOfTheForwardKinematics) {
  Xoshiro256 random(11);
  for (const Chain& chain : Chains()) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i) {
        const Joint& joint = chain.joint(i);
        q[i] = joint.lower + (joint.upper - joint.lower) * random.Uniform();
      }
      const double expected = GramRoot(FiniteDifferencePoseJacobian(chain, q));
      EXPECT_NEAR(PoseManipulability(chain, q), expected, 1e-7 * (1.0 + expected)) << chain.name();
    }
  }
}

TEST(PoseWeightTest, BatchedKernelMatchesTheSingularValuesAndTheForwardKinematics) {
  Xoshiro256 random(5);
  for (const Chain& chain : Chains()) {
    const int count = 37;  // not a multiple of the kernel's lane count
    std::vector<double> theta(chain.dof() * count), x(count), y(count), z(count), w(count);
    std::vector<std::vector<double>> rotation(9, std::vector<double>(count));
    double* rotation_rows[9];
    for (int e = 0; e < 9; ++e) rotation_rows[e] = rotation[e].data();
    for (int i = 0; i < chain.dof(); ++i)
      for (int s = 0; s < count; ++s)
        theta[i * count + s] = chain.joint(i).lower + (chain.joint(i).upper - chain.joint(i).lower) * random.Uniform();
    BatchPoseWeights batch(chain, count);
    batch.Compute(theta.data(), count, count, x.data(), y.data(), z.data(), w.data(), rotation_rows);
    for (int s = 0; s < count; ++s) {
      Eigen::VectorXd q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i) q[i] = theta[i * count + s];
      const Eigen::Isometry3d pose = chain.Pose(q);
      const double expected = PoseManipulability(chain, q);
      EXPECT_NEAR(w[s], expected, 1e-9 * (1.0 + expected)) << chain.name() << " sample " << s;
      EXPECT_NEAR(x[s], pose.translation().x(), 1e-12);
      EXPECT_NEAR(y[s], pose.translation().y(), 1e-12);
      EXPECT_NEAR(z[s], chain.planar() ? 0.0 : pose.translation().z(), 1e-12);
      for (int e = 0; e < 9; ++e) EXPECT_NEAR(rotation[e][s], pose.linear()(e / 3, e % 3), 1e-12);
    }
  }
}

TEST(PoseWeightTest, PlanarThreeLinkWeightIsTheDeterminantInClosedForm) {
  // Planar 3R, links ℓ1, ℓ2, ℓ3 (links along +y): det [v_x; v_y; ω] = ℓ1 ℓ2 sin θ2 (independent of
  // θ1, θ3 and ℓ3: the wrist point's 2R Jacobian determinant).
  const Chain chain = Chain::Planar("p3", {PlanarJoint(0.5), PlanarJoint(0.3), PlanarJoint(0.2)});
  Xoshiro256 random(3);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(3);
    for (int i = 0; i < 3; ++i) q[i] = -M_PI + 2 * M_PI * random.Uniform();
    EXPECT_NEAR(PoseManipulability(chain, q), 0.5 * 0.3 * std::abs(std::sin(q[1])), 1e-12);
  }
}

TEST(PoseWeightTest, ChainsWithFewerJointsThanThePoseAreRefused) {
  EXPECT_THROW(RequireWeightableChain(ResolveRobot("planar-2"), "command line", "--weight"), InputError);
  EXPECT_NO_THROW(RequireWeightableChain(ResolveRobot("planar-3"), "command line", "--weight"));
  EXPECT_NO_THROW(RequireWeightableChain(ResolveRobot("ur10e"), "command line", "--weight"));
  EXPECT_THROW(ParseSampleWeight("manip", "command line", "--weight"), InputError);
  EXPECT_DOUBLE_EQ(RotationGroupVolume(ResolveRobot("ur10e")), 8 * M_PI * M_PI);
  EXPECT_DOUBLE_EQ(JointBoxVolume(ResolveRobot("planar-3")), std::pow(2 * M_PI, 3));
}

}  // namespace
}  // namespace wsd

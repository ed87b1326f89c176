// The numerical IK reference (reach/dls_reach.h) against the analytic one: on the UR10e, whose
// inverse kinematics is closed-form, damped least squares must never reach a pose the analytic IK
// says is out of reach and must miss few that are in reach, with the presets' limits and with
// narrowed ones; on the redundant panda, poses made by forward kinematics inside its limits are
// reachable by construction.
#include "wsd/reach/dls_reach.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>

#include "wsd/core/rng.h"
#include "wsd/kinematics/dexterity.h"
#include "wsd/kinematics/reach_box.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/reach/ik_count.h"

namespace wsd {
namespace {

struct Agreement {
  int reachable = 0, reached = 0, false_reached = 0;
};

// Uniform poses in the reach box with Haar rotations, labelled by the analytic count and by DLS.
Agreement CompareWithAnalytic(const Chain& chain, int poses) {
  const IkCounter analytic(chain);
  const DlsReach dls(chain);
  const ReachBox box = ChainReachBox(chain);
  Xoshiro256 random(11);
  Agreement agreement;
  for (int i = 0; i < poses; ++i) {
    Eigen::Vector3d x;
    for (int a = 0; a < 3; ++a) x[a] = box.lower[a] + (box.upper[a] - box.lower[a]) * random.Uniform();
    const Eigen::Matrix3d rotation = HaarRotation(&random);
    const bool reachable = analytic.Count(x, rotation) > 0.5, reached = dls.Reaches(x, rotation, i);
    agreement.reachable += reachable;
    agreement.reached += reachable && reached;
    agreement.false_reached += !reachable && reached;
  }
  std::printf("%s: DLS reached %d of %d analytically reachable poses, %d others\n", chain.name().c_str(),
              agreement.reached, agreement.reachable, agreement.false_reached);
  return agreement;
}

TEST(DlsReachTest, OnTheUr10eItReachesWhatTheAnalyticIkReachesAndNothingElse) {
  const Agreement a = CompareWithAnalytic(ResolveRobot("ur10e"), 3000);
  EXPECT_GT(a.reachable, 500);
  EXPECT_EQ(a.false_reached, 0);
  EXPECT_GE(a.reached, 0.98 * a.reachable) << a.reached << " of " << a.reachable;
}

TEST(DlsReachTest, NarrowedLimitsAreRespected) {
  // Shoulder and elbow within ±90°, wrist 1 within [0°, 120°]: many analytic branches leave the box, so
  // a solver that ignored the limits would reach poses the analytic count (inside them) excludes.
  const Chain full = ResolveRobot("ur10e");
  std::vector<std::pair<double, double>> limits;
  for (const Joint& joint : full.joints()) limits.emplace_back(joint.lower, joint.upper);
  limits[1] = {-M_PI / 2, M_PI / 2};
  limits[2] = {-M_PI / 2, M_PI / 2};
  limits[3] = {0.0, 2 * M_PI / 3};
  const Agreement a = CompareWithAnalytic(full.WithLimits(limits), 3000);
  EXPECT_GT(a.reachable, 100);
  EXPECT_EQ(a.false_reached, 0);
  EXPECT_GE(a.reached, 0.95 * a.reachable) << a.reached << " of " << a.reachable;
}

TEST(DlsReachTest, OnThePandaItReachesPosesMadeInsideTheLimits) {
  const Chain chain = ResolveRobot(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.yaml");
  const DlsReach dls(chain);
  Xoshiro256 random(13);
  int reached = 0;
  const int poses = 1000;
  for (int i = 0; i < poses; ++i) {
    Eigen::VectorXd q(chain.dof());
    for (int j = 0; j < chain.dof(); ++j)
      q[j] = chain.joint(j).lower + (chain.joint(j).upper - chain.joint(j).lower) * random.Uniform();
    const Eigen::Isometry3d pose = chain.Pose(q);
    reached += dls.Reaches(pose.translation(), pose.linear(), i);
  }
  EXPECT_GE(reached, 0.95 * poses) << reached << " of " << poses;
  std::printf("panda: DLS reached %d of %d poses made inside the limits\n", reached, poses);
}

TEST(DlsReachTest, TheIkReferenceFallsBackToDlsOnlyWithoutAnAnalyticIk) {
  EXPECT_TRUE(IkReference(ResolveRobot("ur10e")).counts());
  EXPECT_TRUE(IkReference(ResolveRobot("planar-3")).counts());
  const Chain panda = ResolveRobot(std::string(WSD_SOURCE_DIR) + "/configs/robots/panda.yaml");
  EXPECT_TRUE(IkReference::Supports(panda));
  EXPECT_FALSE(IkReference(panda).counts());
  std::string why;
  EXPECT_FALSE(IkReference::Supports(ResolveRobot("planar-5"), &why));
  EXPECT_NE(why.find("damped-least-squares"), std::string::npos) << why;
}

}  // namespace
}  // namespace wsd

// An independent peer: orocos-KDL's recursive position solver on the same robots. URDFs are loaded
// by kdl_parser into a KDL tree; DH and planar robot files are built as KDL segments
// (Frame::DH, a translation along y). Positions must agree with wsd's FK to 1e-12 at random
// configurations of every shipped robot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "wsd/core/rng.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/kinematics/robot_file.h"

namespace wsd {
namespace {

const std::string kRobots = std::string(WSD_SOURCE_DIR) + "/configs/robots/";

KDL::Chain KdlFromUrdf(const std::string& path, const std::string& base, const std::string& tip) {
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromFile(path, tree)) << path;
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(base, tip, chain)) << base << " → " << tip;
  return chain;
}

// A DH or planar chain as KDL segments, from the robot file's own parameters read back from Chain:
// DH link {β = α, t = [a, 0, d]} is KDL's Frame::DH(a, α, d, θ offset).
KDL::Chain KdlFromDh(const Chain& chain) {
  KDL::Chain kdl;
  for (const Joint& joint : chain.joints()) {
    const Eigen::Vector3d& t = joint.link.translation;
    const KDL::Frame link = chain.planar() ? KDL::Frame(KDL::Vector(t.x(), t.y(), 0.0))
                                           : KDL::Frame::DH(t.x(), joint.link.beta, t.z(), 0.0);
    kdl.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Rotation::RotZ(joint.offset)) * link));
  }
  return kdl;
}

void ExpectAgreement(const Chain& chain, const KDL::Chain& kdl, const std::string& label) {
  ASSERT_EQ(static_cast<int>(kdl.getNrOfJoints()), chain.dof()) << label;
  KDL::ChainFkSolverPos_recursive solver(kdl);
  Xoshiro256 random(23);
  const int count = 500;
  std::vector<double> theta(static_cast<size_t>(chain.dof()) * count), x(count), y(count), z(count);
  std::vector<Eigen::Vector3d> peer(count);
  for (int s = 0; s < count; ++s) {
    KDL::JntArray q(chain.dof());
    Eigen::VectorXd v(chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      v[i] = q(i) = chain.joint(i).lower + (chain.joint(i).upper - chain.joint(i).lower) * random.Uniform();
      theta[static_cast<size_t>(i) * count + s] = v[i];
    }
    KDL::Frame frame;
    ASSERT_GE(solver.JntToCart(q, frame), 0);
    peer[s] = Eigen::Vector3d(frame.p.x(), frame.p.y(), frame.p.z());
    EXPECT_LT((chain.Position(v) - peer[s]).norm(), 1e-12) << label << " configuration " << s;
  }
  BatchPositions(chain, theta.data(), count, count, x.data(), y.data(), z.data());
  double worst = 0.0;
  for (int s = 0; s < count; ++s) worst = std::max(worst, (Eigen::Vector3d(x[s], y[s], z[s]) - peer[s]).norm());
  EXPECT_LT(worst, 1e-12) << label << " (batched FK)";
}

TEST(KdlPeer, EveryShippedUrdfAgreesWithKdl) {
  ExpectAgreement(LoadRobotFile(kRobots + "ur10e.urdf"), KdlFromUrdf(kRobots + "ur10e.urdf", "base_link", "flange"),
                  "ur10e.urdf");
  ExpectAgreement(LoadRobotFile(kRobots + "panda.yaml"),
                  KdlFromUrdf(kRobots + "panda.urdf", "panda_link0", "panda_link8"), "panda.urdf");
}

TEST(KdlPeer, EveryShippedRobotFileAndPresetAgreesWithKdl) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kRobots))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("urdf:") != std::string::npos) continue;  // a URDF robot: the test above
    const Chain chain = LoadRobotFile(file);
    ExpectAgreement(chain, KdlFromDh(chain), file);
  }
  ExpectAgreement(ResolveRobot("ur10e"), KdlFromDh(ResolveRobot("ur10e")), "ur10e preset");
  ExpectAgreement(ResolveRobot("planar-5"), KdlFromDh(ResolveRobot("planar-5")), "planar-5 preset");
}

}  // namespace
}  // namespace wsd

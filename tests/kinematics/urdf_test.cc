// URDF robots against independent computations: the UR10e URDF against the DH preset (after the
// fixed base-frame change Rz(π)), a hand-computed two-joint arm with joint axes off z, Rodrigues'
// formula, and every bad-input case (one InputError naming file, element, value).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "wsd/core/config_node.h"
#include "wsd/core/errors.h"
#include "wsd/core/rng.h"
#include "wsd/core/xml_guard.h"
#include "wsd/kinematics/batch_fk.h"
#include "wsd/kinematics/robot_file.h"
#include "wsd/kinematics/urdf_robot.h"

namespace wsd {
namespace {

const std::string kRobots = std::string(WSD_SOURCE_DIR) + "/configs/robots/";

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/wsd_urdf_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Urdf(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n" + body + "</robot>\n";
}

Eigen::VectorXd RandomJoints(const Chain& chain, Xoshiro256* random) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    q[i] = chain.joint(i).lower + (chain.joint(i).upper - chain.joint(i).lower) * random->Uniform();
  }
  return q;
}

TEST(UrdfTest, Ur10eUrdfEqualsTheDhPresetAfterTheBaseFrameChange) {
  const Chain urdf = LoadRobotFile(kRobots + "ur10e.urdf");
  const Chain dh = ResolveRobot("ur10e");
  ASSERT_EQ(urdf.dof(), 6);
  const Eigen::Matrix3d base_change = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Xoshiro256 random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = RandomJoints(urdf, &random);
    const Eigen::Vector3d expected = base_change * dh.Position(q);
    EXPECT_LT((urdf.Position(q) - expected).norm(), 1e-12) << "trial " << trial;
    const Eigen::Matrix3d orientation = base_change * dh.Pose(q).linear();
    EXPECT_LT((urdf.Pose(q).linear() - orientation).norm(), 1e-12);
  }
}

TEST(UrdfTest, RobotYamlNamesTheUrdfWithBaseAndTip) {
  const Chain chain = LoadRobotFile(kRobots + "panda.yaml");
  EXPECT_EQ(chain.name(), "panda");
  EXPECT_EQ(chain.dof(), 7);
  EXPECT_NEAR(chain.joint(3).lower, -3.0718, 1e-15);
  EXPECT_NEAR(chain.joint(5).upper, 3.7525, 1e-15);
  // All joints at zero: the flange at x = a4 − a5 + a7 = 0.088, z = d1 + d3 + d5 − d_flange.
  const Eigen::Vector3d p = chain.Position(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(p.x(), 0.088, 1e-15);
  EXPECT_NEAR(p.y(), 0.0, 1e-15);
  EXPECT_NEAR(p.z(), 0.333 + 0.316 + 0.384 - 0.107, 1e-15);
}

const char* kOffAxisArm = R"(
  <link name="base"/><link name="upper"/><link name="lower"/><link name="hand"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0 0.4 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="lower"/><child link="hand"/><origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
)";

TEST(UrdfTest, TwoJointArmWithAxesOffZMatchesTheHandComputation) {
  // p = [0, 0, 0.5] + Rx(q1)([0, 0.4, 0] + Ry(q2)[0.3, 0, 0]),  Ry(q2)[0.3, 0, 0] = [0.3 c2, 0, −0.3 s2]:
  // p = [0.3 c2, 0.4 c1 + 0.3 s2 s1, 0.5 + 0.4 s1 − 0.3 s2 c1].
  const Chain chain = LoadUrdfFile(WriteTemp("off_axis.urdf", Urdf(kOffAxisArm)));
  ASSERT_EQ(chain.dof(), 2);
  EXPECT_EQ(chain.joint(0).lower, -1.0);
  EXPECT_EQ(chain.joint(1).upper, 0.5);
  Xoshiro256 random(5);
  std::vector<double> theta, x(64), y(64), z(64);
  std::vector<Eigen::Vector3d> expected;
  for (int trial = 0; trial < 64; ++trial) {
    const Eigen::VectorXd q = RandomJoints(chain, &random);
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    expected.emplace_back(0.3 * c2, 0.4 * c1 + 0.3 * s2 * s1, 0.5 + 0.4 * s1 - 0.3 * s2 * c1);
    EXPECT_LT((chain.Position(q) - expected.back()).norm(), 1e-15) << q.transpose();
    theta.push_back(q[0]);
    theta.push_back(q[1]);
  }
  std::vector<double> joint_major(128);
  for (int s = 0; s < 64; ++s) {
    joint_major[s] = theta[2 * s];
    joint_major[64 + s] = theta[2 * s + 1];
  }
  BatchPositions(chain, joint_major.data(), 64, 64, x.data(), y.data(), z.data());
  for (int s = 0; s < 64; ++s) EXPECT_LT((Eigen::Vector3d(x[s], y[s], z[s]) - expected[s]).norm(), 1e-13);
  // Jacobian columns: shoulder axis x through [0, 0, 0.5]; elbow axis Rx(q1) y through its origin.
  Eigen::VectorXd q(2);
  q << 0.7, -0.4;
  const auto jacobian = chain.Jacobian(q);
  const Eigen::Vector3d p = chain.Position(q);
  EXPECT_LT((jacobian.block<3, 1>(0, 0) - Eigen::Vector3d::UnitX().cross(p - Eigen::Vector3d(0, 0, 0.5))).norm(),
            1e-15);
  const Eigen::Vector3d elbow_axis(0.0, std::cos(0.7), std::sin(0.7));
  const Eigen::Vector3d elbow_origin(0.0, 0.4 * std::cos(0.7), 0.5 + 0.4 * std::sin(0.7));
  EXPECT_LT((jacobian.block<3, 1>(3, 1) - elbow_axis).norm(), 1e-15);
  EXPECT_LT((jacobian.block<3, 1>(0, 1) - elbow_axis.cross(p - elbow_origin)).norm(), 1e-15);
}

TEST(UrdfTest, ObliqueAxisMatchesRodrigues) {
  // One joint about u = [1, 2, 2]/3 at the origin, tip [0.2, 0, 0.1]: p = R(u, q) tip, with
  // R = I + sin q K + (1 − cos q) K², K the cross-product matrix of u.
  const std::string path = WriteTemp("oblique.urdf", Urdf(R"(
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="1 2 2"/></joint>
  <joint name="t" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0.2 0 0.1"/></joint>
)"));
  const Chain chain = LoadUrdfFile(path);
  EXPECT_NEAR(chain.joint(0).lower, -M_PI, 1e-15);  // continuous: the default range
  const Eigen::Vector3d u = Eigen::Vector3d(1, 2, 2) / 3.0, tip(0.2, 0.0, 0.1);
  Eigen::Matrix3d k;
  k << 0, -u.z(), u.y(), u.z(), 0, -u.x(), -u.y(), u.x(), 0;
  for (double q : {-2.5, -0.3, 0.0, 1.1, 3.0}) {
    const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() + std::sin(q) * k + (1 - std::cos(q)) * k * k;
    Eigen::VectorXd angle(1);
    angle << q;
    EXPECT_LT((chain.Position(angle) - r * tip).norm(), 1e-15);
  }
}

// The loader's message for a bad file: names the file and every fragment.
void ExpectBadUrdf(const std::string& name, const std::string& text, const std::vector<std::string>& fragments,
                   const UrdfOptions& options = UrdfOptions()) {
  const std::string path = WriteTemp(name, text);
  try {
    LoadUrdfFile(path, options);
    ADD_FAILURE() << name << ": no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
    for (const std::string& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

const char* kTwoLinks = R"(<link name="a"/><link name="b"/>)";

// A URDF of exactly 1 MiB is read; one byte more is refused before urdfdom parses it.
TEST(UrdfTest, FilesAreBoundedAtOneMebibyte) {
  const std::string joint = R"(<link name="a"/><link name="b"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>)";
  const std::string head = "<?xml version=\"1.0\"?>\n<robot name=\"arm\">" + joint + "<!--", tail = "--></robot>\n";
  const size_t limit = 1024 * 1024;
  EXPECT_EQ(
      LoadUrdfFile(WriteTemp("limit.urdf", head + std::string(limit - head.size() - tail.size(), 'x') + tail)).dof(),
      1);
  ExpectBadUrdf("over_limit.urdf", head + std::string(limit + 1 - head.size() - tail.size(), 'x') + tail,
                {"at most 1 MiB"});
}

TEST(UrdfTest, BadFilesAreOneLineErrors) {
  ExpectBadUrdf("mimic.urdf", Urdf(std::string(kTwoLinks) + R"(<link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="2"/></joint>)"),
                {"joint[j2].mimic", "joint j1", "mimic"});
  ExpectBadUrdf("nolimits.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/></joint>)"),
                {"j1", "limits"});
  ExpectBadUrdf("empty_limits.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><limit lower="1" upper="1" effort="1" velocity="1"/></joint>)"),
                {"joint[j1].limit", "lower 1 upper 1"});
  ExpectBadUrdf("malformed.urdf", "<robot name=\"arm\"><link name=\"a\"></robot", {"not a valid URDF"});
  // A truncated UTF-8 sequence at the end made TinyXML read past the text (fuzz/regressions/urdf/).
  ExpectBadUrdf("truncated_utf8.urdf", "<robot name=\"arm\"><link name=\"a\xcd", {"byte 31", "UTF-8"});
  ExpectBadUrdf("nul.urdf", std::string("<robot name=\"arm\">\0</robot>", 27), {"byte 18", "NUL"});
  ExpectBadUrdf("floating.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint>)"),
                {"joint[free].type", "floating"});
  ExpectBadUrdf("zero_axis.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/></joint>)"),
                {"joint[j1].axis", "0 0 0"});
  ExpectBadUrdf("far.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/></joint>)"),
                {"joint[j1].origin", "1e+308"});
  ExpectBadUrdf("only_fixed.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>)"),
                {"tip", "no moving joint"});
  ExpectBadUrdf("branches.urdf", Urdf(std::string(kTwoLinks) + R"(<link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="c"/></joint>)"),
                {"tip", "b, c"});
  UrdfOptions above;
  above.base = "b";
  above.tip = "a";
  ExpectBadUrdf("above.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>)"),
                {"tip = a", "not below the base link b"}, above);
  UrdfOptions unknown;
  unknown.tip = "nowhere";
  ExpectBadUrdf("unknown_tip.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>)"),
                {"tip = nowhere", "no such link"}, unknown);
}

// Nesting is bounded before TinyXML recurses: the limit passes (inside an ignored element of a
// valid URDF), one level more is refused naming the byte, and the probe's 50 000 levels too.
TEST(UrdfTest, XmlNestingIsBoundedBeforeParsing) {
  auto nested = [](size_t levels) {  // `levels` elements in all: robot, link, then visual elements
    std::string open = "<link name=\"a\">", close;
    for (size_t i = 2; i < levels; ++i) {
      open += "<visual>";
      close += "</visual>";
    }
    return Urdf(open + close + "</link>" + R"(<link name="b"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>)");
  };
  EXPECT_EQ(LoadUrdfFile(WriteTemp("at_limit.urdf", nested(kMaxXmlDepth))).dof(), 1);
  ExpectBadUrdf("beyond_limit.urdf", nested(kMaxXmlDepth + 1), {"byte ", "deeper than 100"});
  ExpectBadUrdf("probe_depth.urdf", nested(50000), {"byte ", "deeper than 100"});
}

TEST(UrdfTest, AxesLinksAndContinuousRangesThatWouldSilentlyChangeTheRobotAreRefused) {
  // |axis| overflows: normalised it would become 0 0 0 (and then the z axis).
  ExpectBadUrdf("huge_axis.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="1e200 1e200 0"/></joint>)"),
                {"joint[j1].axis", "1e+200"});
  // A large but representable axis is fine: its direction is kept.
  const Chain large = LoadUrdfFile(WriteTemp("large_axis.urdf", Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 1e150 0"/></joint>
  <link name="c"/><joint name="tool" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 0 1"/></joint>)")));
  Eigen::VectorXd q(1);
  q << M_PI / 2;  // about +y: the tool point [0, 0, 1] turns to [1, 0, 0]
  EXPECT_LT((large.Position(q) - Eigen::Vector3d(2, 0, 0)).norm(), 1e-12) << large.Position(q).transpose();
  // A link that is the child of two joints: urdfdom would keep one and cut the chain.
  ExpectBadUrdf("two_parents.urdf", Urdf(std::string(kTwoLinks) + R"(<link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/></joint>
  <joint name="j3" type="continuous"><parent link="a"/><child link="c"/></joint>)"),
                {"child", "link c is already the child of joint"});
  // A continuous range at or below the minimum width, or beyond 720°.
  const std::string text = Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>)");
  for (const auto& [lower, upper] :
       std::vector<std::pair<double, double>>{{0.0, 1e-10}, {1.0, 1.0}, {0.0, 4 * M_PI + 0.1}}) {
    UrdfOptions options;
    options.continuous_lower = lower;
    options.continuous_upper = upper;
    ExpectBadUrdf("continuous_range.urdf", text, {"continuous_limits"}, options);
  }
  const std::string tiny =
      WriteTemp("tiny_range.yaml", "urdf: " + WriteTemp("c.urdf", text) + "\ncontinuous_limits: [0, 1e-9]\n");
  EXPECT_THROW(LoadRobotFile(tiny), InputError);
}

TEST(UrdfTest, UrdfAndXmlFilesInAnyCaseAreUrdf) {
  const std::string text = Urdf(std::string(kTwoLinks) + R"(
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/></joint>)");
  for (const std::string name : {"upper.URDF", "mixed.Urdf", "robot.xml", "robot.XML"})
    EXPECT_EQ(LoadRobotFile(WriteTemp(name, text)).dof(), 1) << name;
  EXPECT_TRUE(IsUrdfPath("a/b.URDF"));
  EXPECT_FALSE(IsUrdfPath("a/b.yaml"));
  EXPECT_FALSE(IsUrdfPath("a.urdf/b.yaml"));
}

TEST(UrdfTest, RobotYamlErrorsNameTheYaml) {
  const std::string yaml = WriteTemp("missing.yaml", "urdf: no_such.urdf\n");
  try {
    LoadRobotFile(yaml);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(yaml + ": urdf = no_such.urdf"), std::string::npos) << error.what();
  }
  const std::string range = WriteTemp("range.yaml", "urdf: " + kRobots + "ur10e.urdf\ncontinuous_limits: [10, -10]\n");
  EXPECT_THROW(LoadRobotFile(range), InputError);
}

// Robot-file guards: a range that rounds to zero width in radians, too many joints, absurd lengths.
TEST(RobotFileGuards, DegenerateAndAbsurdInputIsAnInputError) {
  auto expect_error = [](const std::string& text, const std::string& fragment) {
    try {
      RobotFromConfig(ConfigNode::Parse(text, "arm.yaml"));
      ADD_FAILURE() << "no error for " << text.substr(0, 80);
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  expect_error("convention: dh\njoints:\n  - {d: 0.1, limits: [0, 5e-324]}\n", "joints[0].limits");
  expect_error("convention: dh\njoints:\n  - {a: 1e308}\n", "joints[0].a = 1e308");
  expect_error("convention: planar\njoints:\n  - {length: .inf}\n", "joints[0].length");
  expect_error("convention: dh\njoints:\n  - {alpha: .nan}\n", "joints[0].alpha");
  std::string many = "convention: dh\njoints:\n";
  for (int i = 0; i <= kMaxRobotJoints; ++i) many += "  - {d: 0.1}\n";
  expect_error(many, "at most " + std::to_string(kMaxRobotJoints) + " joints");
}

}  // namespace
}  // namespace wsd

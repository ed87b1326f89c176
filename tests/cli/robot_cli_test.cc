// The `wsd` command on URDF robots and on robot files the guards reject: exit code 2 and one line
// naming the file, the element or key, and the value; a good URDF gives moments.
#include <gtest/gtest.h>

#include <string>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::RunWsd;

class RobotCliTest : public CliFixture {
 protected:
  RobotCliTest() : CliFixture("wsd_robot_cli_") {}
};

const std::string kRobots = std::string(WSD_SOURCE_DIR) + "/configs/robots/";

std::string Urdf(const std::string& joints) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"arm\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>" +
         joints + "</robot>\n";
}

TEST_F(RobotCliTest, UrdfRobotsGiveMoments) {
  for (const std::string& robot : {kRobots + "panda.urdf", kRobots + "panda.yaml", kRobots + "ur10e.urdf"}) {
    const auto outcome = RunWsd("moments --robot " + robot + " --order 2 --backend exact", false);
    EXPECT_EQ(outcome.exit_code, 0) << robot;
    EXPECT_EQ(outcome.output.rfind("kx,ky,kz,value,stderr\n", 0), 0u) << outcome.output;
  }
}

TEST_F(RobotCliTest, BadUrdfsAreOneLineErrors) {
  const std::string limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
  const std::string mimic =
      Write("mimic.urdf", Urdf("<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>" + limit +
                               "</joint><joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/>"
                               "<child link=\"c\"/>" +
                               limit + "<mimic joint=\"j1\"/></joint>"));
  ExpectBadInput("moments --robot " + mimic + " --order 2", {mimic, "joint[j2].mimic", "joint j1"});
  const std::string unlimited = Write(
      "unlimited.urdf", Urdf("<joint name=\"j1\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/></joint>"));
  ExpectBadInput("moments --robot " + unlimited + " --order 2", {unlimited, "j1", "limits"});
  const std::string malformed = Write("malformed.urdf", "<robot name=\"arm\"><link name=\"a\"></robot>");
  ExpectBadInput("moments --robot " + malformed + " --order 2", {malformed, "not a valid URDF"});
  const std::string above =
      Write("above.yaml", "urdf: " + kRobots + "panda.urdf\nbase: panda_link5\ntip: panda_link2\n");
  ExpectBadInput("moments --robot " + above + " --order 2", {kRobots + "panda.urdf", "tip = panda_link2", "not below"});
}

TEST_F(RobotCliTest, GuardsRejectDegenerateAndAbsurdRobots) {
  const std::string narrow = Write("narrow.yaml", "convention: dh\njoints:\n  - {d: 0.1, limits: [0, 5e-324]}\n");
  ExpectBadInput("moments --robot " + narrow + " --order 2", {narrow, "joints[0].limits", "radians"});
  const std::string huge = Write("huge.yaml", "convention: planar\njoints:\n  - {length: 1e308}\n");
  ExpectBadInput("moments --robot " + huge + " --order 2", {huge, "joints[0].length = 1e308", "1000 m"});
  std::string text = "convention: dh\njoints:\n";
  for (int i = 0; i < 1000; ++i) text += "  - {d: 0.1}\n";
  const std::string many = Write("many.yaml", text);
  ExpectBadInput("moments --robot " + many + " --order 2", {many, "joints = 1000 joints", "at most 64"});
  // A file of 10^5 joints (1.3 MB) is refused earlier, from its size, before yaml-cpp spends seconds on it.
  for (int i = 1000; i < 100000; ++i) text += "  - {d: 0.1}\n";
  const std::string huge_file = Write("many_more.yaml", text);
  ExpectBadInput("moments --robot " + huge_file + " --order 2", {huge_file, "at most 256 KiB"});
}

}  // namespace

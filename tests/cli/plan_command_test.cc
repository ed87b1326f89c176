// `wsd plan` and `wsd run` on plan experiments: bad input is exit code 2 with one line naming the
// file, key and value and no output folder; an unreached goal is a status in summary.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

using wsd::cli_test::CliFixture;
using wsd::cli_test::Outcome;
using wsd::cli_test::RunWsd;

// A small PASS-like task: uniform density (no fit), few iterations.
std::string Config(const std::string& obstacles = "[{type: disc, center: [0.0, 0.0], radius: 0.30}]",
                   const std::string& goal = "{center: [1.28, 0.17], radius: 0.1}",
                   const std::string& planners = "[{name: j1, cost: j1}, {name: j2, cost: j2, gamma: 0.3}]",
                   int iterations = 300) {
  return "kind: plan\nrobot: ur10e\ndensity: {method: uniform}\n"
         "task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225], goal: " + goal + "}\n"
         "scene: {obstacles: " + obstacles + "}\nplanners: " + planners + "\n"
         "rrtstar: {iterations: " + std::to_string(iterations) + ", range: 0.1, goal_bias: 0.05}\nseeds: [1]\n"
         "trajectory: {simulate: false}\n";
}

class PlanCommandTest : public CliFixture {
 protected:
  PlanCommandTest() : CliFixture("wsd_plan_") {}
  std::string WriteConfig(const std::string& text) const { return Write("plan.yaml", text); }
  // The one-line error also names the config file, and no output folder is left.
  void ExpectBadInput(const std::string& config, const std::vector<std::string>& fragments) const {
    const std::string path = WriteConfig(config);
    const std::string out = (dir_ / "out").string();
    const Outcome outcome = CliFixture::ExpectBadInput("plan --config " + path + " --out " + out, fragments);
    EXPECT_NE(outcome.output.find(path), std::string::npos) << outcome.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
};

TEST_F(PlanCommandTest, StartInCollision) {
  ExpectBadInput(Config("[{type: disc, center: [-1.28, -0.17], radius: 0.05}]"), {"start_joints_deg", "obstacle"});
}

TEST_F(PlanCommandTest, GoalWithNoReachablePoint) {
  ExpectBadInput(Config("[]", "{center: [3.0, 0.0], radius: 0.1}"), {"task.goal", "reachable"});
}

TEST_F(PlanCommandTest, GammaOutsideTheUnitInterval) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: j2, cost: j2, gamma: 1.5}]"),
                 {"gamma", "1.5", "[0, 1]"});
}

TEST_F(PlanCommandTest, UnknownCost) {
  ExpectBadInput(Config("[]", "{center: [1.28, 0.17], radius: 0.1}", "[{name: x, cost: j3}]"), {"cost", "j3", "j1, j2"});
}

TEST_F(PlanCommandTest, UnknownObstacleType) {
  ExpectBadInput(Config("[{type: cone, center: [0.5, 0.5]}]"), {"obstacles[0].type", "cone", "box, disc"});
}

TEST_F(PlanCommandTest, UnreachedGoalIsAStatusNotAnError) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("plan --config " + WriteConfig(Config("[]", "{center: [1.28, 0.17], radius: 0.1}",
                                                                 "[{name: j1, cost: j1}]", 5)) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  std::ifstream file(out + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(file);
  const auto& run = summary["planners"]["j1"]["runs"][0];
  EXPECT_FALSE(run["reached"].get<bool>());
  EXPECT_EQ(run["iterations"].get<int>(), 5);
  EXPECT_TRUE(std::filesystem::exists(out + "/meta.json"));
}

TEST_F(PlanCommandTest, RunDispatchesPlanExperiments) {
  const std::string out = (dir_ / "out").string();
  const Outcome outcome = RunWsd("run " + WriteConfig(Config()) + " --out " + out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const char* file : {"/summary.json", "/meta.json", "/path_j1_1.csv", "/tree_j2_1.csv", "/costs_j2_1.csv",
                           "/density_plane.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out + file)) << file;
  }
}

}  // namespace
